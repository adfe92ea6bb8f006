// SceneSupport: the support code of generated scene programs, compiled to bitcode and linked
// into each scene module, so its small functions inline into `main` with the scene's literal
// arguments (STYLE.md §4). It owns the program's options, the error reports at script lines,
// the run loop's events (HIST, outputs, STEPBAR, stop signals) and the summary; the scene
// commands themselves are the scene area's (generate/SceneCommands.h), the files the outputs
// area's (io/RunOutputs, checkpoints through vboxrt_outputs.h).
#include "SceneSupport.h"

#include "draw/HistoryPlot.h"
#include "generate/SceneCommands.h"
#include "io/History.h"
#include "io/RunOutputs.h"
#include "progress/RunSummary.h"
#include "progress/StepBar.h"
#include "select/Selector.h"
#include "vboxrt_outputs.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>
#include <vector>

/// An output every `steps` time steps (SET PRINT/VTK/PS/SAV) or every `distance` metres of
/// wall travel (IMPLE's PRINT/VTK/PS/SAVE); writer NULL: off.
struct StepOutput {
  uint64_t steps = 0;
  vboxc_writer writer = nullptr;
  uint64_t lastStep = UINT64_MAX; // the step written last, so a step is never written twice
};
struct DistanceOutput {
  double distance = 0;
  vboxc_writer writer = nullptr;
  double next = 0; // travel since the IMPLE started at which it is due next, m
};

struct vboxc_program {
  vbox_world *world = nullptr;
  /// PRINT, VTK and PS files, made by the first of them (see files()), so a program without
  /// them does not link cairo or the VTK writer.
  std::unique_ptr<vbox::io::RunOutputs, void (*)(vbox::io::RunOutputs *)> files{nullptr, nullptr};
  std::vector<std::pair<int32_t, int32_t>> wallColours; // WALL ... COLOR, for the files
  /// Passes a later WALL COLOR to the files once they exist; set by files(), so a program
  /// without PRINT, VTK or PS refers to no writer (and links no cairo) for its wall colours.
  void (*recolourWall)(vboxc_program *p, int32_t id, int32_t colour) = nullptr;
  uint64_t resumedAt = UINT64_MAX;                      // the step RES restored, if any
  std::string script;
  std::string outDir = "data"; // --out DIR
  bool quiet = false;
  unsigned threads = 0;
  std::vector<std::string> groups;   // the Scene IR's group table
  std::vector<int32_t> worldGroup;   // the world's index of each (they differ after RES)
  vbox::Random random{vbox::Random::kDefaultSeed}; // GEN's generator, saved in every SAV
  double box[4] = {0, 0, 0, 0};                    // left, right, bottom, top
  vbox::io::HistoryRecorder histories;
  std::vector<std::pair<int32_t, int32_t>> plots; // PLOT y-id x-id, drawn at the end
  /// Draws the plots; set by the first PLOT, so a program without one links no plotting code.
  bool (*drawPlots)(vboxc_program *) = nullptr;
  StepOutput stepOutputs[VBOXC_OUTPUT_KINDS];
  DistanceOutput distanceOutputs[VBOXC_OUTPUT_KINDS]; // for the next IMPLE only
  uint64_t stepBarEvery = 1000;
  std::unique_ptr<vbox::progress::StepBar> bar;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  uint64_t stepsRun = 0;      // steps completed by this process (an instability rolls the
                              // world back to its last good state, not this count)
  double lastStepTime = 0;    // s, simulated time after the last completed step
  uint64_t particleSteps = 0; // sum over steps run of the particles present
  double dtMin = INFINITY, dtMax = 0, dtLast = 0; // DT over the steps run (SET FRAC varies it)
  std::string stopReason;
};

