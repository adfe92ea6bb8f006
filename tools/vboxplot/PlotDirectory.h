// vboxplot's work: draw every all_*.dat of a folder, in parallel with bounded workers.
#pragma once

#include "draw/FrameDrawing.h"
#include "io/IoStatus.h"

#include <string>
#include <vector>

namespace vbox::plot {

struct PlotRequest {
  std::string dataDir;   ///< where the all_*.dat files are
  std::string outputDir; ///< where the pictures go (vbox2jpg: the data folder)
  draw::PlotOptions options;
  draw::ImageFormat format = draw::ImageFormat::Jpeg;
  unsigned workers = 1;   ///< at most this many pictures are drawn at once
  bool captions = true;   ///< "step N   t = T s" above each picture
  int animationDpi = 0;   ///< > 0: also keep a raster of each frame at this dpi, for --gif/--mp4
};

struct PlotResult {
  std::vector<std::string> written;             ///< picture paths, in step order
  std::vector<io::IoStatus> errors;             ///< one per file that failed, in step order
  std::vector<draw::RasterImage> animation;     ///< frames for the animation, in step order
};

/// The all_<digits>.dat files of `dir`, sorted by step. A folder that cannot be read is an error.
io::IoStatus listDatFiles(const std::string &dir, std::vector<std::string> &files);

/// "all_0000046000.dat" -> "<outputDir>/all_0000046000<ext>".
std::string picturePath(const std::string &datPath, const std::string &outputDir, draw::ImageFormat format);

/// Draws every file. Unset xmax/ymax are fixed once for the whole run, from the largest extent
/// of the first and the last frame, so all pictures (and animation frames) share one window.
PlotResult plotDirectory(const PlotRequest &request, const std::vector<std::string> &datFiles);

} // namespace vbox::plot
