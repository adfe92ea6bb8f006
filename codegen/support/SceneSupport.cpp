// SceneSupport: the support code of generated scene programs, compiled to bitcode and linked
// into each scene module, so its small functions inline into `main` with the scene's literal
// arguments (STYLE.md §4). It owns the program's options, the error reports at script lines,
// RANGE terms as the scene area's Selector, GEN/GLINE/BALL placement, EXP and LOAD files.
#include "SceneSupport.h"

#include "generate/GenPlacement.h"
#include "io/XyrFile.h"
#include "select/Selector.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <sys/stat.h>
#include <vector>

/// One HIST: what it records and the rows so far.
struct History {
  int32_t id = 0;
  uint64_t interval = 1;
  int32_t quantity = 0;
  std::vector<std::pair<uint64_t, double>> rows; // step, value
};

struct vboxc_program {
  vbox_world *world = nullptr;
  std::string script;
  std::string outDir = "data"; // --out DIR
  bool quiet = false;
  std::vector<std::string> groups;
  vbox::Selector selector; // the RANGE of the op being run
  vbox::Random random{vbox::Random::kDefaultSeed};
  double box[4] = {0, 0, 0, 0}; // left, right, bottom, top
  std::vector<History> histories;
};

namespace {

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

int inputError(vboxc_program *p, uint32_t line, const vbox::InputError &error) {
  return fail(p, line, VBOX_ERR_INPUT, error.message.c_str());
}

/// Builds the program's Selector from the op's terms; an error comes back as its code.
int buildSelector(vboxc_program *p, uint32_t line, const vboxc_term *terms, int32_t count) {
  p->selector = vbox::Selector();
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
      error = p->selector.addBox(x, y, join);
      break;
    }
    case 1: {
      const double qx[4] = {t.qx[0], t.qx[1], t.qx[2], t.qx[3]};
      const double qy[4] = {t.qy[0], t.qy[1], t.qy[2], t.qy[3]};
      error = p->selector.addQuad(qx, qy, join);
      break;
    }
    case 2: error = p->selector.addEllipse(t.ex, t.ey, t.ea, t.eb, join); break;
    default: error = p->selector.addGroup(p->groups.at(t.group), join); break;
    }
    if (error)
      return inputError(p, line, *error);
  }
  if (auto error = p->selector.resolveGroups(p->groups))
    return inputError(p, line, *error);
  return 0;
}

int containsCallback(void *user, double x, double y, int32_t group) {
  return static_cast<const vbox::Selector *>(user)->contains(x, y, group) ? 1 : 0;
}

vbox_selection selection(vboxc_program *p) {
  vbox_selection s{};
  if (!p->selector.empty()) {
    s.contains = containsCallback;
    s.user = &p->selector;
  }
  return s;
}

/// A selection of exactly the particles with these stable ids.
vbox_selection byIds(const std::vector<uint64_t> &ids) {
  vbox_selection s{};
  s.ids = ids.data();
  s.count = ids.size();
  return s;
}

