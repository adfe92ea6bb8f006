// captureWorld / restoreWorldState: the World <-> checkpoint mapping (WorldCheckpoint.h).
#include "io/WorldCheckpoint.h"

#include "contact/ElasticBond.h"

#include <algorithm>

namespace vbox::io {

namespace {

/// The f64 arrays of ParticleStore, by their contract names (TEAM.md).
struct DoubleColumn {
  const char *name;
  std::vector<double> ParticleStore::*member;
};
constexpr DoubleColumn kParticleDoubles[] = {
    {"x", &ParticleStore::x},           {"y", &ParticleStore::y},           {"vx", &ParticleStore::vx},
    {"vy", &ParticleStore::vy},         {"spin", &ParticleStore::spin},     {"fx", &ParticleStore::fx},
    {"fy", &ParticleStore::fy},         {"moment", &ParticleStore::moment}, {"radius", &ParticleStore::radius},
    {"mass", &ParticleStore::mass},     {"inertia", &ParticleStore::inertia}, {"density", &ParticleStore::density},
    {"fric", &ParticleStore::fric},     {"damp", &ParticleStore::damp},     {"kn", &ParticleStore::kn},
    {"ks", &ParticleStore::ks},         {"shear", &ParticleStore::shear},   {"poiss", &ParticleStore::poiss}};

struct ByteColumn {
  const char *name;
  std::vector<std::uint8_t> ParticleStore::*member;
};
constexpr ByteColumn kParticleBytes[] = {
    {"model", &ParticleStore::model}, {"colour", &ParticleStore::colour}, {"fixFlags", &ParticleStore::fixFlags}};

/// A column of the bond table: a field of the step's record (hot), of the cold one or of the
/// bond's parameters (the file has one row per bond, whether or not bonds share parameters).
/// `contactOnly` marks the contact strengths, whose slots an elastic bond uses for its limits;
/// the file keeps 0 there for an elastic bond, whose limits restore derives (restoreBonds).
template <typename T> struct BondColumn {
  const char *name;
  T BondState::*hot;
  T BondCold::*cold;
  T BondParams::*law;
  bool contactOnly;
};
constexpr BondColumn<std::uint32_t> kBondInts[] = {
    {"a", nullptr, &BondCold::a, nullptr, false},
    {"b", nullptr, &BondCold::b, nullptr, false},
    {"kind", nullptr, nullptr, &BondParams::kind, false},
    {"broken", &BondState::broken, nullptr, nullptr, false}};
constexpr BondColumn<double> kBondDoubles[] = {
    {"fnc", nullptr, nullptr, &BondParams::fnc, true},
    {"fsc", nullptr, nullptr, &BondParams::fsc, true},
    {"knA", nullptr, nullptr, &BondParams::knA, false},
    {"ksA", nullptr, nullptr, &BondParams::ksA, false},
    {"knI", nullptr, nullptr, &BondParams::knI, false},
    {"area", nullptr, &BondCold::area, nullptr, false},
    {"inertia", nullptr, &BondCold::inertia, nullptr, false},
    {"rbar", nullptr, &BondCold::rbar, nullptr, false},
    {"sigc", nullptr, &BondCold::sigc, nullptr, false},
    {"tauc", nullptr, &BondCold::tauc, nullptr, false},
    {"fn", &BondState::fn, nullptr, nullptr, false},
    {"fs", &BondState::fs, nullptr, nullptr, false},
    {"m", &BondState::m, nullptr, nullptr, false}};

// Column c's field of bond k, in its hot or cold record or its parameters (const or not, as
// the table).
template <typename T, typename Table>
decltype(auto) bondField(const BondColumn<T> &c, Table &t, size_t k) {
  return c.hot    ? (t.hot[k].*c.hot)
         : c.cold ? (t.cold[k].*c.cold)
                  : (t.params[t.hot[k].params].*c.law);
}
// What the SAV stores for it: contact-bond strengths of other kinds are written as 0.
template <typename T> T bondValue(const BondColumn<T> &c, const BondTable &t, size_t k) {
  return c.contactOnly && t.kind(k) != VBOX_BOND_CONTACT ? T{} : bondField(c, t, k);
}

// The pairs table's columns of the last step's forces on body B (fs, the shear history, is a
// column of its own array).
constexpr std::pair<const char *, double PairForce::*> kPairForceColumns[] = {
    {"fx", &PairForce::fx}, {"fy", &PairForce::fy}, {"mb", &PairForce::mb}};

template <typename T, typename Get> std::vector<T> column(size_t n, Get get) {
  std::vector<T> v(n);
  for (size_t i = 0; i < n; ++i)
    v[i] = get(i);
  return v;
}

} // namespace

Checkpoint captureWorld(const World &world, const std::array<std::uint64_t, 4> &rngState,
                        const WallColours &wallColours) {
  Checkpoint c;
  c.features = world.features();
  c.step = world.step();
  c.time = world.time();
  c.rngState = rngState;

  const ParticleStore &p = world.particles();
  c.groupNames = p.groupNames();
  SavTable particles(kSavParticles, p.size());
  particles.add("id", p.id);
  for (const DoubleColumn &d : kParticleDoubles)
    particles.add(d.name, p.*d.member);
  for (const ByteColumn &b : kParticleBytes)
    particles.add(b.name, p.*b.member);
  particles.add("group", p.group);
  const VerletList &list = world.neighbours();
  if (list.x0.size() == p.size()) {
    particles.add("x0", list.x0);
    particles.add("y0", list.y0);
  }
  c.tables.push_back(std::move(particles));

  const Walls &walls = world.walls();
  const auto &seg = walls.segments();
  SavTable w(kSavWalls, walls.size());
  w.add("id", walls.ids());
  const std::pair<const char *, double vbox_wall_segment::*> wallDoubles[] = {
      {"x1", &vbox_wall_segment::x1}, {"y1", &vbox_wall_segment::y1}, {"x2", &vbox_wall_segment::x2},
      {"y2", &vbox_wall_segment::y2}, {"ex", &vbox_wall_segment::ex}, {"ey", &vbox_wall_segment::ey},
      {"len", &vbox_wall_segment::len}, {"vx", &vbox_wall_segment::vx}, {"vy", &vbox_wall_segment::vy},
      {"kn", &vbox_wall_segment::kn}, {"ks", &vbox_wall_segment::ks}, {"fric", &vbox_wall_segment::fric}};
  for (const auto &[name, member] : wallDoubles)
    w.add(name, column<double>(seg.size(), [&](size_t k) { return seg[k].*member; }));
  w.add("partner1", column<std::int32_t>(seg.size(), [&](size_t k) { return seg[k].partner1; }));
  w.add("partner2", column<std::int32_t>(seg.size(), [&](size_t k) { return seg[k].partner2; }));
  const std::pair<const char *, double (Walls::*)(std::int32_t) const> wallMotion[] = {
      {"travelled", &Walls::travelled}, {"moved_x", &Walls::movedX}, {"moved_y", &Walls::movedY}};
  for (const auto &[name, get] : wallMotion)
    w.add(name, column<double>(seg.size(), [&](size_t k) { return (walls.*get)(static_cast<std::int32_t>(k)); }));
  w.add("built_x1", walls.builtX1());
  w.add("built_y1", walls.builtY1());
  c.tables.push_back(std::move(w));

  const BondTable &bonds = world.bonds();
  SavTable b(kSavBonds, bonds.size());
  for (const BondColumn<std::uint32_t> &col : kBondInts)
    b.add(col.name, column<std::uint32_t>(bonds.size(), [&](size_t k) { return bondValue(col, bonds, k); }));
  for (const BondColumn<double> &col : kBondDoubles)
    b.add(col.name, column<double>(bonds.size(), [&](size_t k) { return bondValue(col, bonds, k); }));
  c.tables.push_back(std::move(b));

  // The list in CSR form is rebuilt from positions; what must survive is keyed by pair.
  if (list.pairOffset.size() == p.size() + 1) {
    std::vector<std::uint32_t> rowOf(list.pairJ.size());
    for (size_t i = 0; i < p.size(); ++i)
      for (std::uint32_t k = list.pairOffset[i]; k < list.pairOffset[i + 1]; ++k)
        rowOf[k] = static_cast<std::uint32_t>(i);
    SavTable pairs(kSavPairs, list.pairJ.size());
    pairs.add("i", rowOf);
    pairs.add("j", list.pairJ);
    pairs.add("bond", list.pairBond);
    if (list.pairFs.size() == list.pairJ.size())
      pairs.add("fs", list.pairFs);
    if (list.pairB.size() == list.pairJ.size() + 1)
      for (auto [name, field] : kPairForceColumns)
        pairs.add(name, column<double>(list.pairJ.size(), [&](size_t k) { return list.pairB[k].*field; }));
    c.tables.push_back(std::move(pairs));
  }
  if (list.wallOffset.size() == p.size() + 1) {
    std::vector<std::uint32_t> ballOf(list.wallIndex.size());
    for (size_t i = 0; i < p.size(); ++i)
      for (std::uint32_t k = list.wallOffset[i]; k < list.wallOffset[i + 1]; ++k)
        ballOf[k] = static_cast<std::uint32_t>(i);
    SavTable wc(kSavWallContacts, list.wallIndex.size());
    wc.add("i", ballOf);
    wc.add("wall", list.wallIndex);
    for (auto [name, v] : {std::pair{"fs", &list.wallFs}, std::pair{"fx", &list.wallFx}, std::pair{"fy", &list.wallFy},
                           std::pair{"m", &list.wallM}})
      if (v->size() == list.wallIndex.size())
        wc.add(name, *v);
    c.tables.push_back(std::move(wc));
  }

  WallColours latest; // the last colour of each wall, in the order walls were first coloured
  for (const auto &[id, colour] : wallColours) {
    auto same = std::find_if(latest.begin(), latest.end(), [id = id](const auto &e) { return e.first == id; });
    if (same == latest.end())
      latest.emplace_back(id, colour);
    else
      same->second = colour;
  }
  SavTable colours(kSavWallColours, latest.size());
  colours.add("id", column<std::int32_t>(latest.size(), [&](size_t k) { return latest[k].first; }));
  colours.add("colour", column<std::int32_t>(latest.size(), [&](size_t k) { return latest[k].second; }));
  c.tables.push_back(std::move(colours));

  const WorldParams &params = world.params();
  const EnergyLedger &e = world.ledger();
  const double *box = world.box();
  c.values = {{"dt", params.dt},
              {"gx", params.gx},
              {"gy", params.gy},
              {"frac", params.frac},
              {"disk", params.disk ? 1.0 : 0.0},
              {"hertz_wall_mode", static_cast<double>(params.hertzWallMode)},
              {"bond_slab", static_cast<double>(params.bondSlab)},
              {"has_box", world.hasBox() ? 1.0 : 0.0},
              {"box_xmin", box[0]},
              {"box_ymin", box[1]},
              {"box_xmax", box[2]},
              {"box_ymax", box[3]},
              {"removed", static_cast<double>(world.removedCount())},
              {"next_id", static_cast<double>(p.nextId())},
              {"list_builds", static_cast<double>(list.builds())},
              {"lists_dirty", world.listsDirty() ? 1.0 : 0.0},
              {"edited", world.editedSinceStep() ? 1.0 : 0.0},
              {"ledger_kinetic", e.kinetic},
              {"ledger_gravity", e.gravity},
              {"ledger_contact_strain", e.contactStrain},
              {"ledger_bond_strain", e.bondStrain},
              {"ledger_slip", e.slip},
              {"ledger_damping", e.damping},
              {"ledger_bond_break", e.bondBreak},
              {"ledger_wall_work", e.wallWork},
              {"ledger_prescribed_work", e.prescribedWork},
              {"ledger_command_work", e.commandWork},
              {"ledger_initial", e.initial},
              {"ledger_gravity_start", e.gravityStart},
              {"ledger_started", e.started ? 1.0 : 0.0}};
  return c;
}

IoStatus restoreParticleStore(const Checkpoint &c, const std::string &path, ParticleStore &store) {
  const SavTable *t = c.table(kSavParticles);
  if (!t)
    return IoStatus::failure(path, "the checkpoint has no particle table");
  ParticleStore p;
  if (IoStatus s = t->get("id", p.id, path); !s.ok())
    return s;
  for (const DoubleColumn &d : kParticleDoubles)
    if (IoStatus s = t->get(d.name, p.*d.member, path); !s.ok())
      return s;
  for (const ByteColumn &b : kParticleBytes)
    if (IoStatus s = t->get(b.name, p.*b.member, path); !s.ok())
      return s;
  if (IoStatus s = t->get("group", p.group, path); !s.ok())
    return s;
  for (const std::string &name : c.groupNames)
    p.groupIndex(name);
  for (std::int32_t g : p.group)
    if (g < -1 || g >= static_cast<std::int32_t>(c.groupNames.size()))
      return IoStatus::failure(path, "corrupted: a particle's group " + std::to_string(g) + " is not in the group table");
  store = std::move(p);
  return IoStatus::success();
}

namespace {

/// The walls of a checkpoint.
IoStatus restoreWalls(const Checkpoint &c, const std::string &path, Walls &walls) {
  const SavTable *t = c.table(kSavWalls);
  if (!t)
    return IoStatus::failure(path, "the checkpoint has no wall table");
  std::vector<std::int32_t> ids, partner1, partner2;
  std::vector<double> x1, y1, x2, y2, ex, ey, len, vx, vy, kn, ks, fric, travelled, movedX, movedY, builtX1, builtY1;
  const std::pair<const char *, std::vector<double> *> doubles[] = {
      {"x1", &x1},         {"y1", &y1},       {"x2", &x2},           {"y2", &y2},          {"ex", &ex},
      {"ey", &ey},         {"len", &len},     {"vx", &vx},           {"vy", &vy},          {"kn", &kn},
      {"ks", &ks},         {"fric", &fric},   {"travelled", &travelled}, {"moved_x", &movedX}, {"moved_y", &movedY},
      {"built_x1", &builtX1}, {"built_y1", &builtY1}};
  for (const auto &[name, out] : doubles)
    if (IoStatus s = t->get(name, *out, path); !s.ok())
      return s;
  for (const auto &[name, out] : {std::pair{"id", &ids}, std::pair{"partner1", &partner1}, std::pair{"partner2", &partner2}})
    if (IoStatus s = t->get(name, *out, path); !s.ok())
      return s;
  std::vector<WallSegment> segments(ids.size());
  for (std::size_t k = 0; k < segments.size(); ++k)
    segments[k] = WallSegment{x1[k], y1[k], x2[k], y2[k], ex[k], ey[k], len[k], vx[k], vy[k],
                              kn[k], ks[k], fric[k], partner1[k], partner2[k]};
  if (!walls.restore(std::move(segments), std::move(ids), std::move(travelled), std::move(builtX1),
                     std::move(builtY1), std::move(movedX), std::move(movedY)))
    return IoStatus::failure(path, "corrupted: the wall table's columns differ in length");
  return IoStatus::success();
}

/// The bonds of a checkpoint, with the values the engine derives at creation recomputed by its
/// own formulas (contact/ElasticBond.h).
IoStatus restoreBonds(const Checkpoint &c, const std::string &path, BondTable &bonds) {
  const SavTable *t = c.table(kSavBonds);
  if (!t)
    return IoStatus::failure(path, "the checkpoint has no bond table");
  bonds.hot.assign(t->rows(), BondState{});
  bonds.cold.assign(t->rows(), BondCold{});
  bonds.params.assign(t->rows(), BondParams{});
  for (std::size_t k = 0; k < bonds.size(); ++k)
    bonds.hot[k].params = static_cast<std::uint32_t>(k); // a row's own, shared below
  std::vector<std::uint32_t> u;
  for (const BondColumn<std::uint32_t> &col : kBondInts) {
    if (IoStatus s = t->get(col.name, u, path); !s.ok())
      return s;
    for (std::size_t k = 0; k < bonds.size(); ++k)
      bondField(col, bonds, k) = u[k];
  }
  std::vector<double> d;
  for (const BondColumn<double> &col : kBondDoubles) {
    if (IoStatus s = t->get(col.name, d, path); !s.ok())
      return s;
    for (std::size_t k = 0; k < bonds.size(); ++k)
      bondField(col, bonds, k) = d[k];
  }
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    BondParams &law = bonds.params[k];
    if (law.kind != VBOX_BOND_ELASTIC)
      continue;
    elasticBondCompliances(&law);
    elasticBondStrengths(&law, &bonds.cold[k], bonds.cold[k].sigc, bonds.cold[k].tauc);
  }
  bonds.shareParams();
  return IoStatus::success();
}

/// The neighbour lists with their shear history (pairs i < j in row order, ball-wall entries),
/// and the positions at the last build; absent tables leave the lists empty (rebuilt).
IoStatus restoreLists(const Checkpoint &c, const std::string &path, std::size_t n, VerletList &l) {
  const SavTable *pairs = c.table(kSavPairs);
  const SavTable *walls = c.table(kSavWallContacts);
  const SavTable *particles = c.table(kSavParticles);
  if (!pairs || !walls || !particles || !particles->has("x0"))
    return IoStatus::success();
  std::vector<std::uint32_t> rowOf, ballOf;
  IoStatus s = pairs->get("i", rowOf, path);
  if (s.ok()) s = pairs->get("j", l.pairJ, path);
  if (s.ok()) s = pairs->get("bond", l.pairBond, path);
  if (s.ok()) s = pairs->get("fs", l.pairFs, path);
  if (s.ok()) s = walls->get("i", ballOf, path);
  if (s.ok()) s = walls->get("wall", l.wallIndex, path);
  if (s.ok()) s = walls->get("fs", l.wallFs, path);
  if (s.ok()) s = particles->get("x0", l.x0, path);
  if (s.ok()) s = particles->get("y0", l.y0, path);
  if (!s.ok())
    return s;
  // The last step's forces (what HIST of a wall's force reads at the restored step).
  std::vector<double> forces;
  for (auto [name, field] : kPairForceColumns) {
    if (!pairs->has(name))
      continue;
    if (!(s = pairs->get(name, forces, path)).ok())
      return s;
    if (l.pairB.size() != forces.size() + 1)
      l.pairB.assign(forces.size() + 1, PairForce{});
    for (size_t k = 0; k < forces.size(); ++k)
      l.pairB[k].*field = forces[k];
  }
  for (auto [name, v] : {std::pair{"fx", &l.wallFx}, std::pair{"fy", &l.wallFy}, std::pair{"m", &l.wallM}})
    if (walls->has(name) && !(s = walls->get(name, *v, path)).ok())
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

} // namespace

IoStatus restoreWorldState(const Checkpoint &c, const std::string &path, WorldState &state) {
  if (c.version < kSavFormatVersion)
    return IoStatus::failure(path, "checkpoint format version " + std::to_string(c.version) +
                                       " (an earlier vboxc) lacks state an exact resume needs (the walls' "
                                       "nodes at the last list build, the list rebuild flag); this program "
                                       "resumes version " + std::to_string(kSavFormatVersion) +
                                       " only: run the scene that wrote it again with this vboxc");
  if (IoStatus s = restoreParticleStore(c, path, state.particles); !s.ok())
    return s;
  double v = 0;
  if (IoStatus s = c.value("next_id", v, path); !s.ok())
    return s;
  state.particles.setNextId(static_cast<std::uint64_t>(v));
  if (IoStatus s = restoreWalls(c, path, state.walls); !s.ok())
    return s;
  if (IoStatus s = restoreBonds(c, path, state.bonds); !s.ok())
    return s;
  if (IoStatus s = restoreLists(c, path, state.particles.size(), state.lists); !s.ok())
    return s;
  double disk = 0, mode = 0, slab = 0, hasBox = 0, removed = 0, builds = 0, dirty = 0, edited = 0, started = 0;
  EnergyLedger &e = state.ledger;
  const std::pair<const char *, double *> values[] = {
      {"dt", &state.params.dt}, {"gx", &state.params.gx}, {"gy", &state.params.gy},
      {"frac", &state.params.frac}, {"disk", &disk}, {"hertz_wall_mode", &mode}, {"bond_slab", &slab},
      {"has_box", &hasBox}, {"box_xmin", &state.box[0]}, {"box_ymin", &state.box[1]},
      {"box_xmax", &state.box[2]}, {"box_ymax", &state.box[3]}, {"removed", &removed},
      {"list_builds", &builds}, {"lists_dirty", &dirty}, {"edited", &edited},
      {"ledger_kinetic", &e.kinetic}, {"ledger_gravity", &e.gravity},
      {"ledger_contact_strain", &e.contactStrain}, {"ledger_bond_strain", &e.bondStrain},
      {"ledger_slip", &e.slip}, {"ledger_damping", &e.damping}, {"ledger_bond_break", &e.bondBreak},
      {"ledger_wall_work", &e.wallWork}, {"ledger_prescribed_work", &e.prescribedWork},
      {"ledger_command_work", &e.commandWork}, {"ledger_initial", &e.initial},
      {"ledger_gravity_start", &e.gravityStart}, {"ledger_started", &started}};
  for (const auto &[name, out] : values)
    if (IoStatus s = c.value(name, *out, path); !s.ok())
      return s;
  state.params.disk = disk != 0;
  state.params.hertzWallMode = static_cast<unsigned>(mode);
  state.params.bondSlab = static_cast<int>(slab);
  state.hasBox = hasBox != 0;
  state.removed = static_cast<std::uint64_t>(removed);
  state.listBuilds = static_cast<std::uint64_t>(builds);
  state.listsDirty = dirty != 0;
  state.edited = edited != 0;
  e.started = started != 0;
  state.step = c.step;
  state.time = c.time;
  return IoStatus::success();
}

IoStatus restoreWallColours(const Checkpoint &c, const std::string &path, WallColours &out) {
  out.clear();
  const SavTable *t = c.table(kSavWallColours);
  if (!t)
    return IoStatus::success();
  std::vector<std::int32_t> ids, colours;
  if (IoStatus s = t->get("id", ids, path); !s.ok())
    return s;
  if (IoStatus s = t->get("colour", colours, path); !s.ok())
    return s;
  for (std::size_t k = 0; k < ids.size(); ++k)
    out.emplace_back(ids[k], colours[k]);
  return IoStatus::success();
}

} // namespace vbox::io
