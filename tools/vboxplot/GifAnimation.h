// The animated GIF of a run (vboxplot --gif): what the manual makes with `convert -delay 100 ... -loop 0`.
#pragma once

#include "draw/FrameDrawing.h"
#include "io/IoStatus.h"

#include <string>
#include <vector>

namespace vbox::plot {

/// Encodes the pictures as one looping GIF, each frame shown `delayCentiseconds` (convert's
/// -delay unit), each with its own 256-colour table (giflib's median cut). All pictures must have
/// the size of the first.
io::IoStatus encodeGif(const std::vector<draw::RasterImage> &frames, int delayCentiseconds, std::string &bytes,
                       const std::string &pathForMessages);

} // namespace vbox::plot
