// Cluster job scripts (vboxc --emit-job lsf|sge|pbs|slurm, manual chapter 4, ARCHITECTURE.md §4):
// compile, run with the scheduler's threads, then pictures and the animation; --sweep makes a
// job array that runs one variant of the scene per value.
#pragma once

#include "io/IoStatus.h"

#include <string>
#include <vector>

namespace vbox::jobs {

enum class Scheduler { Lsf, Sge, Pbs, Slurm };

/// "lsf", "sge", "pbs", "slurm" (any case) -> scheduler; false otherwise.
bool parseScheduler(const std::string &name, Scheduler &out);
const char *schedulerName(Scheduler s);

/// `--sweep 'PROP fric 0.0,0.3,0.6'`: every `command` line of the script that sets `key` gets
/// one of the values; one scene variant per value.
struct Sweep {
  std::string command; ///< "PROP" (any command word: its lines are the ones rewritten)
  std::string key;     ///< "fric"
  std::vector<std::string> values; ///< as written, each a number
};

/// Parses "PROP fric 0.0,0.3,0.6"; on failure returns false and says why in `error`.
bool parseSweep(const std::string &text, Sweep &out, std::string &error);

struct JobRequest {
  Scheduler scheduler = Scheduler::Slurm;
  std::string scriptPath;      ///< the VBOX script, as given on the command line
  unsigned cores = 0;          ///< 0: the manual's number for the scheduler (LSF 24, SGE 8, PBS 12, Slurm 8)
  std::string name;            ///< job name; "": the script's file name without extension
  std::string queue;           ///< LSF/PBS queue or Slurm partition; "": the site default
  bool compileOnLoginNode = false; ///< true: the job runs a program compiled beforehand (`vboxc -o NAME script`)
  std::string vboxc = "vboxc";
  std::string vboxplot = "vboxplot";
  bool sweepEnabled = false;
  Sweep sweep;
};

/// A file to write beside the script.
struct JobFile {
  std::string name;
  std::string text;
  bool executable = false;
};

/// The job script (and the scene variants for a sweep). `scriptText` is the script's content,
/// needed only for a sweep. On failure returns false and says why in `error` (usage: exit 2).
bool makeJobFiles(const JobRequest &request, const std::string &scriptText, std::vector<JobFile> &files,
                  std::string &error);

/// The scene variant for one sweep value: every `sweep.command` line that names `sweep.key` has the
/// value after the key replaced; comments and other lines are untouched. False when no line sets it.
bool makeSweepVariant(const std::string &scriptText, const Sweep &sweep, const std::string &value,
                      std::string &variant, std::string &error);

/// Writes the files into `dir` atomically (the job script executable).
io::IoStatus writeJobFiles(const std::vector<JobFile> &files, const std::string &dir);

/// What the driver calls for `vboxc --emit-job`: reads the script, makes the files, writes them
/// beside it, and prints what to run (`bsub < push.lsf`, ...) to stdout and problems to stderr.
/// Returns the exit code: 0, 2 (usage) or 4 (I/O).
int emitJob(const JobRequest &request);

} // namespace vbox::jobs