/// Adds particles with colour and group; `ids` receives their stable ids.
int addParticles(vboxc_program *p, uint32_t line, const double *x, const double *y,
                 const double *r, std::size_t n, int32_t colour, int32_t group,
                 std::vector<uint64_t> &ids) {
  ids.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    if (int status = checked(p, line, vbox_add_particle(p->world, x[i], y[i], r[i], group, &ids[i])))
      return status;
  const vbox_selection added = byIds(ids);
  return checked(p, line, vbox_set_colour(p->world, &added, colour));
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

/// Records every HIST due at the current step.
void recordHistories(vboxc_program *p) {
  const uint64_t step = vbox_step(p->world);
  for (History &h : p->histories) {
    if (step % h.interval != 0 || (!h.rows.empty() && h.rows.back().first == step))
      continue;
    double value = 0;
    vbox_energy energy{};
    switch (h.quantity) {
    case 0: value = static_cast<double>(step); break;
    case 1: value = vbox_time(p->world); break;
    case 2: vbox_energy_get(p->world, &energy); value = energy.kinetic; break;
    case 3: value = static_cast<double>(vbox_bond_count_intact(p->world)); break;
    default: vbox_energy_get(p->world, &energy); value = energy.relativeResidual; break;
    }
    h.rows.emplace_back(step, value);
  }
}

/// Steps until the next HIST record is due (0: none is defined).
uint64_t stepsToNextRecord(vboxc_program *p) {
  const uint64_t step = vbox_step(p->world);
  uint64_t next = 0;
  for (const History &h : p->histories) {
    const uint64_t k = h.interval - step % h.interval;
    next = next == 0 ? k : std::min(next, k);
  }
  return next;
}

/// Writes DIR/hist_<id>.csv for every HIST; false (after a message) when one fails.
bool writeHistories(vboxc_program *p) {
  static const char *names[] = {"step", "time", "kinetic", "bonds", "residual"};
  bool ok = true;
  for (const History &h : p->histories) {
    std::string text = std::string("step,") + names[h.quantity] + "\n";
    char row[64];
    for (const auto &[step, value] : h.rows) {
      std::snprintf(row, sizeof row, "%llu,%.17g\n", static_cast<unsigned long long>(step), value);
      text += row;
    }
    mkdir(p->outDir.c_str(), 0777);
    const std::string path = p->outDir + "/hist_" + std::to_string(h.id) + ".csv";
    std::FILE *out = std::fopen(path.c_str(), "w");
    const bool written = out && std::fwrite(text.data(), 1, text.size(), out) == text.size();
    if (!out || std::fclose(out) != 0 || !written) {
      std::fprintf(stderr, "%s: error: cannot write '%s'\n", p->script.c_str(), path.c_str());
      ok = false;
    }
  }
  return ok;
}

/// Runs `cycle` and, unless quiet, reports the phase's speed: steps, seconds and
/// particle-steps per second (the benchmark figure of docs/compiler.md).
template <class Cycle> int timedRun(vboxc_program *p, uint32_t line, Cycle cycle) {
  const uint64_t step0 = vbox_step(p->world);
  const uint64_t particles = vbox_particle_count(p->world);
  const auto start = std::chrono::steady_clock::now();
  const int status = checked(p, line, cycle());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const uint64_t steps = vbox_step(p->world) - step0;
  if (!p->quiet && status == 0)
    std::printf("%s:%u: %llu steps of %llu particles in %.3f s, %.3g particle-steps/s\n",
                p->script.c_str(), line, static_cast<unsigned long long>(steps),
                static_cast<unsigned long long>(particles), seconds,
                seconds > 0 ? static_cast<double>(steps) * static_cast<double>(particles) / seconds : 0.0);
  return status;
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
  for (int32_t g = 0; g < groupCount; ++g) {
    p->groups.emplace_back(groups[g]);
    // A fresh world numbers groups as registered, so IR group indices are the world's.
    if (vbox_group_index(p->world, groups[g]) != g) {
      std::fprintf(stderr, "%s: error: group table out of step at '%s'\n", script, groups[g]);
      *exitCode = 1;
      vbox_destroy(p->world);
      delete p;
      return nullptr;
    }
  }
  return p;
}

int vboxc_end(vboxc_program *p, int status) {
  if (!writeHistories(p) && status == 0)
    status = VBOX_ERR_IO;
  if (!p->quiet && status == 0)
    std::printf("%s: done: %llu particles, step %llu, t = %.6g s, %llu bonds intact, %llu removed\n",
                p->script.c_str(), static_cast<unsigned long long>(vbox_particle_count(p->world)),
                static_cast<unsigned long long>(vbox_step(p->world)), vbox_time(p->world),
                static_cast<unsigned long long>(vbox_bond_count_intact(p->world)),
                static_cast<unsigned long long>(vbox_removed_count(p->world)));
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
                      double y2, double kn, double ks, double fric) {
  return checked(p, line, vbox_wall_create(p->world, id, x1, y1, x2, y2, kn, ks, fric));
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

int vboxc_ball(vboxc_program *p, uint32_t line, double x, double y, double r, int32_t colour,
               int32_t group) {
  std::vector<uint64_t> ids;
  return addParticles(p, line, &x, &y, &r, 1, colour, group, ids);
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
  if (auto error = vbox::validateGen(request))
    return inputError(p, line, *error);
  vbox_particle_view view{};
  vbox_particles_view(p->world, &view);
  const vbox::ExistingDisks existing{{view.x, view.n}, {view.y, view.n}, {view.radius, view.n}};
  const vbox::GenResult placed = vbox::placeParticles(request, existing, p->random);
  std::vector<uint64_t> ids;
  if (int status = addParticles(p, line, placed.x.data(), placed.y.data(), placed.r.data(),
                                placed.x.size(), colour, group, ids))
    return status;
  if (!p->quiet)
    std::printf("%s:%u: gen placed %zu of %llu particles%s\n", p->script.c_str(), line,
                placed.x.size(), static_cast<unsigned long long>(num),
                placed.full ? " (region full)" : "");
  return 0;
}

int vboxc_gline(vboxc_program *p, uint32_t line, double x1, double y1, double x2, double y2,
                double r, double cratio, uint32_t mask, double kn, double ks, double fric,
                int32_t colour, int32_t group) {
  const double length = std::hypot(x2 - x1, y2 - y1);
  const double spacing = 2.0 * r * cratio;
  const std::size_t n = static_cast<std::size_t>(std::floor(length / spacing + 1e-9)) + 1;
  std::vector<double> xs(n), ys(n), rs(n, r);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = n > 1 ? static_cast<double>(i) * spacing / length : 0.0;
    xs[i] = x1 + t * (x2 - x1);
    ys[i] = y1 + t * (y2 - y1);
  }
  std::vector<uint64_t> ids;
  if (int status = addParticles(p, line, xs.data(), ys.data(), rs.data(), n, colour, group, ids))
    return status;
  if (mask == 0)
    return 0;
  vbox_material m{};
  m.kn = kn;
  m.ks = ks;
  m.fric = fric;
  const vbox_selection added = byIds(ids);
  return checked(p, line, vbox_set_material(p->world, &added, mask, &m));
}

#define VBOXC_OVER_RANGE(call)                                                                    \
  if (int status = buildSelector(p, line, terms, count))                                          \
    return status;                                                                                \
  const vbox_selection sel = selection(p);                                                        \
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
  VBOXC_OVER_RANGE(vbox_set_group(p->world, &sel, group));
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
int vboxc_delete(vboxc_program *p, uint32_t line, const vboxc_term *terms, int32_t count) {
  VBOXC_OVER_RANGE(vbox_delete(p->world, &sel));
}
#undef VBOXC_OVER_RANGE

int vboxc_export(vboxc_program *p, uint32_t line, const vboxc_term *terms, int32_t count,
                 const char *path, int32_t withGroup) {
  if (int status = buildSelector(p, line, terms, count))
    return status;
  vbox_particle_view view{};
  vbox_particles_view(p->world, &view);
  vbox::io::ParticleColumns columns;
  columns.x = {view.x, view.n};
  columns.y = {view.y, view.n};
  columns.radius = {view.radius, view.n};
  columns.group = {view.group, view.n};
  std::vector<std::size_t> chosen;
  p->selector.select(columns.x, columns.y, columns.group, chosen);
  std::vector<std::uint32_t> indices(chosen.begin(), chosen.end());
  mkdir(p->outDir.c_str(), 0777); // an existing directory is fine; the writer reports the rest
  const vbox::io::IoStatus written = vbox::io::writeXyr(columns, p->groups, indices, withGroup != 0,
                                                        p->outDir + "/" + path);
  return written.ok() ? 0 : fail(p, line, VBOX_ERR_IO, written.message().c_str());
}

int vboxc_load(vboxc_program *p, uint32_t line, const char *path, double scale, int32_t hasX,
               double xlo, double xhi, int32_t hasY, double ylo, double yhi) {
  std::vector<vbox::io::XyrRow> rows;
  const vbox::io::IoStatus read = vbox::io::readXyr(path, rows);
  if (!read.ok())
    return fail(p, line, VBOX_ERR_IO, read.message().c_str());
  for (const vbox::io::XyrRow &row : rows) {
    const double x = row.x * scale, y = row.y * scale, r = row.r * scale;
    if ((hasX && !(x >= xlo && x < xhi)) || (hasY && !(y >= ylo && y < yhi)))
      continue;
    int32_t group = -1;
    if (!row.group.empty()) {
      group = vbox_group_index(p->world, row.group.c_str());
      if (group == static_cast<int32_t>(p->groups.size()))
        p->groups.push_back(row.group);
    }
    if (int status = checked(p, line, vbox_add_particle(p->world, x, y, r, group, nullptr)))
      return status;
  }
  return 0;
}

/// Installs the phase's kernels when the world's state is what they were compiled for, else
/// the reference path (and says why, unless quiet).
static void useKernels(vboxc_program *p, uint32_t line, const vboxc_kernel_plan *plan) {
  if (!plan) {
    vbox_set_step_kernels(p->world, 0, nullptr, nullptr);
    return;
  }
  vbox_kernel_config config{};
  vbox_kernel_config_get(p->world, &config);
  bool fits = (config.features & plan->offFeatures) == 0;
  if (fits && plan->uniform && vbox_particle_count(p->world) > 0)
    fits = (config.features & VBOX_FEAT_UNIFORM_MATERIAL) && config.fric == plan->fric &&
           config.damp == plan->damp && config.kn == plan->kn && config.ks == plan->ks &&
           config.shear == plan->shear && config.poiss == plan->poiss && config.model == plan->model;
  if (!fits) {
    if (!p->quiet)
      std::fprintf(stderr, "%s:%u: note: the state differs from what vboxc compiled for; "
                           "this run uses the generic kernels\n", p->script.c_str(), line);
    vbox_set_step_kernels(p->world, 0, nullptr, nullptr);
    return;
  }
  vbox_set_step_kernels(p->world, ~plan->offFeatures, plan->forces, plan->integrate);
}

int vboxc_history(vboxc_program *p, uint32_t, int32_t id, uint64_t interval, int32_t quantity) {
  p->histories.push_back(History{id, interval, quantity, {}});
  recordHistories(p);
  return 0;
}

int vboxc_run(vboxc_program *p, uint32_t line, const vboxc_kernel_plan *plan, uint64_t steps) {
  useKernels(p, line, plan);
  return timedRun(p, line, [&] {
    // Stop at every HIST record; with no HIST this is one call.
    for (uint64_t left = steps; left > 0;) {
      const uint64_t next = stepsToNextRecord(p);
      const uint64_t chunk = next == 0 ? left : std::min(left, next);
      if (int status = vbox_cycle(p->world, chunk))
        return status;
      recordHistories(p);
      left -= chunk;
    }
    return static_cast<int>(VBOX_OK);
  });
}

int vboxc_run_wall(vboxc_program *p, uint32_t line, const vboxc_kernel_plan *plan, int32_t wall,
                   double distance) {
  useKernels(p, line, plan);
  return timedRun(p, line, [&] {
    if (p->histories.empty())
      return vbox_run_wall_distance(p->world, wall, distance, 0);
    const double start = vbox_wall_travelled(p->world, wall);
    for (;;) {
      const double left = distance - (vbox_wall_travelled(p->world, wall) - start);
      const uint64_t before = vbox_step(p->world), allowed = stepsToNextRecord(p);
      if (int status = vbox_run_wall_distance(p->world, wall, left, allowed))
        return status;
      const uint64_t taken = vbox_step(p->world) - before;
      recordHistories(p);
      // The engine stops early only on reaching the distance (its own tolerance).
      if (taken < allowed || vbox_wall_travelled(p->world, wall) - start >= distance * (1.0 - 1e-12))
        return static_cast<int>(VBOX_OK);
    }
  });
}

} // extern "C"
