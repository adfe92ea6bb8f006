// Job script text for LSF, SGE, PBS and Slurm (JobScript.h), after the manual's chapter 4 scripts.
#include "JobScript.h"

#include "io/AtomicFile.h"
#include "io/NumberText.h"
#include "io/TextFields.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <sys/stat.h>

namespace vbox::jobs {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string stem(const std::string &path) {
  std::string b = io::baseNameOf(path);
  size_t dot = b.rfind('.');
  return dot == std::string::npos || dot == 0 ? b : b.substr(0, dot);
}

/// A word safe in a job name, a file name and unquoted shell: letters, digits, '_', '-', '.'.
bool isPlainWord(const std::string &s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '_' || c == '-' || c == '.';
  });
}

unsigned defaultCores(Scheduler s) {
  switch (s) {
  case Scheduler::Lsf: return 24;
  case Scheduler::Sge: return 8;
  case Scheduler::Pbs: return 12;
  case Scheduler::Slurm: return 8;
  }
  return 1;
}

const char *extensionOf(Scheduler s) {
  switch (s) {
  case Scheduler::Lsf: return ".lsf";
  case Scheduler::Sge: return ".sge";
  case Scheduler::Pbs: return ".pbs";
  case Scheduler::Slurm: return ".slurm";
  }
  return ".sh";
}

const char *submitCommand(Scheduler s) {
  switch (s) {
  case Scheduler::Lsf: return "bsub < ";
  case Scheduler::Sge: return "qsub ";
  case Scheduler::Pbs: return "qsub ";
  case Scheduler::Slurm: return "sbatch ";
  }
  return "";
}

/// The scheduler's variable holding the slots granted (ARCHITECTURE.md §4).
const char *slotVariable(Scheduler s) {
  switch (s) {
  case Scheduler::Lsf: return "LSB_DJOB_NUMPROC";
  case Scheduler::Sge: return "NSLOTS";
  case Scheduler::Pbs: return "PBS_NP";
  case Scheduler::Slurm: return "SLURM_CPUS_PER_TASK";
  }
  return "";
}

/// The array task index variable.
const char *taskVariable(Scheduler s) {
  switch (s) {
  case Scheduler::Lsf: return "${LSB_JOBINDEX}";
  case Scheduler::Sge: return "${SGE_TASK_ID}";
  case Scheduler::Pbs: return "${PBS_ARRAY_INDEX:-${PBS_ARRAYID}}";
  case Scheduler::Slurm: return "${SLURM_ARRAY_TASK_ID}";
  }
  return "";
}

std::string directives(const JobRequest &r, const std::string &name, unsigned cores, size_t tasks) {
  std::string c = std::to_string(cores), d;
  std::string range = "1-" + std::to_string(tasks);
  switch (r.scheduler) {
  case Scheduler::Lsf:
    d += tasks ? "#BSUB -J \"" + name + "[" + range + "]\"\n" : "#BSUB -J " + name + "\n";
    if (!r.queue.empty())
      d += "#BSUB -q " + r.queue + "\n";
    d += "#BSUB -n " + c + "\n";
    d += "#BSUB -R \"span[ptile=" + c + "]\"   # all cores on one node: the run is one shared-memory process\n";
    d += std::string("#BSUB -o log_%J") + (tasks ? "_%I" : "") + ".txt\n";
    break;
  case Scheduler::Sge:
    d += "#$ -S /bin/bash\n#$ -N " + name + "\n#$ -j y\n#$ -o log.txt\n#$ -V\n#$ -cwd\n";
    d += "#$ -pe orte " + c + "   # the parallel environment's name is site-specific (qconf -spl)\n";
    if (!r.queue.empty())
      d += "#$ -q " + r.queue + "\n";
    if (tasks)
      d += "#$ -t " + range + "\n";
    break;
  case Scheduler::Pbs:
    d += "#PBS -N " + name + "\n#PBS -l nodes=1:ppn=" + c + "\n#PBS -j oe\n";
    if (!r.queue.empty())
      d += "#PBS -q " + r.queue + "\n";
    if (tasks)
      d += "#PBS -J " + range + "   # PBS Pro; Torque: #PBS -t " + range + "\n";
    break;
  case Scheduler::Slurm:
    d += "#SBATCH --job-name=" + name + "\n#SBATCH --nodes=1\n#SBATCH --ntasks=1\n";
    d += "#SBATCH --cpus-per-task=" + c + "\n";
    d += std::string("#SBATCH --output=log_%") + (tasks ? "A_%a" : "j") + ".txt\n";
    if (!r.queue.empty())
      d += "#SBATCH --partition=" + r.queue + "\n";
    if (tasks)
      d += "#SBATCH --array=" + range + "\n";
    break;
  }
  return d;
}

std::string sweepFileName(const std::string &script, const Sweep &s, const std::string &value) {
  return stem(script) + "_" + lower(s.key) + "_" + value + ".py";
}

struct Token {
  size_t begin, end;
};