namespace {

/// A run stopped by a signal after its checkpoint: not an error, the program ends with 0.
constexpr int kStoppedBySignal = 256;
/// Steps between polls of the stop signal.
constexpr uint64_t kPollSteps = 100;
/// Wall colours a RES takes from its checkpoint at most (one per coloured wall).
constexpr uint64_t kMaxWallColours = 4096;

vbox::World &engine(vboxc_program *p) { return vbox_world_engine(p->world); }

/// The run's PRINT/VTK/PS files, created on first use with the wall colours so far and, after
/// RES, the VTK collection continuing from the restored step.
vbox::io::RunOutputs &files(vboxc_program *p) {
  if (!p->files) {
    p->files = {new vbox::io::RunOutputs(p->outDir), [](vbox::io::RunOutputs *o) { delete o; }};
    for (const auto &[id, colour] : p->wallColours)
      p->files->setWallColour(id, colour);
    p->recolourWall = [](vboxc_program *q, int32_t id, int32_t colour) { q->files->setWallColour(id, colour); };
    if (p->resumedAt != UINT64_MAX)
      (void)p->files->resumed(p->resumedAt); // a failure shows at the first VTK write
  }
  return *p->files;
}

/// A writer's result: 0, or VBOX_ERR_IO with the message as the world's last error.
int written(vboxc_program *p, const vbox::io::IoStatus &status) {
  if (status.ok())
    return 0;
  engine(p).reportFailure(status.message());
  return VBOX_ERR_IO;
}

/// SAV of the world now: at `path`, or DIR/<step>.sav when empty; `saved` gets the path.
int saveCheckpoint(vboxc_program *p, const std::string &path, std::string *saved) {
  char written[4096];
  std::vector<vbox_wall_colour> colours;
  for (const auto &[id, colour] : p->wallColours)
    colours.push_back(vbox_wall_colour{id, colour});
  const int status = vbox_save_checkpoint(p->world, p->random.state().data(), colours.data(), colours.size(),
                                          path.c_str(), p->outDir.c_str(), written, sizeof written);
  if (saved)
    *saved = written;
  return status;
}

int fail(vboxc_program *p, uint32_t line, int status, const char *message) {
  std::fprintf(stderr, "%s:%u: error: %s\n", p->script.c_str(), line, message);
  return status;
}

/// 0 when the runtime call succeeded, else the error reported at `line` and its code.
int checked(vboxc_program *p, uint32_t line, int status) {
  if (status == VBOX_OK)
    return 0;
  return fail(p, line, status, vbox_last_error(p->world));
}
int checked(vboxc_program *p, uint32_t line, vbox::Status status) {
  return checked(p, line, static_cast<int>(status));
}

int inputError(vboxc_program *p, uint32_t line, const vbox::InputError &error) {
  const std::string text = error.location.empty() ? error.message : error.location + ": " + error.message;
  return fail(p, line, VBOX_ERR_INPUT, text.c_str());
}

/// A file name the script writes (EXP, SAV) in the output directory; an absolute one as given.
std::string inOutDir(vboxc_program *p, const char *path) {
  return path[0] == '/' ? std::string(path) : p->outDir + "/" + path;
}

/// The Selector of an op's terms, groups resolved against the world's; an error comes back
/// as its code.
int buildSelector(vboxc_program *p, uint32_t line, const vboxc_term *terms, int32_t count,
                  vbox::Selector &out) {
  out = vbox::Selector();
  for (int32_t i = 0; i < count; ++i) {
    const vboxc_term &t = terms[i];
    const vbox::Join join = t.join ? vbox::Join::Or : vbox::Join::And;
    std::optional<vbox::InputError> error;
    switch (t.kind) {
    case 0: {
      std::optional<vbox::Interval> x, y;
      if (t.hasX)
        x = vbox::Interval{t.xlo, t.xhi};
      if (t.hasY)
        y = vbox::Interval{t.ylo, t.yhi};
      error = out.addBox(x, y, join);
      break;
    }
    case 1: {
      const double qx[4] = {t.qx[0], t.qx[1], t.qx[2], t.qx[3]};
      const double qy[4] = {t.qy[0], t.qy[1], t.qy[2], t.qy[3]};
      error = out.addQuad(qx, qy, join);
      break;
    }
    case 2: error = out.addEllipse(t.ex, t.ey, t.ea, t.eb, join); break;
    default: error = out.addGroup(p->groups.at(t.group), join); break;
    }
    if (error)
      return inputError(p, line, *error);
  }
  if (auto error = out.resolveGroups(engine(p).particles().groupNames()))
    return inputError(p, line, *error);
  return 0;
}

int containsCallback(void *user, double x, double y, int32_t group) {
  return static_cast<const vbox::Selector *>(user)->contains(x, y, group) ? 1 : 0;
}

vbox_selection selection(vbox::Selector &selector) {
  vbox_selection s{};
  if (!selector.empty()) {
    s.contains = containsCallback;
    s.user = &selector;
  }
  return s;
}

/// A selection of the particles a creating command made (their current indices).
vbox_selection created(vboxc_program *p, const vbox::Created &made, std::vector<uint64_t> &ids) {
  const std::vector<uint64_t> &all = engine(p).particles().id;
  ids.clear();
  for (uint32_t i : made.indices)
    ids.push_back(all[i]);
  vbox_selection s{};
  s.ids = ids.data();
  s.count = ids.size();
  return s;
}

/// The COLOR of a creating command, applied to the particles it made.
int colourCreated(vboxc_program *p, uint32_t line, const vbox::Created &made, int32_t colour) {
  std::vector<uint64_t> ids;
  const vbox_selection sel = created(p, made, ids);
  return checked(p, line, vbox_set_colour(p->world, &sel, colour));
}

void usage(const char *program, const char *script) {
  std::printf("usage: %s [-j N] [--out DIR] [--quiet] [--help]\n"
              "Runs the VBOX scene %s, compiled by vboxc.\n"
              "  -j N       threads (default: OMP_NUM_THREADS, else the cores present)\n"
              "  --out DIR  directory for output files (default: data)\n"
              "  --quiet    no progress or summary lines\n"
              "  --help     this text\n",
              program, script);
}

bool parseThreads(const char *text, long &threads) {
  char *end = nullptr;
  errno = 0;
  threads = std::strtol(text, &end, 10);
  return errno == 0 && end && *end == '\0' && threads >= 1 && threads <= 4096;
}

/// Steps from `step` to the next multiple of `every` (every > 0).
uint64_t toMultiple(uint64_t step, uint64_t every) { return every - step % every; }

/// Steps until the next event of the run loop: a HIST record, a step output, a STEPBAR line,
/// a stop-signal poll. Events sit at multiples of their intervals, so a resumed run meets them
/// at the same steps as the uninterrupted one.
uint64_t stepsToNextEvent(vboxc_program *p) {
  const uint64_t step = vbox_step(p->world);
  uint64_t next = toMultiple(step, kPollSteps);
  next = std::min(next, p->histories.stepsToNextRecord(step));
  for (const StepOutput &o : p->stepOutputs)
    if (o.writer)
      next = std::min(next, toMultiple(step, o.steps));
  if (p->bar)
    next = std::min(next, toMultiple(step, p->stepBarEvery));
  return next;
}

/// Writes the step outputs due now.
int writeStepOutputs(vboxc_program *p) {
  const uint64_t step = vbox_step(p->world);
  for (StepOutput &o : p->stepOutputs)
    if (o.writer && step % o.steps == 0 && o.lastStep != step) {
      o.lastStep = step;
      if (int status = o.writer(p))
        return status;
    }
  return 0;
}

/// At an event step of a run: HIST, outputs, STEPBAR; on a stop signal the checkpoint and
/// the resume hint (kStoppedBySignal).
int afterSteps(vboxc_program *p, uint32_t line, double fractionDone) {
  p->histories.record(engine(p));
  if (int status = writeStepOutputs(p))
    return fail(p, line, status, vbox_last_error(p->world));
  const uint64_t step = vbox_step(p->world);
  if (p->bar && step % p->stepBarEvery == 0)
    p->bar->report(step, fractionDone);
  if (const int signal = vbox_stop_signal()) {
    if (p->bar)
      p->bar->endPhase(step);
    std::string saved;
    if (int status = saveCheckpoint(p, "", &saved))
      return fail(p, line, status, vbox_last_error(p->world));
    std::fprintf(stderr, "%s:%u: %s\n", p->script.c_str(), line, vbox_stop_resume_hint(signal, step, saved.c_str()));
    p->stopReason = std::string("signal at step ") + std::to_string(step) + ", checkpoint " + saved;
    return kStoppedBySignal;
  }
  return 0;
}

/// One CYC or IMPLE while the engine runs it: the step observer meets the run's events at
/// their steps inside a single engine call, so no result depends on where events fall.
struct RunInProgress {
  vboxc_program *p = nullptr;
  uint32_t line = 0;
  uint64_t steps = 0;            // CYC: steps to run
  int32_t wall = -1;             // IMPLE: the wall, its distance and its travel at the start
  double distance = 0, start = 0;
  bool distanceOutputs = false;  // IMPLE PRINT/VTK/PS/SAVE d are set
  uint64_t firstStep = 0, nextEvent = 0, handled = UINT64_MAX;
  int status = 0;                // an event's failure or kStoppedBySignal
};

/// The run's progress for STEPBAR: steps done over steps, or travel over distance.
double fractionDone(const RunInProgress &run) {
  if (run.wall < 0)
    return static_cast<double>(vbox_step(run.p->world) - run.firstStep) / static_cast<double>(run.steps);
  const double travel = vbox_wall_travelled(run.p->world, run.wall) - run.start;
  return run.distance > 0 ? std::min(1.0, travel / run.distance) : 1.0;
}

/// The IMPLE outputs due at this step's travel (the engine's end test, travelled >=
/// d (1 - 1e-12), at every multiple of d), each written once.
int writeDistanceOutputs(RunInProgress &run) {
  vboxc_program *p = run.p;
  const double travel = vbox_wall_travelled(p->world, run.wall) - run.start;
  auto reached = [](double moved, double mark) { return moved >= mark * (1.0 - 1e-12); };
  for (DistanceOutput &o : p->distanceOutputs)
    if (o.writer && reached(travel, o.next)) {
      while (reached(travel, o.next))
        o.next += o.distance;
      if (int status = o.writer(p))
        return fail(p, run.line, status, vbox_last_error(p->world));
    }
  return 0;
}

/// The step observer: counts the step and handles what is due at it; true stops the run.
bool observeStep(RunInProgress &run) {
  vboxc_program *p = run.p;
  ++p->stepsRun;
  p->lastStepTime = vbox_time(p->world);
  p->particleSteps += vbox_particle_count(p->world);
  p->dtLast = vbox_time_step(p->world);
  p->dtMin = std::min(p->dtMin, p->dtLast);
  p->dtMax = std::max(p->dtMax, p->dtLast);
  if (run.distanceOutputs && (run.status = writeDistanceOutputs(run)) != 0)
    return true;
  const uint64_t step = vbox_step(p->world);
  if (step < run.nextEvent)
    return false;
  run.handled = step;
  run.status = afterSteps(p, run.line, fractionDone(run));
  run.nextEvent = step + stepsToNextEvent(p);
  return run.status != 0;
}

/// Runs `engineCall` (one vbox_cycle or vbox_run_wall_distance) with the step observer, then
/// handles the last step's events (a poll of the stop signal at least) unless the observer
/// already did or no step was taken.
template <class EngineCall> int observed(RunInProgress &run, EngineCall engineCall) {
  vboxc_program *p = run.p;
  run.firstStep = vbox_step(p->world);
  run.nextEvent = run.firstStep + stepsToNextEvent(p);
  vbox::World &world = engine(p);
  world.setStepObserver([&run] { return observeStep(run); });
  const int status = engineCall();
  world.setStepObserver(nullptr);
  if (int failed = checked(p, run.line, status))
    return failed;
  const uint64_t step = vbox_step(p->world);
  if (run.status != 0 || step == run.handled || step == run.firstStep)
    return run.status;
  return afterSteps(p, run.line, fractionDone(run));
}

/// Reports a failed write; false then.
bool reported(vboxc_program *p, const vbox::io::IoStatus &s) {
  if (!s.ok())
    std::fprintf(stderr, "%s: error: %s\n", p->script.c_str(), s.message().c_str());
  return s.ok();
}

/// DIR/plot_<y>_<x>.png of every PLOT; false (after a message) when one fails.
bool drawPlotFiles(vboxc_program *p) {
  bool ok = true;
  for (const auto &[yId, xId] : p->plots) {
    const vbox::io::History *y = p->histories.find(yId), *x = p->histories.find(xId);
    ok &= reported(p, vbox::draw::drawHistoryPlot(*y, *x, vbox::draw::historyPlotFileName(p->outDir, yId, xId)));
  }
  return ok;
}

/// CPU seconds the process has used (all threads): on a shared machine the fairer measure
/// of a phase's work than the wall clock (docs/compiler.md, Measurements).
double processCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// Writes DIR/hist_<id>.csv for every HIST, then the PLOT pictures; false (after a message)
/// when one fails.
bool writeHistories(vboxc_program *p) {
  bool ok = reported(p, p->histories.write(p->outDir));
  if (p->drawPlots)
    ok &= p->drawPlots(p);
  return ok;
}

/// Runs `cycle` between the STEPBAR phase lines and, unless quiet, reports the phase's speed:
/// steps, wall and CPU seconds, particle-steps per second (the benchmark figure of
/// docs/compiler.md) and the neighbour-list builds it took.
template <class Cycle>
int timedRun(vboxc_program *p, uint32_t line, const std::string &phase, const char *kernels, Cycle cycle) {
  const uint64_t step0 = vbox_step(p->world);
  const uint64_t particles = vbox_particle_count(p->world);
  const uint64_t builds0 = vbox_list_builds(p->world);
  if (p->bar)
    p->bar->beginPhase(phase, step0);
  const auto start = std::chrono::steady_clock::now();
  const double cpuStart = processCpuSeconds();
  const int status = cycle();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double cpuSeconds = processCpuSeconds() - cpuStart;
  const uint64_t steps = vbox_step(p->world) - step0;
  if (p->bar && status != kStoppedBySignal)
    p->bar->endPhase(vbox_step(p->world));
  if (!p->quiet && status == 0)
    std::printf("%s:%u: %llu steps of %llu particles in %.3f s (CPU %.3f s), %.3g particle-steps/s, "
                "%llu list builds, %s\n",
                p->script.c_str(), line, static_cast<unsigned long long>(steps),
                static_cast<unsigned long long>(particles), seconds, cpuSeconds,
                seconds > 0 ? static_cast<double>(steps) * static_cast<double>(particles) / seconds : 0.0,
                static_cast<unsigned long long>(vbox_list_builds(p->world) - builds0), kernels);
  return status;
}

/// Whether every particle holds the material fields the plan's kernels have as literals.
bool holdsMaterial(const vbox::ParticleStore &s, const vboxc_kernel_plan &plan) {
  const uint32_t u = plan.uniformFields;
  auto all = [&](uint32_t bit, const auto &values, double value) {
    return !(u & bit) || std::all_of(values.begin(), values.end(), [&](auto v) { return v == value; });
  };
  return all(VBOX_UNIFORM_FRIC, s.fric, plan.fric) && all(VBOX_UNIFORM_DAMP, s.damp, plan.damp) &&
         all(VBOX_UNIFORM_KN, s.kn, plan.kn) && all(VBOX_UNIFORM_KS, s.ks, plan.ks) &&
         all(VBOX_UNIFORM_SHEAR, s.shear, plan.shear) && all(VBOX_UNIFORM_POISS, s.poiss, plan.poiss) &&
         all(VBOX_UNIFORM_MODEL, s.model, plan.model);
}

/// Installs the phase's kernels when the world's state is what they were compiled for, else
/// the reference path (and says why, unless quiet); returns which kernels the run uses. A
/// world without an intact bond gets the plan's force kernel without bond code, if it has one.
const char *useKernels(vboxc_program *p, uint32_t line, const vboxc_kernel_plan *plan) {
  if (!plan) {
    vbox_set_step_kernels(p->world, 0, nullptr, nullptr);
    return "generic kernels";
  }
  vbox_kernel_config config{};
  vbox_kernel_config_get(p->world, &config);
  bool fits = (config.features & plan->offFeatures) == 0 && holdsMaterial(engine(p).particles(), *plan);
  if (fits && plan->gravityBound)
    fits = config.gx == plan->gx && config.gy == plan->gy;
  if (!fits) {
    if (!p->quiet)
      std::fprintf(stderr, "%s:%u: note: the state differs from what vboxc compiled for; "
                           "this run uses the generic kernels\n", p->script.c_str(), line);
    vbox_set_step_kernels(p->world, 0, nullptr, nullptr);
    return "generic kernels";
  }
  constexpr uint32_t kBonds = VBOX_FEAT_CONTACT_BONDS | VBOX_FEAT_ELASTIC_BONDS;
  if (plan->unbondedForces && (config.features & kBonds) == 0) {
    vbox_set_step_kernels(p->world, ~(plan->offFeatures | kBonds), plan->unbondedForces, plan->integrate);
    return "specialised kernels without bonds";
  }
  vbox_set_step_kernels(p->world, ~plan->offFeatures, plan->forces, plan->integrate);
  return "specialised kernels";
}

/// The engine's one-time warnings (a physically deep contact, a wall crossing), on stderr with the script name.
void printEngineWarning(void *user, const char *message) {
  std::fprintf(stderr, "%s: warning: %s\n", static_cast<vboxc_program *>(user)->script.c_str(), message);
}

/// The engine's instability hook: the last good state (restored by the guard) as a checkpoint.
void saveBeforeInstability(void *user, vbox_world *) {
  auto *p = static_cast<vboxc_program *>(user);
  std::string saved;
  const uint64_t step = vbox_step(p->world);
  // The guard's message is the world's last error; a failed save must not replace it.
  const std::string guard = vbox_last_error(p->world);
  if (saveCheckpoint(p, "", &saved) == 0)
    std::fprintf(stderr, "%s: note: the last good state, step %llu, is saved in %s\n", p->script.c_str(),
                 static_cast<unsigned long long>(step), saved.c_str());
  engine(p).reportFailure(guard);
}

std::string numberText(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

/// The world's group index of a Scene IR group index (kNoGroup stays).
int32_t worldGroup(vboxc_program *p, int32_t group) {
  return group < 0 ? group : p->worldGroup.at(static_cast<std::size_t>(group));
}

} // namespace

extern "C" {

vboxc_program *vboxc_begin(int argc, char **argv, const char *script, const char *const *groups,
                           int32_t groupCount, int *exitCode) {
  auto *p = new vboxc_program;
  p->script = script;
  long threads = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      usage(argv[0], script);
      *exitCode = 0;
      delete p;
      return nullptr;
    }
    if (arg == "--quiet") {
      p->quiet = true;
    } else if ((arg == "-j" || arg == "--out") && i + 1 < argc) {
      const char *value = argv[++i];
      if (arg == "--out") {
        p->outDir = value;
      } else if (!parseThreads(value, threads)) {
        std::fprintf(stderr, "%s: error: -j needs a thread count from 1 to 4096, not '%s'\n", argv[0], value);
        *exitCode = 2;
        delete p;
        return nullptr;
      }
    } else {
      std::fprintf(stderr, "%s: error: unknown option '%s' (try --help)\n", argv[0], arg.c_str());
      *exitCode = 2;
      delete p;
      return nullptr;
    }
  }
  p->world = vbox_create();
  if (!p->world) {
    std::fprintf(stderr, "%s: error: out of memory\n", script);
    *exitCode = 1;
    delete p;
    return nullptr;
  }
  if (threads > 0)
    vbox_set_param(p->world, VBOX_PARAM_THREADS, static_cast<double>(threads));
  p->threads = threads > 0 ? static_cast<unsigned>(threads) : 0;
  for (int32_t g = 0; g < groupCount; ++g) {
    p->groups.emplace_back(groups[g]);
    p->worldGroup.push_back(g);
    // A fresh world numbers groups as registered, so IR group indices are the world's.
    if (vbox_group_index(p->world, groups[g]) != g) {
      std::fprintf(stderr, "%s: error: group table out of step at '%s'\n", script, groups[g]);
      *exitCode = 1;
      vbox_destroy(p->world);
      delete p;
      return nullptr;
    }
  }
  vbox_set_instability_hook(p->world, saveBeforeInstability, p);
  vbox_set_warning_hook(p->world, printEngineWarning, p);
  p->bar = std::make_unique<vbox::progress::StepBar>(vbox::progress::stepBarModeFor(STDERR_FILENO, p->quiet));
  vbox_stop_handlers_install();
  return p;
}

