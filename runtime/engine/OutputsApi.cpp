// The C ABI of vboxrt_outputs.h: SAV and RES over io/WorldCheckpoint and World::restore, and
// io/StopSignal; status codes, messages in the world's last error, no exceptions out. (PRINT,
// VTK and PS are io::RunOutputs, which pulls in cairo and the VTK writer; generated programs
// call it only when the scene has those outputs, so it is not behind this always-linked file.)
#include "vboxrt_outputs.h"

#include "engine/World.h"
#include "contact/ElasticBond.h"
#include "io/AtomicFile.h"
#include "io/StopSignal.h"
#include "io/WorldCheckpoint.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <exception>
#include <new>
#include <string>

// The handle of vboxrt.h; the same definition as engine/CApi.cpp's (one member, the World).
struct vbox_world {
  vbox::World world;
};

namespace {

/// Runs a writer; a failure (or an exception, only bad_alloc is expected) becomes the world's
/// last error and VBOX_ERR_IO.
template <typename F> int written(vbox_world *w, F &&write) {
  try {
    const vbox::io::IoStatus status = write();
    if (status.ok())
      return VBOX_OK;
    w->world.reportFailure(status.message());
  } catch (const std::exception &e) {
    w->world.reportFailure(std::string("internal error while writing output: ") + e.what());
  }
  return VBOX_ERR_IO;
}

using vbox::io::IoStatus;

/// The rows of a table's column (an error naming the file when missing or mistyped).
template <typename T>
IoStatus column(const vbox::io::SavTable &table, const char *name, std::vector<T> &out, const std::string &path) {
  return table.get(name, out, path);
}

/// The walls of a checkpoint.
IoStatus restoreWalls(const vbox::io::Checkpoint &c, const std::string &path, vbox::Walls &walls) {
  const vbox::io::SavTable *t = c.table(vbox::io::kSavWalls);
  if (!t)
    return IoStatus::failure(path, "the checkpoint has no wall table");
  std::vector<std::int32_t> ids, partner1, partner2;
  std::vector<double> x1, y1, x2, y2, ex, ey, len, vx, vy, kn, ks, fric, travelled;
  const std::pair<const char *, std::vector<double> *> doubles[] = {
      {"x1", &x1}, {"y1", &y1}, {"x2", &x2}, {"y2", &y2}, {"ex", &ex}, {"ey", &ey}, {"len", &len},
      {"vx", &vx}, {"vy", &vy}, {"kn", &kn}, {"ks", &ks}, {"fric", &fric}, {"travelled", &travelled}};
  for (const auto &[name, out] : doubles)
    if (IoStatus s = column(*t, name, *out, path); !s.ok())
      return s;
  for (const auto &[name, out] : {std::pair{"id", &ids}, std::pair{"partner1", &partner1}, std::pair{"partner2", &partner2}})
    if (IoStatus s = column(*t, name, *out, path); !s.ok())
      return s;
  std::vector<vbox::WallSegment> segments(ids.size());
  for (std::size_t k = 0; k < segments.size(); ++k)
    segments[k] = vbox::WallSegment{x1[k], y1[k], x2[k], y2[k], ex[k], ey[k], len[k], vx[k], vy[k],
                                    kn[k], ks[k], fric[k], partner1[k], partner2[k]};
  // The checkpoint has no nodes at the last list build; the nodes now stand in for them.
  if (!walls.restore(std::move(segments), std::move(ids), std::move(travelled), x1, y1))
    return IoStatus::failure(path, "corrupted: the wall table's columns differ in length");
  return IoStatus::success();
}

/// The bonds of a checkpoint, with the values the engine derives at creation recomputed by its
/// own formulas (contact/ElasticBond.h).
IoStatus restoreBonds(const vbox::io::Checkpoint &c, const std::string &path, std::vector<vbox::BondState> &bonds) {
  const vbox::io::SavTable *t = c.table(vbox::io::kSavBonds);
  if (!t)
    return IoStatus::failure(path, "the checkpoint has no bond table");
  bonds.assign(t->rows(), vbox::BondState{});
  const std::pair<const char *, std::uint32_t vbox_bond::*> ints[] = {
      {"a", &vbox_bond::a}, {"b", &vbox_bond::b}, {"kind", &vbox_bond::kind}, {"broken", &vbox_bond::broken}};
  std::vector<std::uint32_t> u;
  for (const auto &[name, member] : ints) {
    if (IoStatus s = column(*t, name, u, path); !s.ok())
      return s;
    for (std::size_t k = 0; k < bonds.size(); ++k)
      bonds[k].*member = u[k];
  }
  const std::pair<const char *, double vbox_bond::*> doubles[] = {
      {"fnc", &vbox_bond::fnc}, {"fsc", &vbox_bond::fsc}, {"knA", &vbox_bond::knA}, {"ksA", &vbox_bond::ksA},
      {"knI", &vbox_bond::knI}, {"area", &vbox_bond::area}, {"inertia", &vbox_bond::inertia},
      {"rbar", &vbox_bond::rbar}, {"sigc", &vbox_bond::sigc}, {"tauc", &vbox_bond::tauc},
      {"fn", &vbox_bond::fn}, {"fs", &vbox_bond::fs}, {"m", &vbox_bond::m}};
  std::vector<double> d;
  for (const auto &[name, member] : doubles) {
    if (IoStatus s = column(*t, name, d, path); !s.ok())
      return s;
    for (std::size_t k = 0; k < bonds.size(); ++k)
      bonds[k].*member = d[k];
  }
  for (vbox::BondState &b : bonds) {
    if (b.kind != VBOX_BOND_ELASTIC)
      continue;
    b.cn = b.knA > 0.0 ? 1.0 / b.knA : 0.0;
    b.cs = b.ksA > 0.0 ? 1.0 / b.ksA : 0.0;
    b.cb = b.knI > 0.0 ? 1.0 / b.knI : 0.0;
    vbox::elasticBondStrengths(&b, b.sigc, b.tauc);
  }
  return IoStatus::success();
}

/// The neighbour lists with their shear history (pairs i < j in row order, ball-wall entries),
/// and the positions at the last build; absent tables leave the lists empty (rebuilt).
IoStatus restoreLists(const vbox::io::Checkpoint &c, const std::string &path, std::size_t n, vbox::VerletList &l) {
  const vbox::io::SavTable *pairs = c.table(vbox::io::kSavPairs);
  const vbox::io::SavTable *walls = c.table(vbox::io::kSavWallContacts);
  const vbox::io::SavTable *particles = c.table(vbox::io::kSavParticles);
  if (!pairs || !walls || !particles || !particles->has("x0"))
    return IoStatus::success();
  std::vector<std::uint32_t> rowOf, ballOf;
  IoStatus s = column(*pairs, "i", rowOf, path);
  if (s.ok()) s = column(*pairs, "j", l.pairJ, path);
  if (s.ok()) s = column(*pairs, "bond", l.pairBond, path);
  if (s.ok()) s = column(*pairs, "fs", l.pairFs, path);
  if (s.ok()) s = column(*walls, "i", ballOf, path);
  if (s.ok()) s = column(*walls, "wall", l.wallIndex, path);
  if (s.ok()) s = column(*walls, "fs", l.wallFs, path);
  if (s.ok()) s = column(*particles, "x0", l.x0, path);
  if (s.ok()) s = column(*particles, "y0", l.y0, path);
  if (!s.ok())
    return s;
  // Rows back to CSR offsets: the rows were written in row order.
  auto offsets = [n](const std::vector<std::uint32_t> &rows, std::vector<std::uint32_t> &out) {
    out.assign(n + 1, 0);
    for (std::size_t k = 0; k < rows.size(); ++k) {
      if (rows[k] >= n || (k > 0 && rows[k] < rows[k - 1]))
        return false;
      ++out[rows[k] + 1];
    }
    for (std::size_t i = 0; i < n; ++i)
      out[i + 1] += out[i];
    return true;
  };
  if (!offsets(rowOf, l.pairOffset) || !offsets(ballOf, l.wallOffset))
    return IoStatus::failure(path, "corrupted: the neighbour rows are not in particle order");
  return IoStatus::success();
}

/// Everything World::restore needs from a checkpoint.
IoStatus stateFromCheckpoint(const vbox::io::Checkpoint &c, const std::string &path, vbox::WorldState &state) {
  if (IoStatus s = vbox::io::restoreParticleStore(c, path, state.particles); !s.ok())
    return s;
  double v = 0;
  const std::size_t n = state.particles.size();
  if (IoStatus s = c.value("next_id", v, path); !s.ok())
    return s;
  state.particles.setNextId(static_cast<std::uint64_t>(v));
  if (IoStatus s = restoreWalls(c, path, state.walls); !s.ok())
    return s;
  if (IoStatus s = restoreBonds(c, path, state.bonds); !s.ok())
    return s;
  if (IoStatus s = restoreLists(c, path, n, state.lists); !s.ok())
    return s;
  double disk = 0, mode = 0, slab = 0, hasBox = 0, removed = 0, builds = 0, started = 0;
  vbox::EnergyLedger &e = state.ledger;
  const std::pair<const char *, double *> values[] = {
      {"dt", &state.params.dt}, {"gx", &state.params.gx}, {"gy", &state.params.gy},
      {"frac", &state.params.frac}, {"disk", &disk}, {"hertz_wall_mode", &mode}, {"bond_slab", &slab},
      {"has_box", &hasBox}, {"box_xmin", &state.box[0]}, {"box_ymin", &state.box[1]},
      {"box_xmax", &state.box[2]}, {"box_ymax", &state.box[3]}, {"removed", &removed},
      {"list_builds", &builds}, {"ledger_kinetic", &e.kinetic}, {"ledger_gravity", &e.gravity},
      {"ledger_contact_strain", &e.contactStrain}, {"ledger_bond_strain", &e.bondStrain},
      {"ledger_slip", &e.slip}, {"ledger_damping", &e.damping}, {"ledger_bond_break", &e.bondBreak},
      {"ledger_wall_work", &e.wallWork}, {"ledger_prescribed_work", &e.prescribedWork},
      {"ledger_command_work", &e.commandWork}, {"ledger_initial", &e.initial}, {"ledger_started", &started}};
  for (const auto &[name, out] : values)
    if (IoStatus s = c.value(name, *out, path); !s.ok())
      return s;
  state.params.disk = disk != 0;
  state.params.hertzWallMode = static_cast<unsigned>(mode);
  state.params.bondSlab = static_cast<int>(slab);
  state.hasBox = hasBox != 0;
  state.removed = static_cast<std::uint64_t>(removed);
  state.listBuilds = static_cast<std::uint64_t>(builds);
  e.started = started != 0;
  // Not in the checkpoint; only the residual's scale (the summary figure) depends on it.
  e.gravityStart = e.gravity;
  state.step = c.step;
  state.time = c.time;
  return IoStatus::success();
}

} // namespace

