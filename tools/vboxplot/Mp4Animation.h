// The MP4 animation of a run (vboxplot --mp4), made by ffmpeg when it is installed.
#pragma once

#include "draw/FrameDrawing.h"
#include "io/IoStatus.h"

#include <string>
#include <vector>

namespace vbox::plot {

/// The path of an executable `name` on $PATH, or "" when there is none.
std::string findProgram(const std::string &name);

/// Writes the frames as PNG files into a temporary folder beside `path` and runs
/// `ffmpeg -framerate <fps> -i ... -pix_fmt yuv420p <path>` (spawned without a shell).
/// `ffmpeg` is the program's path from findProgram().
io::IoStatus encodeMp4(const std::vector<draw::RasterImage> &frames, double framesPerSecond, const std::string &ffmpeg,
                       const std::string &path);

} // namespace vbox::plot
