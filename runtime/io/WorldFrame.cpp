// WorldFrame: the engine's state seen as a Frame (WorldFrame.h).
#include "io/WorldFrame.h"

#include <cmath>

namespace vbox::io {

std::vector<double> bondNormalForces(const World &world) {
  const ParticleStore &p = world.particles();
  const VerletList &list = world.neighbours();
  std::vector<double> force(world.bonds().size(), 0.0);
  const size_t n = p.size();
  if (list.pairOffset.size() != n + 1 || list.pairB.size() != list.pairJ.size() + 1 ||
      list.pairBond.size() != list.pairJ.size())
    return force;
  for (size_t i = 0; i < n; ++i)
    for (std::uint32_t k = list.pairOffset[i]; k < list.pairOffset[i + 1]; ++k) {
      std::int32_t bond = list.pairBond[k];
      if (bond < 0 || static_cast<size_t>(bond) >= force.size())
        continue;
      std::uint32_t j = list.pairJ[k];
      double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], d = std::sqrt(dx * dx + dy * dy);
      if (d <= 0)
        continue;
      // pairB's force acts on j: pushed away from i (along +n) means compression.
      force[static_cast<size_t>(bond)] = -(list.pairB[k].fx * dx + list.pairB[k].fy * dy) / d;
    }
  return force;
}

WorldFrame::WorldFrame(const World &world, std::span<const std::pair<std::int32_t, int>> wallColours) {
  const ParticleStore &p = world.particles();
  const Walls &walls = world.walls();
  for (size_t k = 0; k < walls.size(); ++k) {
    const vbox_wall_segment &s = walls.segments()[k];
    WallSegment w{walls.ids()[k], s.x1, s.y1, s.x2, s.y2, s.vx, s.vy, 5};
    for (const auto &[id, colour] : wallColours)
      if (id == walls.ids()[k])
        w.colour = colour;
    walls_.push_back(w);
  }
  std::vector<double> fn = bondNormalForces(world);
  const BondTable &bonds = world.bonds();
  bonds_.reserve(bonds.size());
  for (size_t k = 0; k < bonds.size(); ++k)
    bonds_.push_back(BondLink{bonds.cold[k].a, bonds.cold[k].b, bonds.hot[k].broken == 0, fn[k]});

  frame_.step = world.step();
  frame_.time = world.time();
  frame_.particles = ParticleColumns{p.id, p.x, p.y, p.radius, p.vx, p.vy, p.spin, p.fx, p.fy,
                                     p.colour, p.group, p.fixFlags, {}, {}, {}};
  frame_.walls = walls_;
  frame_.bonds = bonds_;
  frame_.groupNames = p.groupNames();
}

} // namespace vbox::io
