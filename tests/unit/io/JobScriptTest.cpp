// Tests of tools/jobs: the generated LSF/SGE/PBS/Slurm text, sweeps and their scene variants,
// and that bash accepts every generated script.
#include "JobScript.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <unistd.h>

using namespace vbox::jobs;

namespace {

const char *kPush = "START\n"
                    "PROP density 2.5e3, fric 0.0, shear 2.9e9, poiss 0.2, damp 0.4, hertz\n"
                    "WALL id 0 fric 0.3\n"
                    "# PROP fric 9.9 in a comment stays\n"
                    "PROP ebmod 2e8 gbmod 2e8 tstrength 2e7 sstrength 4e7 FRIC=0.3 ; bonded friction\n"
                    "STOP\n";

std::string jobText(Scheduler s, unsigned cores = 0, bool sweep = false) {
  JobRequest r;
  r.scheduler = s;
  r.scriptPath = "runs/push.py";
  r.cores = cores;
  if (sweep) {
    std::string error;
    EXPECT_TRUE(parseSweep("PROP fric 0.0,0.3,0.6", r.sweep, error)) << error;
    r.sweepEnabled = true;
  }
  std::vector<JobFile> files;
  std::string error;
  EXPECT_TRUE(makeJobFiles(r, kPush, files, error)) << error;
  return files.empty() ? "" : files.back().text;
}

bool bashAccepts(const std::string &text) {
  std::string path = ::testing::TempDir() + "vbox_job" + std::to_string(::getpid()) + ".sh";
  std::ofstream(path) << text;
  int rc = std::system(("bash -n " + path).c_str());
  std::filesystem::remove(path);
  return rc == 0;
}

bool has(const std::string &text, const std::string &part) { return text.find(part) != std::string::npos; }

} // namespace

TEST(JobScript, LsfLikeTheManual) {
  std::string t = jobText(Scheduler::Lsf);
  EXPECT_EQ(t.rfind("#!/bin/bash\n#BSUB -J push\n#BSUB -n 24\n#BSUB -R \"span[ptile=24]\"", 0), 0u) << t;
  EXPECT_TRUE(has(t, "export OMP_NUM_THREADS=\"${LSB_DJOB_NUMPROC:-24}\"\n"));
  EXPECT_TRUE(has(t, "vboxc -o \"$PROGRAM\" \"$SCENE\"\n"));
  EXPECT_TRUE(has(t, "time \"$PROGRAM\" -j \"$OMP_NUM_THREADS\" --out \"$DATA\"\n"));
  EXPECT_TRUE(has(t, "vboxplot --dir=\"$DATA\" --max_workers=\"$OMP_NUM_THREADS\" --gif \"$DATA/process.gif\"\n"));
  EXPECT_TRUE(has(t, "# Submit with: bsub < push.lsf\n"));
  EXPECT_TRUE(bashAccepts(t));
}

TEST(JobScript, SgeUsesNslots) {
  std::string t = jobText(Scheduler::Sge, 16);
  EXPECT_TRUE(has(t, "#$ -N push\n#$ -j y\n#$ -o log.txt\n#$ -V\n#$ -cwd\n#$ -pe orte 16"));
  EXPECT_TRUE(has(t, "export OMP_NUM_THREADS=\"${NSLOTS:-16}\"\n"));
  EXPECT_TRUE(bashAccepts(t));
}

TEST(JobScript, PbsChangesToTheSubmitDirectory) {
  std::string t = jobText(Scheduler::Pbs);
  EXPECT_TRUE(has(t, "#PBS -N push\n#PBS -l nodes=1:ppn=12\n"));
  EXPECT_TRUE(has(t, "cd \"$PBS_O_WORKDIR\"\n"));
  EXPECT_TRUE(has(t, "export OMP_NUM_THREADS=\"${PBS_NP:-12}\"\n"));
  EXPECT_TRUE(bashAccepts(t));
}

TEST(JobScript, SlurmAsksCpusPerTask) {
  std::string t = jobText(Scheduler::Slurm, 32);
  EXPECT_TRUE(has(t, "#SBATCH --job-name=push\n#SBATCH --nodes=1\n#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=32\n"));
  EXPECT_TRUE(has(t, "export OMP_NUM_THREADS=\"${SLURM_CPUS_PER_TASK:-32}\"\n"));
  EXPECT_TRUE(bashAccepts(t));
}