int vboxc_end(vboxc_program *p, int status) {
  vbox_stop_handlers_remove();
  if (status == kStoppedBySignal)
    status = 0; // the checkpoint is written; the hint said how to continue
  if (!writeHistories(p) && status == 0)
    status = VBOX_ERR_IO;
  vbox::progress::RunSummary s;
  s.script = p->script;
  s.particles = vbox_particle_count(p->world);
  s.steps = p->stepsRun;
  s.particleSteps = p->particleSteps;
  s.simulatedTime = p->stepsRun ? p->lastStepTime : vbox_time(p->world);
  if (status == VBOX_ERR_INSTABILITY) {
    s.restored = true;
    s.restoredStep = vbox_step(p->world);
  }
  if (p->dtMax > 0) {
    s.dtMin = p->dtMin;
    s.dtMax = p->dtMax;
    s.dtLast = p->dtLast;
  }
  s.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - p->start).count();
  s.threads = p->threads > 0 ? p->threads : engine(p).plan().threads > 0
                                                ? static_cast<unsigned>(engine(p).plan().threads)
                                                : static_cast<unsigned>(std::max(1L, sysconf(_SC_NPROCESSORS_ONLN)));
  s.intactBonds = vbox_bond_count_intact(p->world);
  s.brokenBonds = vbox_bond_count_broken(p->world);
  s.removedParticles = vbox_removed_count(p->world);
  vbox_energy energy{};
  vbox_energy_get(p->world, &energy);
  s.energyResidual = std::fabs(energy.relativeResidual);
  vbox_deep_overlaps deep{};
  vbox_deep_overlaps_get(p->world, &deep);
  s.deepContacts = deep.contacts;
  s.deepestOverlap = deep.deepestRatio;
  s.deepestStep = deep.deepestStep;
  s.deepestId = deep.deepestId;
  s.wallCrossings = vbox_wall_crossings_get(p->world);
  s.exitCode = status;
  s.stopReason = !p->stopReason.empty() ? p->stopReason
                 : status == VBOX_ERR_INSTABILITY ? "instability"
                 : status != 0 ? "error (exit code " + std::to_string(status) + ")"
                               : "";
  if (!p->quiet)
    std::printf("%s", vbox::progress::formatSummary(s).c_str());
  mkdir(p->outDir.c_str(), 0777);
  if (const vbox::io::IoStatus written = vbox::progress::writeSummaryJson(s, p->outDir + "/summary.json");
      !written.ok()) {
    std::fprintf(stderr, "%s: error: %s\n", p->script.c_str(), written.message().c_str());
    if (status == 0)
      status = VBOX_ERR_IO;
  }
  p->files.reset();
  vbox_destroy(p->world);
  delete p;
  return status;
}

