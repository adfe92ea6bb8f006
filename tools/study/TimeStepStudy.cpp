// TimeStepStudy: compile, run and compare the time-step levels (TimeStepStudy.h).
#include "TimeStepStudy.h"

#include "ErrorPlot.h"
#include "FinalStateDifference.h"
#include "TimeStepRefinement.h"
#include "codegen/Pipeline.h"

#include <CLI/CLI.hpp>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <optional>
#include <regex>
#include <sstream>

extern char **environ;

namespace vbox::study {

namespace {

constexpr const char *kFinalExport = "study_final.xyr";
constexpr double kNotReported = std::numeric_limits<double>::quiet_NaN();

struct LevelResult {
  std::int64_t factor = 1;
  double dt = 0;                 ///< s
  int exitCode = -1;
  double runSeconds = 0;         ///< time stepping, as the program reports per phase (ms resolution)
  double processSeconds = 0;     ///< the whole program, measured here: the run time reported
  double particleSteps = 0;
  double residual = kNotReported; ///< energy residual: summary, else the last HIST record
  std::uint64_t residualStep = 0; ///< the step of that HIST record (0: from the summary)
  double bonds = kNotReported;    ///< broken bonds (summary.json), else intact bonds (done line)
  bool bondsAreBroken = false;
  std::string stopped;            ///< the program's last error line when it did not end normally
  std::vector<FinalParticle> final;
  bool hasFinal = false;
  StateDifference difference;
  bool compared = false;          ///< difference (and bonds) taken against the reference
};

/// The level the others are compared with: the finest that ran to the end and wrote its
/// final state (a finer level stopped by the guard has no final state).
const LevelResult &reference(const std::vector<LevelResult> &levels) {
  for (auto level = levels.rbegin(); level != levels.rend(); ++level)
    if (level->hasFinal)
      return *level;
  return levels.back();
}

std::string readText(const std::filesystem::path &path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The number after "key": in a flat JSON object, if present.
std::optional<double> jsonNumber(const std::string &json, const std::string &key) {
  const std::size_t at = json.find("\"" + key + "\"");
  if (at == std::string::npos)
    return std::nullopt;
  const std::size_t colon = json.find(':', at);
  if (colon == std::string::npos)
    return std::nullopt;
  const char *start = json.c_str() + colon + 1;
  char *end = nullptr;
  const double value = std::strtod(start, &end);
  if (end == start)
    return std::nullopt;
  return value;
}

/// Runs `program` with `args`, stdout and stderr into `log`; its exit code (-1: not started).
int runProgram(const std::string &program, const std::vector<std::string> &args, const std::string &log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<char *> argv;
  argv.push_back(const_cast<char *>(program.c_str()));
  for (const std::string &a : args)
    argv.push_back(const_cast<char *>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0)
    return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) != pid)
    return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

/// Fills the level's numbers from what its program printed and wrote.
void readLevelOutputs(LevelResult &level, const std::filesystem::path &outDir, const std::string &log,
                      const StudyProbes &probes) {
  static const std::regex phase(R"(: (\d+) steps of (\d+) particles in ([0-9.eE+-]+) s)");
  static const std::regex done(R"(: done: \d+ particles, step \d+, t = \S+ s, (\d+) bonds intact)");
  static const std::regex residual(R"(energy residual\s+([-+0-9.eEnaif]+))");
  static const std::regex error(R"(error: (.*))");
  std::istringstream lines(log);
  std::string line;
  std::smatch m;
  while (std::getline(lines, line)) {
    if (std::regex_search(line, m, phase)) {
      level.particleSteps += std::stod(m[1]) * std::stod(m[2]);
      level.runSeconds += std::stod(m[3]);
    } else if (std::regex_search(line, m, done)) {
      level.bonds = std::stod(m[1]);
    } else if (std::regex_search(line, m, residual)) {
      level.residual = std::strtod(m[1].str().c_str(), nullptr);
    } else if (std::regex_search(line, m, error)) {
      level.stopped = m[1];
    }
  }
  // The residual HIST: "step,residual" rows; its last row is the run's end (to an interval).
  std::istringstream history(readText(outDir / ("hist_" + std::to_string(probes.residualHistory) + ".csv")));
  while (std::getline(history, line)) {
    unsigned long long step = 0;
    double value = 0;
    if (std::sscanf(line.c_str(), "%llu,%lf", &step, &value) == 2) {
      level.residual = value;
      level.residualStep = step;
    }
  }
  const std::filesystem::path summary = outDir / "summary.json";
  if (std::filesystem::exists(summary)) {
    const std::string json = readText(summary);
    if (auto r = jsonNumber(json, "energy_residual")) {
      level.residual = *r;
      level.residualStep = 0;
    }
    if (auto b = jsonNumber(json, "bonds_broken")) {
      level.bonds = *b;
      level.bondsAreBroken = true;
    }
  }
  const std::filesystem::path final = outDir / kFinalExport;
  if (level.exitCode == 0 && std::filesystem::exists(final)) {
    const LoadResult loaded = loadXyr(final.string(), LoadRequest{});
    level.hasFinal = loaded.errors.empty();
    level.final = finalParticles(loaded.particles);
  }
}

/// Particle-steps per second of time stepping (the program's phase times; its whole run
/// time when those round to zero).
double particleStepsPerSecond(const LevelResult &l) {
  const double seconds = l.runSeconds > 0 ? l.runSeconds : l.processSeconds;
  return seconds > 0 && l.particleSteps > 0 ? l.particleSteps / seconds : kNotReported;
}

std::string number(double value, const char *format = "%.4g") {
  if (std::isnan(value))
    return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, format, value);
  return buf;
}

void printTable(const std::vector<LevelResult> &levels, std::ostream &out) {
  const bool broken = !levels.empty() && levels.front().bondsAreBroken;
  out << "level | DT (s) | exit | run time (s) | stepping (s) | particle-steps/s | energy residual | "
         "RMS disp / mean R | top profile max |d| (m) | "
      << (broken ? "broken-bond diff" : "intact-bond diff") << "\n";
  const LevelResult &finest = reference(levels);
  for (std::size_t k = 0; k < levels.size(); ++k) {
    const LevelResult &l = levels[k];
    const bool compared = l.compared;
    out << k << " | " << number(l.dt) << " | " << l.exitCode << " | " << number(l.processSeconds, "%.3g")
        << " | " << number(l.runSeconds, "%.3f") << " | " << number(particleStepsPerSecond(l), "%.3g")
        << " | " << number(l.residual, "%.3g") << " | "
        << (compared ? number(l.difference.rmsOverMeanRadius, "%.3g") : "n/a") << " | "
        << (compared ? number(l.difference.topProfileMax, "%.3g") : "n/a") << " | "
        << (!compared || std::isnan(l.bonds) || std::isnan(finest.bonds) ? "n/a" : number(l.bonds - finest.bonds, "%.0f"));
    if (compared && l.difference.unmatched)
      out << "  (" << l.difference.unmatched << " particles unmatched)";
    if (!l.stopped.empty())
      out << "  stopped: " << l.stopped;
    out << "\n";
  }
  if (&finest != &levels.back())
    out << "note: the finest level did not run to the end; differences are from DT " << number(finest.dt)
        << " s\n";
  if (levels.front().residualStep > 0)
    out << "energy residual: the relative ledger residual of the last HIST record (level 0: step "
        << levels.front().residualStep << ")\n";
  else if (std::isnan(levels.front().residual))
    out << "note: the program reported no energy residual: n/a\n";
}

std::string jsonValue(double value) { return std::isfinite(value) ? number(value, "%.17g") : "null"; }

void writeJson(const std::vector<LevelResult> &levels, const std::string &script,
               const std::filesystem::path &path) {
  std::ofstream out(path);
  const LevelResult &finest = reference(levels);
  out << "{\n  \"script\": \"" << script << "\",\n  \"reference_dt\": " << jsonValue(finest.dt)
      << ",\n  \"levels\": [\n";
  for (std::size_t k = 0; k < levels.size(); ++k) {
    const LevelResult &l = levels[k];
    const bool compared = l.compared;
    out << "    {\"dt\": " << jsonValue(l.dt) << ", \"exit_code\": " << l.exitCode
        << ", \"run_time_s\": " << jsonValue(l.processSeconds) << ", \"stepping_time_s\": "
        << jsonValue(l.runSeconds) << ", \"particle_steps\": " << jsonValue(l.particleSteps)
        << ", \"particle_steps_per_s\": "
        << jsonValue(particleStepsPerSecond(l))
        << ", \"energy_residual\": " << jsonValue(l.residual) << ", \"rms_displacement_over_mean_radius\": "
        << jsonValue(compared ? l.difference.rmsOverMeanRadius : kNotReported)
        << ", \"top_profile_max_diff_m\": " << jsonValue(compared ? l.difference.topProfileMax : kNotReported)
        << ", \"profile_bin_m\": " << jsonValue(compared ? l.difference.binWidth : kNotReported)
        << ", \"unmatched\": " << (compared ? l.difference.unmatched : 0) << ", \""
        << (l.bondsAreBroken ? "broken_bond_diff" : "intact_bond_diff") << "\": "
        << jsonValue(compared ? l.bonds - finest.bonds : kNotReported) << "}" << (k + 1 < levels.size() ? "," : "") << "\n";
  }
  out << "  ]\n}\n";
}

/// The first SET DT of the scene (the label of level 0).
double firstDt(const ir::Scene &scene) {
  for (const ir::Op &op : scene.ops)
    if (const auto *set = op.as<ir::SetParamOp>(); set && set->key == ir::SetParamOp::Key::Dt)
      return set->value;
  return kNotReported;
}

} // namespace