TEST(JobScript, CompiledOnLoginNodeSkipsTheCompileStep) {
  JobRequest r;
  r.scheduler = Scheduler::Slurm;
  r.scriptPath = "push.py";
  r.compileOnLoginNode = true;
  r.name = "wedge";
  std::vector<JobFile> files;
  std::string error;
  ASSERT_TRUE(makeJobFiles(r, "", files, error));
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(files[0].name, "wedge.slurm");
  EXPECT_TRUE(has(files[0].text, "# Compile first, on the login node: vboxc -o wedge push.py\n"));
  EXPECT_FALSE(has(files[0].text, "vboxc -o \"$PROGRAM\""));
}

TEST(JobScript, SweepMakesAnArrayAndOneVariantPerValue) {
  for (Scheduler s : {Scheduler::Lsf, Scheduler::Sge, Scheduler::Pbs, Scheduler::Slurm})
    EXPECT_TRUE(bashAccepts(jobText(s, 0, true))) << schedulerName(s);
  EXPECT_TRUE(has(jobText(Scheduler::Slurm, 0, true), "#SBATCH --array=1-3\n"));
  EXPECT_TRUE(has(jobText(Scheduler::Lsf, 0, true), "#BSUB -J \"push[1-3]\"\n"));
  EXPECT_TRUE(has(jobText(Scheduler::Sge, 0, true), "#$ -t 1-3\n"));
  EXPECT_TRUE(has(jobText(Scheduler::Pbs, 0, true), "#PBS -J 1-3"));
  std::string t = jobText(Scheduler::Slurm, 0, true);
  EXPECT_TRUE(has(t, "VALUES=(0.0 0.3 0.6)\nVALUE=\"${VALUES[$((${SLURM_ARRAY_TASK_ID} - 1))]}\"\n"));
  EXPECT_TRUE(has(t, "SCENE=\"push_fric_${VALUE}.py\"\n"));

  JobRequest r;
  r.scriptPath = "push.py";
  std::string error;
  ASSERT_TRUE(parseSweep("PROP fric 0.0,0.3,0.6", r.sweep, error));
  r.sweepEnabled = true;
  std::vector<JobFile> files;
  ASSERT_TRUE(makeJobFiles(r, kPush, files, error)) << error;
  ASSERT_EQ(files.size(), 4u);
  EXPECT_EQ(files[1].name, "push_fric_0.3.py");
  EXPECT_EQ(files[1].text, "# sweep variant: PROP fric 0.3 (vboxc --emit-job --sweep)\n"
                           "START\n"
                           "PROP density 2.5e3, fric 0.3, shear 2.9e9, poiss 0.2, damp 0.4, hertz\n"
                           "WALL id 0 fric 0.3\n"
                           "# PROP fric 9.9 in a comment stays\n"
                           "PROP ebmod 2e8 gbmod 2e8 tstrength 2e7 sstrength 4e7 FRIC=0.3 ; bonded friction\n"
                           "STOP\n");
  EXPECT_TRUE(has(files[2].text, "PROP density 2.5e3, fric 0.6,"));
  EXPECT_TRUE(has(files[2].text, "FRIC=0.6 ; bonded"));
  EXPECT_TRUE(has(files[2].text, "WALL id 0 fric 0.3\n")) << "only PROP lines change";
}