double vboxc_top(vboxc_program *p) { return vbox_top(p->world, nullptr); }
double vboxc_box_left(vboxc_program *p) { return p->box[0]; }
double vboxc_box_right(vboxc_program *p) { return p->box[1]; }
double vboxc_box_bottom(vboxc_program *p) { return p->box[2]; }

int vboxc_box(vboxc_program *p, uint32_t line, double left, double right, double bottom, double height) {
  p->box[0] = left;
  p->box[1] = right;
  p->box[2] = bottom;
  p->box[3] = bottom + height;
  return checked(p, line, vbox_set_box(p->world, left, bottom, right, bottom + height));
}

int vboxc_set_param(vboxc_program *p, uint32_t line, int32_t param, double value) {
  return checked(p, line, vbox_set_param(p->world, param, value));
}

int vboxc_seed(vboxc_program *p, uint32_t, double seed) {
  p->random.reseed(static_cast<std::uint64_t>(seed));
  return 0;
}

int vboxc_set_gravity(vboxc_program *p, uint32_t line, double gx, double gy) {
  if (int status = checked(p, line, vbox_set_param(p->world, VBOX_PARAM_GRAVITY_X, gx)))
    return status;
  return checked(p, line, vbox_set_param(p->world, VBOX_PARAM_GRAVITY_Y, gy));
}