void addStudyOptions(CLI::App &app, StudyOptions &options) {
  CLI::Option *study =
      app.add_option("--study", options.study, "Run an accuracy study: dt (the scene at DT, DT/2, DT/4 ...)")
          ->check(CLI::IsMember({"dt"}));
  app.add_option("--levels", options.levels, "Time-step levels of --study dt (default 3)")
      ->check(CLI::Range(2u, 8u))
      ->needs(study);
  app.add_option("--study-dir", options.dir, "Directory for the study's programs, outputs, table and plot")
      ->type_name("DIR")
      ->needs(study);
  app.add_option("--study-jobs", options.jobs, "Threads of each level's program (default 1)")
      ->check(CLI::Range(1u, 4096u))
      ->needs(study);
}

int runStudy(const ir::Scene &scene, const StudyOptions &options, std::vector<ir::Issue> &issues) {
  namespace fs = std::filesystem;
  const ir::Location where = scene.ops.empty() ? ir::Location{} : scene.ops.front().loc;
  std::error_code ec;
  fs::create_directories(options.dir, ec);
  if (ec) {
    issues.push_back({ir::Issue::Error, where, "cannot create the study directory " + options.dir + ": " + ec.message()});
    return 4;
  }
  const double dt = firstDt(scene);
  const StudyProbes probes = chooseProbes(scene, kFinalExport);
  std::vector<LevelResult> levels;
  for (unsigned k = 0; k < options.levels; ++k) {
    LevelResult level;
    level.factor = std::int64_t{1} << k;
    level.dt = dt / static_cast<double>(level.factor);
    std::string why;
    std::optional<ir::Scene> variant = refineTimeStep(scene, level.factor, probes, why);
    if (!variant) {
      issues.push_back({ir::Issue::Error, where, "--study dt: " + why});
      return 1;
    }
    // The scene's own warnings were reported once already; a level adds only its errors.
    std::vector<ir::Issue> levelIssues;
    bool built = codegen::runScenePasses(*variant, levelIssues);
    std::unique_ptr<codegen::CompiledScene> compiled;
    if (built) {
      auto result = codegen::compileScene(*variant, codegen::CompileOptions{}, levelIssues);
      if (!result) {
        levelIssues.push_back({ir::Issue::Error, where, llvm::toString(result.takeError())});
        built = false;
      } else if (!*result) {
        built = false;
      } else {
        compiled = std::move(*result);
      }
    }
    for (const ir::Issue &issue : levelIssues)
      if (issue.severity == ir::Issue::Error)
        issues.push_back(issue);
    if (!built)
      return 1;
    const fs::path levelDir = fs::path(options.dir) / ("dt_" + std::to_string(k));
    fs::remove_all(levelDir, ec);
    fs::create_directories(levelDir / "data", ec);
    const std::string program = (levelDir / "program").string();
    if (llvm::Error error = codegen::writeExecutable(*compiled, program)) {
      issues.push_back({ir::Issue::Error, where, llvm::toString(std::move(error))});
      return 1;
    }
    const std::string log = (levelDir / "run.log").string();
    std::cerr << "study: level " << k << ", DT " << number(level.dt) << " s ..." << std::endl;
    const auto start = std::chrono::steady_clock::now();
    level.exitCode = runProgram(program, {"-j", std::to_string(options.jobs), "--out", (levelDir / "data").string()}, log);
    level.processSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    readLevelOutputs(level, levelDir / "data", readText(log), probes);
    levels.push_back(std::move(level));
  }
  const LevelResult &finest = reference(levels);
  for (LevelResult &level : levels)
    if (level.hasFinal && finest.hasFinal) {
      level.difference = compareFinalStates(finest.final, level.final);
      level.compared = true;
    }

  printTable(levels, std::cout);
  writeJson(levels, scene.name, fs::path(options.dir) / "study_dt.json");
  PlotSeries rms{"RMS displacement / mean radius", {}}, top{"top profile max |d| / mean radius", {}};
  for (const LevelResult &level : levels) {
    if (!level.compared)
      continue;
    const std::string label = "DT " + number(level.dt) + " s";
    rms.points.push_back({level.processSeconds, level.difference.rmsOverMeanRadius, label});
    top.points.push_back({level.processSeconds, level.difference.topProfileMax / (level.difference.binWidth / 4.0), label});
  }
  const std::string png = (fs::path(options.dir) / "study_dt.png").string();
  std::string why;
  if (writeErrorPlot(png, "vboxc --study dt " + fs::path(scene.name).filename().string() + ": difference from DT " + number(finest.dt) + " s", "error",
                     {rms, top}, why))
    std::cout << "table: " << (fs::path(options.dir) / "study_dt.json").string() << "\nplot: " << png << "\n";
  else
    issues.push_back({ir::Issue::Warning, where, "--study dt: no plot: " + why});
  for (const LevelResult &level : levels)
    if (level.exitCode != 0)
      return level.exitCode < 0 ? 4 : level.exitCode;
  return 0;
}

} // namespace vbox::study
