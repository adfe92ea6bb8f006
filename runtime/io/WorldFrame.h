// The Frame of the engine's current state (Frame.h over engine/World.h): what the run loop hands
// to writeDat, PvdCollection, drawFrameToFile and the SAV writer's particle table.
#pragma once

#include "engine/World.h"
#include "io/Frame.h"

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace vbox::io {

/// A snapshot view of a World: spans over its ParticleStore, plus walls and bonds converted to
/// the writers' form. Valid while the World is not stepped or edited.
class WorldFrame {
public:
  /// `wallColours`: (wall id, colour 0-9) from `WALL ... COLOR`; other walls are black (5).
  explicit WorldFrame(const World &world, std::span<const std::pair<std::int32_t, int>> wallColours = {});
  WorldFrame(const WorldFrame &) = delete;
  WorldFrame &operator=(const WorldFrame &) = delete;

  const Frame &frame() const { return frame_; }

private:
  std::vector<WallSegment> walls_;
  std::vector<BondLink> bonds_;
  Frame frame_;
};

/// The normal force each bond carries (N, tension positive), from the force the last step put
/// on the pair in the neighbour list (contact and bond together: what the bond holds). 0 for a
/// bond whose pair is not in the list (broken, or before the first step).
std::vector<double> bondNormalForces(const World &world);

} // namespace vbox::io
