// The one drawing of a frame (SET PS, vboxplot): particles in their layer colours, walls, bonds,
// the top surface, axes in km with ticks and a scale bar, to PS, PDF, SVG, PNG or JPEG.
#pragma once

#include "draw/PlotOptions.h"
#include "io/Frame.h"
#include "io/IoStatus.h"

#include <cstdint>
#include <string>
#include <vector>

namespace vbox::draw {

enum class ImageFormat { Ps, Pdf, Svg, Png, Jpeg };

/// "ps", "pdf", "svg", "png", "jpg"/"jpeg" -> format; false for anything else.
bool parseImageFormat(const std::string &name, ImageFormat &out);
/// The file extension written for a format, with the dot (".jpg" for JPEG).
const char *imageExtension(ImageFormat format);

/// Where the plot sits on the page, in PostScript points (1/72 in), y down.
struct PlotLayout {
  double xmin, xmax, ymin, ymax;        ///< world window, m (after the move)
  double pageWidth, pageHeight;         ///< pt
  double plotLeft, plotTop, plotWidth, plotHeight; ///< pt
  double pageX(double worldX) const { return plotLeft + (worldX - xmin) / (xmax - xmin) * plotWidth; }
  double pageY(double worldY) const { return plotTop + (ymax - worldY) / (ymax - ymin) * plotHeight; }
};

/// The window (options, else the data's extent from 0) and the page around it.
PlotLayout layoutPlot(const io::Frame &frame, const PlotOptions &options);

/// An RGB picture, 3 bytes per pixel, rows top to bottom.
struct RasterImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  double pixelsPerPoint = 1; ///< dpi / 72
};

/// Draws into pixels at options.dpi.
RasterImage renderRaster(const io::Frame &frame, const PlotOptions &options);

/// A raster as PNG bytes ("" if cairo fails).
std::string encodePng(const RasterImage &image);

/// The file's bytes in `format`. The same frame and options give the same bytes (the
/// PostScript and PDF dates are fixed).
io::IoStatus renderFrame(const io::Frame &frame, const PlotOptions &options, ImageFormat format,
                         std::string &bytes, const std::string &pathForMessages = "picture");

/// renderFrame() written atomically to `path`.
io::IoStatus drawFrameToFile(const io::Frame &frame, const PlotOptions &options, ImageFormat format,
                             const std::string &path);

} // namespace vbox::draw