int vboxc_wall_create(vboxc_program *p, uint32_t line, int32_t id, double x1, double y1, double x2,
                      double y2, double kn, double ks, double fric, int32_t colour) {
  vboxc_wall_colour(p, line, id, colour);
  return checked(p, line, vbox_wall_create(p->world, id, x1, y1, x2, y2, kn, ks, fric));
}

int vboxc_wall_colour(vboxc_program *p, uint32_t, int32_t id, int32_t colour) {
  p->wallColours.emplace_back(id, colour);
  if (p->recolourWall)
    p->recolourWall(p, id, colour);
  return 0;
}

int vboxc_wall_modify(vboxc_program *p, uint32_t line, int32_t id, uint32_t mask, double xv,
                      double yv, double fric, double kn, double ks) {
  // The C ABI sets both velocity components; codegen passes the one not named in the
  // script as the value it last set (0 from creation).
  if (mask & 3u)
    if (int status = checked(p, line, vbox_wall_set_velocity(p->world, id, xv, yv)))
      return status;
  uint32_t props = 0;
  if (mask & 4u)
    props |= VBOX_MAT_FRIC;
  if (mask & 8u)
    props |= VBOX_MAT_KN;
  if (mask & 16u)
    props |= VBOX_MAT_KS;
  if (props == 0)
    return 0;
  return checked(p, line, vbox_wall_set_properties(p->world, id, props, kn, ks, fric));
}