TEST(JobScript, BadRequestsSayWhy) {
  Sweep s;
  std::string error;
  EXPECT_FALSE(parseSweep("PROP fric", s, error));
  EXPECT_EQ(error, "--sweep wants 'COMMAND KEY v1,v2,...', e.g. --sweep 'PROP fric 0.0,0.3,0.6'");
  EXPECT_FALSE(parseSweep("PROP fric 0.1,abc", s, error));
  EXPECT_EQ(error, "--sweep: 'abc' is not a number");
  EXPECT_FALSE(parseSweep("PROP fric 0.1", s, error));
  EXPECT_EQ(error, "--sweep needs at least two values");
  EXPECT_FALSE(parseSweep("PROP fric 0.1,0.1", s, error));
  EXPECT_EQ(error, "--sweep: the value 0.1 is listed twice");

  ASSERT_TRUE(parseSweep("PROP kn 1e8,1e9", s, error));
  std::string variant;
  EXPECT_FALSE(makeSweepVariant(kPush, s, "1e8", variant, error));
  EXPECT_EQ(error, "--sweep: no PROP command of the script sets kn");

  JobRequest r;
  r.scriptPath = "push.py";
  r.name = "a b";
  std::vector<JobFile> files;
  EXPECT_FALSE(makeJobFiles(r, "", files, error));
  EXPECT_EQ(error, "--name 'a b': use letters, digits, '_', '-' or '.'");

  Scheduler sched;
  EXPECT_TRUE(parseScheduler("SLURM", sched));
  EXPECT_EQ(sched, Scheduler::Slurm);
  EXPECT_FALSE(parseScheduler("condor", sched));
}

TEST(JobScript, EmitJobWritesBesideTheScript) {
  std::string dir = ::testing::TempDir() + "vbox_emit" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/push.py") << kPush;
  JobRequest r;
  r.scheduler = Scheduler::Sge;
  r.scriptPath = dir + "/push.py";
  std::string error;
  ASSERT_TRUE(parseSweep("PROP fric 0.0,0.3", r.sweep, error));
  r.sweepEnabled = true;
  EXPECT_EQ(emitJob(r), 0);
  EXPECT_TRUE(std::filesystem::exists(dir + "/push.sge"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/push_fric_0.0.py"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/push_fric_0.3.py"));
  EXPECT_NE(std::filesystem::status(dir + "/push.sge").permissions() & std::filesystem::perms::owner_exec,
            std::filesystem::perms::none);
  r.scriptPath = dir + "/missing.py";
  EXPECT_EQ(emitJob(r), 4) << "unreadable script: I/O error";
}

TEST(JobScript, ArrayTaskRunsItsOwnVariantWithTheGrantedThreads) {
  // Runs the generated Slurm script as task 2 with stand-ins for vboxc and vboxplot that record
  // what they were asked to do.
  std::string dir = ::testing::TempDir() + "vbox_task" + std::to_string(::getpid());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/fake-vboxc") << "#!/bin/sh\n"
                                        "printf '#!/bin/sh\\necho \"ran %s threads=$2 out=$4\" > ran.txt\\n' \"$3\" > \"$2\"\n"
                                        "chmod +x \"$2\"\n";
  std::ofstream(dir + "/fake-vboxplot") << "#!/bin/sh\necho \"$@\" > plot.txt\n";
  std::filesystem::permissions(dir + "/fake-vboxc", std::filesystem::perms::owner_all);
  std::filesystem::permissions(dir + "/fake-vboxplot", std::filesystem::perms::owner_all);
  JobRequest r;
  r.scheduler = Scheduler::Slurm;
  r.scriptPath = dir + "/push.py";
  r.vboxc = dir + "/fake-vboxc";
  r.vboxplot = dir + "/fake-vboxplot";
  std::string error;
  ASSERT_TRUE(parseSweep("PROP fric 0.0,0.3,0.6", r.sweep, error));
  r.sweepEnabled = true;
  std::vector<JobFile> files;
  ASSERT_TRUE(makeJobFiles(r, kPush, files, error)) << error;
  ASSERT_TRUE(writeJobFiles(files, dir).ok());
  int rc = std::system(("cd " + dir + " && env -u SLURM_SUBMIT_DIR SLURM_ARRAY_TASK_ID=2 SLURM_CPUS_PER_TASK=6 "
                        "bash push.slurm > /dev/null 2>&1").c_str());
  ASSERT_EQ(rc, 0);
  std::string ran, plotted;
  std::getline(std::ifstream(dir + "/ran.txt"), ran);
  std::getline(std::ifstream(dir + "/plot.txt"), plotted);
  EXPECT_EQ(ran, "ran push_fric_0.3.py threads=6 out=./data_fric_0.3");
  EXPECT_EQ(plotted, "--dir=./data_fric_0.3 --max_workers=6 --gif ./data_fric_0.3/process.gif");
}
