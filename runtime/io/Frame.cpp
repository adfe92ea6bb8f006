// FrameData: the owning form of a Frame (Frame.h).
#include "io/Frame.h"

namespace vbox::io {

void FrameData::addParticle(std::uint64_t pid, double px, double py, double r, std::uint8_t c, std::int32_t g) {
  id.push_back(pid);
  x.push_back(px);
  y.push_back(py);
  radius.push_back(r);
  vx.push_back(0);
  vy.push_back(0);
  spin.push_back(0);
  fx.push_back(0);
  fy.push_back(0);
  colour.push_back(c);
  group.push_back(g);
  fixFlags.push_back(0);
}

Frame FrameData::view() const {
  Frame f;
  f.step = step;
  f.time = time;
  f.particles = ParticleColumns{id, x, y, radius, vx, vy, spin, fx, fy, colour, group, fixFlags, sxx, syy, sxy};
  f.walls = walls;
  f.bonds = bonds;
  f.groupNames = groupNames;
  return f;
}

} // namespace vbox::io