int vboxc_ball(vboxc_program *p, uint32_t line, int64_t id, double x, double y, double r,
               int32_t colour, int32_t group) {
  vbox::Created made;
  if (int status = checked(p, line, vbox::runBall(engine(p), vbox::BallRequest{id, x, y, r}, worldGroup(p, group), made)))
    return status;
  return colourCreated(p, line, made, colour);
}

int vboxc_generate(vboxc_program *p, uint32_t line, uint64_t num, const double *radii,
                   int32_t radiusCount, double xlo, double xhi, double ylo, double yhi,
                   int32_t colour, int32_t group) {
  vbox::GenRequest request;
  request.num = num;
  request.radii.assign(radii, radii + radiusCount);
  request.xMin = xlo;
  request.xMax = xhi;
  request.yMin = ylo;
  request.yMax = yhi;
  vbox::Created made;
  if (int status = checked(p, line, vbox::runGen(engine(p), p->random, request, worldGroup(p, group), made)))
    return status;
  if (!p->quiet)
    std::printf("%s:%u: gen placed %zu of %llu particles%s\n", p->script.c_str(), line,
                made.indices.size(), static_cast<unsigned long long>(num), made.full ? " (region full)" : "");
  return colourCreated(p, line, made, colour);
}

int vboxc_gline(vboxc_program *p, uint32_t line, double x1, double y1, double x2, double y2,
                double r, double cratio, uint32_t mask, double kn, double ks, double fric,
                int32_t colour, int32_t group) {
  vbox::Created made;
  if (int status = checked(p, line, vbox::runGLine(engine(p), vbox::GLineRequest{x1, y1, x2, y2, r, cratio},
                                                   worldGroup(p, group), made)))
    return status;
  if (int status = colourCreated(p, line, made, colour))
    return status;
  if (mask == 0)
    return 0;
  vbox_material m{};
  m.kn = kn;
  m.ks = ks;
  m.fric = fric;
  std::vector<uint64_t> ids;
  const vbox_selection sel = created(p, made, ids);
  return checked(p, line, vbox_set_material(p->world, &sel, mask, &m));
}