/// Tokens of one line as LANGUAGE.md §1 separates them, up to a comment.
std::vector<Token> tokensOf(const std::string &line) {
  std::vector<Token> tokens;
  size_t i = 0;
  auto separator = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '(' || c == ')' || c == '=' || c == ','; };
  while (i < line.size()) {
    if (line[i] == '#' || line[i] == '!' || line[i] == ';')
      break;
    if (separator(line[i])) {
      ++i;
      continue;
    }
    size_t b = i;
    while (i < line.size() && !separator(line[i]) && line[i] != '#' && line[i] != '!' && line[i] != ';')
      ++i;
    tokens.push_back({b, i});
  }
  return tokens;
}

/// A command word matches `command` when it is the word or an abbreviation of at least three letters.
bool matchesCommand(const std::string &word, const std::string &command) {
  std::string w = lower(word), c = lower(command);
  return w == c || (w.size() >= 3 && c.rfind(w, 0) == 0);
}

} // namespace

bool parseScheduler(const std::string &name, Scheduler &out) {
  std::string n = lower(name);
  if (n == "lsf")
    out = Scheduler::Lsf;
  else if (n == "sge")
    out = Scheduler::Sge;
  else if (n == "pbs")
    out = Scheduler::Pbs;
  else if (n == "slurm")
    out = Scheduler::Slurm;
  else
    return false;
  return true;
}

const char *schedulerName(Scheduler s) {
  switch (s) {
  case Scheduler::Lsf: return "lsf";
  case Scheduler::Sge: return "sge";
  case Scheduler::Pbs: return "pbs";
  case Scheduler::Slurm: return "slurm";
  }
  return "";
}

bool parseSweep(const std::string &text, Sweep &out, std::string &error) {
  out = Sweep();
  std::vector<std::string_view> fields = io::splitFields(text, " \t\r\n");
  std::vector<std::string> words(fields.begin(), fields.end());
  if (words.size() != 3) {
    error = "--sweep wants 'COMMAND KEY v1,v2,...', e.g. --sweep 'PROP fric 0.0,0.3,0.6'";
    return false;
  }
  out.command = words[0];
  out.key = words[1];
  if (!isPlainWord(out.command) || !isPlainWord(out.key)) {
    error = "--sweep: the command and key must be words";
    return false;
  }
  size_t pos = 0;
  const std::string &list = words[2];
  while (pos <= list.size()) {
    size_t comma = list.find(',', pos);
    std::string v = list.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    double number = 0;
    if (!io::parseNumber(v, number)) {
      error = "--sweep: '" + v + "' is not a number";
      return false;
    }
    if (std::find(out.values.begin(), out.values.end(), v) != out.values.end()) {
      error = "--sweep: the value " + v + " is listed twice";
      return false;
    }
    out.values.push_back(v);
    if (comma == std::string::npos)
      break;
    pos = comma + 1;
  }
  if (out.values.size() < 2) {
    error = "--sweep needs at least two values";
    return false;
  }
  if (out.values.size() > 1000) {
    error = "--sweep: at most 1000 values";
    return false;
  }
  return true;
}

bool makeSweepVariant(const std::string &scriptText, const Sweep &sweep, const std::string &value,
                      std::string &variant, std::string &error) {
  variant = "# sweep variant: " + sweep.command + " " + sweep.key + " " + value + " (vboxc --emit-job --sweep)\n";
  size_t replaced = 0, pos = 0;
  while (pos < scriptText.size()) {
    size_t end = scriptText.find('\n', pos);
    std::string line = scriptText.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    pos = end == std::string::npos ? scriptText.size() : end + 1;
    std::vector<Token> t = tokensOf(line);
    if (!t.empty() && matchesCommand(line.substr(t[0].begin, t[0].end - t[0].begin), sweep.command)) {
      // From the back, so earlier positions stay valid.
      for (size_t k = t.size() - 1; k >= 2; --k) {
        if (lower(line.substr(t[k - 1].begin, t[k - 1].end - t[k - 1].begin)) == lower(sweep.key)) {
          line.replace(t[k].begin, t[k].end - t[k].begin, value);
          ++replaced;
        }
      }
    }
    variant += line;
    if (end != std::string::npos)
      variant += '\n';
  }
  if (replaced == 0) {
    error = "--sweep: no " + sweep.command + " command of the script sets " + sweep.key;
    return false;
  }
  return true;
}

