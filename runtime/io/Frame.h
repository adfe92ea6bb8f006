// The read-only snapshot of the engine state that every writer and the drawing take
// (TEAM.md "Outputs"): spans over the particle store's arrays, walls, bonds, step and time.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace vbox::io {

/// Bits of ParticleColumns::fixFlags (FIX x y spin).
enum FixBits : std::uint8_t { kFixX = 1, kFixY = 2, kFixSpin = 4 };

/// A wall as drawn and written: the directed segment node1 -> node2 (it pushes on its left).
struct WallSegment {
  std::int64_t id = 0;
  double x1 = 0, y1 = 0, x2 = 0, y2 = 0; ///< m
  double vx = 0, vy = 0;                 ///< m/s
  int colour = 5;                        ///< 0-9, LANGUAGE.md §7 (5 black by default)
};

/// A bond between two particles of the frame.
struct BondLink {
  std::uint32_t a = 0, b = 0; ///< particle indices into the frame's arrays
  bool intact = true;         ///< false once broken (kept for drawing until the engine drops it)
  double normalForce = 0;     ///< N; > 0 tension, < 0 compression
};

/// Spans over the particle arrays. All spans have size() elements, except the stress spans,
/// which are empty when no stress was computed.
struct ParticleColumns {
  std::span<const std::uint64_t> id;
  std::span<const double> x, y, radius; ///< m
  std::span<const double> vx, vy;       ///< m/s
  std::span<const double> spin;         ///< rad/s
  std::span<const double> fx, fy;       ///< N
  std::span<const std::uint8_t> colour; ///< 0-9
  std::span<const std::int32_t> group;  ///< index into Frame::groupNames (ParticleStore::group)
  std::span<const std::uint8_t> fixFlags;
  std::span<const double> sxx, syy, sxy; ///< Pa, optional

  std::size_t size() const { return x.size(); }
  bool hasStress() const { return !sxx.empty(); }
};

/// One moment of a run.
struct Frame {
  std::uint64_t step = 0;
  double time = 0; ///< s, simulated
  ParticleColumns particles;
  std::span<const WallSegment> walls;
  std::span<const BondLink> bonds;
  std::span<const std::string> groupNames;
};

/// A frame that owns its arrays: what the readers return and tests build.
struct FrameData {
  std::uint64_t step = 0;
  double time = 0;
  std::vector<std::uint64_t> id;
  std::vector<double> x, y, radius, vx, vy, spin, fx, fy;
  std::vector<std::uint8_t> colour;
  std::vector<std::int32_t> group;
  std::vector<std::uint8_t> fixFlags;
  std::vector<double> sxx, syy, sxy;
  std::vector<WallSegment> walls;
  std::vector<BondLink> bonds;
  std::vector<std::string> groupNames;

  /// Appends one particle with zero force, no fixity and no stress.
  void addParticle(std::uint64_t pid, double px, double py, double r, std::uint8_t c = 0, std::int32_t g = 0);
  std::size_t size() const { return x.size(); }
  /// A view over this data; valid while this object lives unchanged.
  Frame view() const;
};

} // namespace vbox::io