#define VBOXC_OVER_RANGE(call)                                                                    \
  vbox::Selector range;                                                                           \
  if (int status = buildSelector(p, line, terms, count, range))                                   \
    return status;                                                                                \
  const vbox_selection sel = selection(range);                                                    \
  return checked(p, line, call)

int vboxc_set_material(vboxc_program *p, uint32_t line, const vboxc_term *terms, int32_t count,
                       uint32_t mask, const vbox_material *m) {
  VBOXC_OVER_RANGE(vbox_set_material(p->world, &sel, mask, m));
}
int vboxc_set_colour(vboxc_program *p, uint32_t line, const vboxc_term *terms, int32_t count,
                     int32_t colour) {
  VBOXC_OVER_RANGE(vbox_set_colour(p->world, &sel, colour));
}
int vboxc_set_group(vboxc_program *p, uint32_t line, const vboxc_term *terms, int32_t count,
                    int32_t group) {
  VBOXC_OVER_RANGE(vbox_set_group(p->world, &sel, worldGroup(p, group)));
}
int vboxc_bond_elastic(vboxc_program *p, uint32_t line, const vboxc_term *terms, int32_t count,
                       double ebmod, double gbmod, double tstrength, double sstrength,
                       double tolerate, double rext) {
  VBOXC_OVER_RANGE(vbox_bond_elastic(p->world, &sel, ebmod, gbmod, tstrength, sstrength, tolerate,
                                     rext, 0, 0.0));
}
int vboxc_bond_contact(vboxc_program *p, uint32_t line, const vboxc_term *terms, int32_t count,
                       double nbond, double sbond, double tolerate, double rext) {
  VBOXC_OVER_RANGE(vbox_bond_contact(p->world, &sel, nbond, sbond, tolerate, rext));
}
int vboxc_bond_break(vboxc_program *p, uint32_t line, const vboxc_term *terms, int32_t count) {
  VBOXC_OVER_RANGE(vbox_bond_break(p->world, &sel));
}
int vboxc_fix(vboxc_program *p, uint32_t line, const vboxc_term *terms, int32_t count, uint32_t axes) {
  VBOXC_OVER_RANGE(vbox_fix(p->world, &sel, axes));
}
int vboxc_free(vboxc_program *p, uint32_t line, const vboxc_term *terms, int32_t count, uint32_t axes) {
  VBOXC_OVER_RANGE(vbox_free(p->world, &sel, axes));
}
int vboxc_velocity(vboxc_program *p, uint32_t line, const vboxc_term *terms, int32_t count,
                   uint32_t mask, double xv, double yv, double spin) {
  VBOXC_OVER_RANGE(vbox_set_velocity(p->world, &sel, mask, xv, yv, spin));
}
#undef VBOXC_OVER_RANGE

int vboxc_delete(vboxc_program *p, uint32_t line, const vboxc_term *terms, int32_t count) {
  vbox::Selector range;
  if (int status = buildSelector(p, line, terms, count, range))
    return status;
  std::size_t deleted = 0;
  return checked(p, line, vbox::runDelete(engine(p), range, deleted));
}

int vboxc_export(vboxc_program *p, uint32_t line, const vboxc_term *terms, int32_t count,
                 const char *path, int32_t withGroup) {
  vbox::Selector range;
  if (int status = buildSelector(p, line, terms, count, range))
    return status;
  mkdir(p->outDir.c_str(), 0777); // an existing directory is fine; the writer reports the rest
  std::size_t written = 0;
  return checked(p, line, vbox::runExport(engine(p), inOutDir(p, path), range, withGroup != 0, written));
}

int vboxc_load(vboxc_program *p, uint32_t line, const char *path, double scale, int32_t hasX,
               double xlo, double xhi, int32_t hasY, double ylo, double yhi) {
  vbox::LoadRequest request;
  request.scale = scale;
  if (hasX)
    request.x = vbox::Interval{xlo, xhi};
  if (hasY)
    request.y = vbox::Interval{ylo, yhi};
  vbox::Created made;
  return checked(p, line, vbox::runLoad(engine(p), path, request, made));
}

