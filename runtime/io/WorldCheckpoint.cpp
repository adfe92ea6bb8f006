// captureWorld / restoreParticleStore: the World <-> checkpoint mapping (WorldCheckpoint.h).
#include "io/WorldCheckpoint.h"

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

template <typename T, typename Get> std::vector<T> column(size_t n, Get get) {
  std::vector<T> v(n);
  for (size_t i = 0; i < n; ++i)
    v[i] = get(i);
  return v;
}

} // namespace

Checkpoint captureWorld(const World &world, const std::array<std::uint64_t, 4> &rngState) {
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
  w.add("travelled", column<double>(seg.size(), [&](size_t k) { return walls.travelled(static_cast<std::int32_t>(k)); }));
  c.tables.push_back(std::move(w));

  const std::vector<BondState> &bonds = world.bonds();
  SavTable b(kSavBonds, bonds.size());
  const std::pair<const char *, std::uint32_t vbox_bond::*> bondInts[] = {
      {"a", &vbox_bond::a}, {"b", &vbox_bond::b}, {"kind", &vbox_bond::kind}, {"broken", &vbox_bond::broken}};
  for (const auto &[name, member] : bondInts)
    b.add(name, column<std::uint32_t>(bonds.size(), [&](size_t k) { return bonds[k].*member; }));
  const std::pair<const char *, double vbox_bond::*> bondDoubles[] = {
      {"fnc", &vbox_bond::fnc},   {"fsc", &vbox_bond::fsc},   {"knA", &vbox_bond::knA},
      {"ksA", &vbox_bond::ksA},   {"knI", &vbox_bond::knI},   {"area", &vbox_bond::area},
      {"inertia", &vbox_bond::inertia}, {"rbar", &vbox_bond::rbar}, {"sigc", &vbox_bond::sigc},
      {"tauc", &vbox_bond::tauc}, {"fn", &vbox_bond::fn},     {"fs", &vbox_bond::fs},
      {"m", &vbox_bond::m}};
  for (const auto &[name, member] : bondDoubles)
    b.add(name, column<double>(bonds.size(), [&](size_t k) { return bonds[k].*member; }));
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
    for (auto [name, v] : {std::pair{"fs", &list.pairFs}, std::pair{"fx", &list.pairFx}, std::pair{"fy", &list.pairFy},
                           std::pair{"ma", &list.pairMa}, std::pair{"mb", &list.pairMb}})
      if (v->size() == list.pairJ.size())
        pairs.add(name, *v);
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

} // namespace vbox::io
