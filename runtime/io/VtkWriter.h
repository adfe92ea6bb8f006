// VTK output (SET VTK, IMPLE ... VTK): XML UnstructuredGrid files per frame and the .pvd
// collection that lets ParaView open a whole run as an animation (docs/formats.md "VTK").
#pragma once

#include "io/Frame.h"
#include "io/IoStatus.h"

#include <string>
#include <vector>

namespace vbox::io {

/// How the arrays are stored after the XML: raw little-endian bytes, or zlib blocks
/// (vtkZLibDataCompressor), both in one <AppendedData> section with UInt64 headers.
enum class VtkEncoding { Raw, Zlib };

/// particles_<step>.vtu: one point per particle (id, radius, velocity, spin, force, colour,
/// group, fixed bits, stress when computed), one VTK_VERTEX cell per particle followed by one
/// VTK_LINE cell per bond; cell data cell_kind (0 particle, 1 bond), bond_intact and
/// bond_normal_force (N, + tension); field data TIME (s) and STEP.
std::string formatParticlesVtu(const Frame &frame, VtkEncoding encoding);

/// walls_<step>.vtu: two points per wall and one VTK_LINE per wall, cell data wall_id,
/// colour and velocity.
std::string formatWallsVtu(const Frame &frame, VtkEncoding encoding);

/// The run's ParaView collection "<dir>/<name>.pvd". Each addFrame() writes the frame's two
/// .vtu files and rewrites the .pvd atomically, so after every frame the collection on disk is
/// complete and lists the simulated time of each frame (part 0 particles, part 1 walls).
class PvdCollection {
public:
  explicit PvdCollection(std::string dir, std::string name = "vbox", VtkEncoding encoding = VtkEncoding::Zlib);

  IoStatus addFrame(const Frame &frame);

  /// After RES: reads the entries of an existing .pvd in the directory so that the continued
  /// run extends it rather than starting a new one. Entries later than `lastStep` (written after
  /// the checkpoint by the run that stopped) are dropped. A missing file is not an error.
  IoStatus resumeFrom(std::uint64_t lastStep);

  std::string pvdPath() const { return dir_ + "/" + name_ + ".pvd"; }
  std::size_t frameCount() const { return entries_.size(); }

private:
  struct Entry {
    std::uint64_t step;
    double time;
  };
  std::string formatPvd() const;

  std::string dir_;
  std::string name_;
  VtkEncoding encoding_;
  std::vector<Entry> entries_;
};

} // namespace vbox::io
