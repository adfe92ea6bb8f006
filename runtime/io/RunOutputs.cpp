// RunOutputs: each output command of a run as one call (RunOutputs.h).
#include "io/RunOutputs.h"

#include "draw/FrameDrawing.h"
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

IoStatus RunOutputs::ps(const World &world) {
  if (IoStatus s = ensureDir(); !s.ok())
    return s;
  WorldFrame view(world, wallColours_);
  draw::PlotOptions o;
  if (world.hasBox()) {
    const double *box = world.box();
    o.xmin = box[0];
    o.ymin = box[1];
    o.xmax = box[2];
    o.ymax = box[3];
  }
  char caption[96];
  std::snprintf(caption, sizeof caption, "step %llu   t = %g s", static_cast<unsigned long long>(world.step()),
                world.time());
  o.caption = caption;
  return draw::drawFrameToFile(view.frame(), o, draw::ImageFormat::Ps,
                               steppedFileName(outDir_, "all_", world.step(), ".ps"));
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
  return writeCheckpoint(captureWorld(world, rngState), target);
}

IoStatus RunOutputs::resumed(std::uint64_t step) { return pvd_.resumeFrom(step); }

} // namespace vbox::io
