// RunOutputs::ps, the PS picture of a run (RunOutputs.h), in an object of its own: a program
// whose scene draws no pictures links the other outputs without pulling in cairo or libjpeg.
#include "io/RunOutputs.h"

#include "draw/FrameDrawing.h"
#include "io/AtomicFile.h"
#include "io/WorldFrame.h"

#include <cstdio>

namespace vbox::io {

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

} // namespace vbox::io
