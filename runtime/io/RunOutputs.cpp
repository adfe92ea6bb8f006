// RunOutputs: each output command of a run as one call (RunOutputs.h).
#include "io/RunOutputs.h"

#include "io/AtomicFile.h"
#include "io/DatFile.h"
#include "io/WorldCheckpoint.h"
#include "io/WorldFrame.h"

namespace vbox::io {

RunOutputs::RunOutputs(std::string outDir) : outDir_(std::move(outDir)), pvd_(outDir_) {}

void RunOutputs::setWallColour(std::int32_t id, int colour) {
  for (auto &[wall, c] : wallColours_)
    if (wall == id) {
      c = colour;
      return;
    }
  wallColours_.emplace_back(id, colour);
}

IoStatus RunOutputs::ensureDir() {
  if (dirReady_)
    return IoStatus::success();
  IoStatus s = makeDirectories(outDir_);
  dirReady_ = s.ok();
  return s;
}

IoStatus RunOutputs::print(const World &world) {
  if (IoStatus s = ensureDir(); !s.ok())
    return s;
  WorldFrame view(world, wallColours_);
  return writeDat(view.frame(), datFileName(outDir_, world.step()));
}

IoStatus RunOutputs::vtk(const World &world) {
  if (IoStatus s = ensureDir(); !s.ok())
    return s;
  WorldFrame view(world, wallColours_);
  return pvd_.addFrame(view.frame());
}

IoStatus RunOutputs::save(const World &world, const std::array<std::uint64_t, 4> &rngState, const std::string &path,
                          std::string *savedPath) {
  std::string target = path;
  if (target.empty()) {
    if (IoStatus s = ensureDir(); !s.ok())
      return s;
    target = savFileName(outDir_, world.step());
  }
  if (savedPath)
    *savedPath = target;
  return writeCheckpoint(captureWorld(world, rngState, wallColours_), target);
}

IoStatus RunOutputs::resumed(std::uint64_t step) { return pvd_.resumeFrom(step); }

} // namespace vbox::io