bool makeJobFiles(const JobRequest &r, const std::string &scriptText, std::vector<JobFile> &files, std::string &error) {
  files.clear();
  const std::string script = io::baseNameOf(r.scriptPath);
  const std::string name = r.name.empty() ? stem(r.scriptPath) : r.name;
  if (!isPlainWord(name)) {
    error = "--name '" + name + "': use letters, digits, '_', '-' or '.'";
    return false;
  }
  if (!isPlainWord(script)) {
    error = "script name '" + script + "': use letters, digits, '_', '-' or '.' for a script run by a job";
    return false;
  }
  if (!r.queue.empty() && !isPlainWord(r.queue)) {
    error = "--queue '" + r.queue + "' is not a plain word";
    return false;
  }
  if (r.cores > 4096) {
    error = "--cores " + std::to_string(r.cores) + " is more than one node has";
    return false;
  }
  const unsigned cores = r.cores ? r.cores : defaultCores(r.scheduler);
  const size_t tasks = r.sweepEnabled ? r.sweep.values.size() : 0;

  if (r.sweepEnabled)
    for (const std::string &v : r.sweep.values) {
      JobFile f{sweepFileName(r.scriptPath, r.sweep, v), "", false};
      if (!makeSweepVariant(scriptText, r.sweep, v, f.text, error))
        return false;
      files.push_back(std::move(f));
    }

  std::string s = "#!/bin/bash\n";
  s += directives(r, name, cores, tasks);
  s += "# Written by vboxc --emit-job " + std::string(schedulerName(r.scheduler)) + " (docs/outputs.md \"Clusters\").\n";
  s += "# Submit with: " + std::string(submitCommand(r.scheduler)) + name + extensionOf(r.scheduler) + "\n";
  if (r.compileOnLoginNode)
    s += "# Compile first, on the login node: " + r.vboxc + " -o " + name + " " + script +
         (tasks ? "  (once per variant: see the loop below)" : "") + "\n";
  s += "set -euo pipefail\n";
  if (r.scheduler == Scheduler::Pbs)
    s += "cd \"$PBS_O_WORKDIR\"\n";
  if (r.scheduler == Scheduler::Slurm)
    s += "cd \"${SLURM_SUBMIT_DIR:-.}\"\n";
  s += "\n# Threads: the slots the scheduler granted, else the number asked for.\n";
  s += std::string("export OMP_NUM_THREADS=\"${") + slotVariable(r.scheduler) + ":-" + std::to_string(cores) + "}\"\n";

  if (tasks) {
    s += "\n# One variant of the scene per array task: " + r.sweep.command + " " + r.sweep.key + " = value.\n";
    s += "VALUES=(";
    for (size_t k = 0; k < tasks; ++k)
      s += (k ? " " : "") + r.sweep.values[k];
    s += ")\nVALUE=\"${VALUES[$((" + std::string(taskVariable(r.scheduler)) + " - 1))]}\"\n";
    s += "SCENE=\"" + stem(r.scriptPath) + "_" + lower(r.sweep.key) + "_${VALUE}.py\"\n";
    s += "PROGRAM=\"./" + name + "_" + lower(r.sweep.key) + "_${VALUE}\"\n";
    s += "DATA=\"./data_" + lower(r.sweep.key) + "_${VALUE}\"\n";
  } else {
    s += "\nSCENE=\"" + script + "\"\nPROGRAM=\"./" + name + "\"\nDATA=\"./data\"\n";
  }
  s += "\n";
  if (!r.compileOnLoginNode)
    s += r.vboxc + " -o \"$PROGRAM\" \"$SCENE\"\n";
  s += "time \"$PROGRAM\" -j \"$OMP_NUM_THREADS\" --out \"$DATA\"\n";
  s += "\n# Pictures of every all_*.dat, then the animation (the manual's vbox2jpg + convert).\n";
  s += r.vboxplot + " --dir=\"$DATA\" --max_workers=\"$OMP_NUM_THREADS\" --gif \"$DATA/process.gif\"\n";
  files.push_back(JobFile{name + extensionOf(r.scheduler), s, true});
  return true;
}

io::IoStatus writeJobFiles(const std::vector<JobFile> &files, const std::string &dir) {
  for (const JobFile &f : files) {
    std::string path = dir + "/" + f.name;
    if (io::IoStatus s = io::writeFileAtomically(path, f.text); !s.ok())
      return s;
    if (f.executable && ::chmod(path.c_str(), 0755) != 0)
      return io::IoStatus::fromErrno("make executable", path, errno);
  }
  return io::IoStatus::success();
}

int emitJob(const JobRequest &r) {
  std::string text;
  if (r.sweepEnabled)
    if (io::IoStatus s = io::readWholeFile(r.scriptPath, text); !s.ok()) {
      std::fprintf(stderr, "vboxc: error: %s\n", s.message().c_str());
      return io::kExitIoError;
    }
  std::vector<JobFile> files;
  std::string error;
  if (!makeJobFiles(r, text, files, error)) {
    std::fprintf(stderr, "vboxc: error: %s\n", error.c_str());
    return 2;
  }
  std::string dir = io::directoryOf(r.scriptPath);
  if (io::IoStatus s = writeJobFiles(files, dir); !s.ok()) {
    std::fprintf(stderr, "vboxc: error: %s\n", s.message().c_str());
    return io::kExitIoError;
  }
  for (const JobFile &f : files)
    std::printf("wrote %s/%s\n", dir.c_str(), f.name.c_str());
  std::printf("submit with: cd %s && %s%s\n", dir.c_str(), submitCommand(r.scheduler), files.back().name.c_str());
  return 0;
}

} // namespace vbox::jobs
