// The outputs of one run (SET PRINT/VTK/PS/SAV, IMPLE PRINT/VTK/PS/SAVE, SAV, the stop signal):
// one object per run that the engine's C ABI calls with the World, one call per output.
#pragma once

#include "draw/PlotOptions.h"
#include "engine/World.h"
#include "io/IoStatus.h"
#include "io/VtkWriter.h"

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace vbox::io {

class RunOutputs {
public:
  /// `outDir`: data/ beside the script, or --out; created on the first write.
  explicit RunOutputs(std::string outDir);

  /// WALL ... COLOR c: the colour the pictures and files give wall `id` (default black).
  void setWallColour(std::int32_t id, int colour);

  /// PRINT: outDir/all_<step>.dat.
  IoStatus print(const World &world);
  /// VTK: outDir/particles_<step>.vtu, walls_<step>.vtu, and the rewritten outDir/vbox.pvd.
  IoStatus vtk(const World &world);
  /// PS: outDir/all_<step>.ps, the window being the BOX (or the data without one).
  IoStatus ps(const World &world);
  /// SAV: the checkpoint at `path`, or outDir/<step>.sav when empty; `savedPath` gets the path.
  IoStatus save(const World &world, const std::array<std::uint64_t, 4> &rngState, const std::string &path,
                std::string *savedPath = nullptr);
  /// After RES at `step`: the VTK collection keeps its frames up to `step` and continues.
  IoStatus resumed(std::uint64_t step);

  const std::string &outDir() const { return outDir_; }

private:
  IoStatus ensureDir();

  std::string outDir_;
  bool dirReady_ = false;
  PvdCollection pvd_;
  std::vector<std::pair<std::int32_t, int>> wallColours_;
};

} // namespace vbox::io