vbox::World &vbox_world_engine(vbox_world *w) { return w->world; }

extern "C" {

int vbox_save_checkpoint(vbox_world *w, const uint64_t rngState[4], const char *path, const char *dir,
                         char *savedPath, uint64_t capacity) {
  const std::array<std::uint64_t, 4> rng{rngState[0], rngState[1], rngState[2], rngState[3]};
  std::string target = path ? path : "";
  const int status = written(w, [&] {
    if (target.empty()) {
      if (IoStatus s = vbox::io::makeDirectories(dir); !s.ok())
        return s;
      target = vbox::io::savFileName(dir, w->world.step());
    }
    return vbox::io::writeCheckpoint(vbox::io::captureWorld(w->world, rng), target);
  });
  if (savedPath && capacity > 0) {
    const std::size_t n = std::min<std::size_t>(target.size(), capacity - 1);
    std::memcpy(savedPath, target.data(), n);
    savedPath[n] = '\0';
  }
  return status;
}

int vbox_restore(vbox_world *w, const char *path, uint64_t rngState[4], uint64_t *features) {
  try {
    vbox::io::Checkpoint checkpoint;
    vbox::WorldState state;
    IoStatus s = vbox::io::readCheckpoint(path, checkpoint);
    if (s.ok())
      s = stateFromCheckpoint(checkpoint, path, state);
    if (!s.ok()) {
      w->world.reportFailure(s.message());
      return VBOX_ERR_IO;
    }
    if (const vbox::Status restored = w->world.restore(std::move(state)); restored != vbox::Status::Ok)
      return static_cast<int>(restored);
    for (int k = 0; k < 4; ++k)
      rngState[k] = checkpoint.rngState[k];
    if (features)
      *features = checkpoint.features;
    return VBOX_OK;
  } catch (const std::exception &e) {
    w->world.reportFailure(std::string("internal error while restoring: ") + e.what());
    return VBOX_ERR_IO;
  }
}

void vbox_stop_handlers_install(void) { vbox::io::installStopHandlers(); }
void vbox_stop_handlers_remove(void) { vbox::io::removeStopHandlers(); }
int vbox_stop_signal(void) { return vbox::io::stopSignalReceived(); }

const char *vbox_stop_resume_hint(int signal, uint64_t step, const char *savPath) {
  static std::string hint;
  hint = vbox::io::resumeHint(signal, static_cast<unsigned long long>(step), savPath ? savPath : "");
  return hint.c_str();
}

} // extern "C"