int vboxc_history(vboxc_program *p, uint32_t line, int32_t id, uint64_t interval, int32_t quantity, int32_t wall) {
  static_assert(VBOXC_HIST_STEP == static_cast<int>(vbox::io::HistoryQuantity::Step) &&
                    VBOXC_HIST_RESIDUAL == static_cast<int>(vbox::io::HistoryQuantity::Residual) &&
                    VBOXC_HIST_WALL_XFORCE == static_cast<int>(vbox::io::HistoryQuantity::WallXForce) &&
                    VBOXC_HIST_WALL_YDISP == static_cast<int>(vbox::io::HistoryQuantity::WallYDisp) &&
                    VBOXC_HIST_QUANTITIES == vbox::io::kHistoryQuantities,
                "the C ABI's HIST quantities are io::HistoryQuantity's values");
  if (quantity < 0 || quantity >= VBOXC_HIST_QUANTITIES)
    return fail(p, line, VBOX_ERR_INPUT, "HIST of an unknown quantity");
  const std::string error =
      p->histories.add(engine(p), id, interval, static_cast<vbox::io::HistoryQuantity>(quantity), wall);
  return error.empty() ? 0 : fail(p, line, VBOX_ERR_INPUT, error.c_str());
}

int vboxc_plot(vboxc_program *p, uint32_t line, int32_t yId, int32_t xId) {
  for (int32_t id : {yId, xId})
    if (!p->histories.find(id))
      return fail(p, line, VBOX_ERR_INPUT, ("PLOT: no HIST with ID " + std::to_string(id) + " before it").c_str());
  p->plots.emplace_back(yId, xId);
  p->drawPlots = drawPlotFiles;
  return 0;
}

int vboxc_stepbar(vboxc_program *p, uint32_t, uint64_t steps) {
  p->stepBarEvery = steps > 0 ? steps : 1000;
  return 0;
}

int vboxc_every_steps(vboxc_program *p, uint32_t, int32_t kind, uint64_t steps, vboxc_writer writer) {
  StepOutput &o = p->stepOutputs[kind];
  o.steps = steps;
  o.writer = steps > 0 ? writer : nullptr;
  return 0;
}

int vboxc_every_distance(vboxc_program *p, uint32_t, int32_t kind, double distance, vboxc_writer writer) {
  DistanceOutput &o = p->distanceOutputs[kind];
  o.distance = distance;
  o.writer = distance > 0 ? writer : nullptr;
  o.next = distance;
  return 0;
}

int vboxc_write_print(vboxc_program *p) { return written(p, files(p).print(engine(p))); }
int vboxc_write_vtk(vboxc_program *p) { return written(p, files(p).vtk(engine(p))); }
int vboxc_write_ps(vboxc_program *p) { return written(p, files(p).ps(engine(p))); }
int vboxc_write_sav(vboxc_program *p) { return saveCheckpoint(p, "", nullptr); }

int vboxc_save(vboxc_program *p, uint32_t line, const char *path) {
  const std::string target = path[0] ? inOutDir(p, path) : std::string();
  if (!target.empty())
    mkdir(p->outDir.c_str(), 0777);
  return checked(p, line, saveCheckpoint(p, target, nullptr));
}

int vboxc_restore(vboxc_program *p, uint32_t line, const char *path, uint32_t compiledOff) {
  uint64_t rng[4] = {0, 0, 0, 0};
  uint64_t features = 0, colourCount = 0;
  std::vector<vbox_wall_colour> colours(kMaxWallColours);
  if (int status = checked(p, line, vbox_restore(p->world, path, rng, &features, colours.data(), colours.size(),
                                                 &colourCount)))
    return status;
  p->random.setState({rng[0], rng[1], rng[2], rng[3]});
  for (uint64_t k = 0; k < colourCount; ++k)
    vboxc_wall_colour(p, line, colours[k].id, colours[k].colour);
  vbox::World &world = engine(p);
  for (std::size_t g = 0; g < p->groups.size(); ++g)
    p->worldGroup[g] = vbox::groupFor(world, p->groups[g]);
  const double *box = world.box(); // xmin, ymin, xmax, ymax
  p->box[0] = box[0];
  p->box[1] = box[2];
  p->box[2] = box[1];
  p->box[3] = box[3];
  if (!p->quiet && (features & compiledOff) != 0)
    std::fprintf(stderr, "%s:%u: note: the checkpoint uses features this program was compiled without "
                         "(bits 0x%llx); its runs use the generic kernels\n",
                 p->script.c_str(), line, static_cast<unsigned long long>(features & compiledOff));
  p->resumedAt = world.step();
  if (p->files)
    return checked(p, line, written(p, p->files->resumed(p->resumedAt)));
  return 0;
}

int vboxc_run(vboxc_program *p, uint32_t line, const vboxc_kernel_plan *plan, uint64_t steps) {
  const char *kernels = useKernels(p, line, plan);
  return timedRun(p, line, "CYC " + std::to_string(steps), kernels, [&] {
    RunInProgress run{p, line};
    run.steps = steps;
    return observed(run, [&] { return vbox_cycle(p->world, steps); });
  });
}

int vboxc_run_wall(vboxc_program *p, uint32_t line, const vboxc_kernel_plan *plan, int32_t wall,
                   double distance) {
  const char *kernels = useKernels(p, line, plan);
  const int status = timedRun(p, line, "IMPLE " + numberText(distance) + " m", kernels, [&] {
    RunInProgress run{p, line};
    run.wall = wall;
    run.distance = distance;
    run.start = vbox_wall_travelled(p->world, wall);
    for (const DistanceOutput &o : p->distanceOutputs)
      run.distanceOutputs |= o.writer != nullptr;
    return observed(run, [&] { return vbox_run_wall_distance(p->world, wall, distance, 0); });
  });
  for (DistanceOutput &o : p->distanceOutputs)
    o = DistanceOutput{};
  return status;
}

} // extern "C"
