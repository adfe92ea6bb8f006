// Drawing a frame with cairo (FrameDrawing.h): one painter for every format, so PS, PDF, SVG,
// PNG and JPEG show the same picture.
#include "draw/FrameDrawing.h"

#include "draw/CairoSupport.h"
#include "draw/TopSurface.h"
#include "io/AtomicFile.h"

#include <algorithm>
#include <cairo-pdf.h>
#include <cairo-ps.h>
#include <cairo-svg.h>
#include <cairo.h>
#include <cmath>
#include <cstdio>
#include <jpeglib.h>

namespace vbox::draw {

namespace {

constexpr double kPointsPerCm = 72.0 / 2.54;
constexpr const char *kFontFamily = "DejaVu Sans";

void setColour(cairo_t *cr, const Rgb &c) { cairo_set_source_rgb(cr, c.r, c.g, c.b); }

std::string kmLabel(double metres) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", metres / 1000.0);
  return std::string(std::string_view(buf) == "-0" ? "0" : buf);
}

void paintParticles(cairo_t *cr, const io::Frame &frame, const PlotOptions &o, const PlotLayout &L) {
  const io::ParticleColumns &p = frame.particles;
  double scale = L.plotWidth / (L.xmax - L.xmin);
  // One fill per colour: fewer state changes, identical picture.
  for (int colour = 0; colour < 10; ++colour) {
    bool any = false;
    for (size_t i = 0; i < p.size(); ++i) {
      if (std::min<int>(p.colour[i], 9) != colour)
        continue;
      double cx = L.pageX(p.x[i] + o.xmove), cy = L.pageY(p.y[i] + o.ymove);
      double r = p.radius[i] * scale;
      cairo_new_sub_path(cr);
      cairo_arc(cr, cx, cy, r, 0, 2 * M_PI);
      any = true;
    }
    if (any) {
      setColour(cr, o.colours[static_cast<size_t>(colour)]);
      cairo_fill(cr);
    }
  }
}

void paintBonds(cairo_t *cr, const io::Frame &frame, const PlotOptions &o, const PlotLayout &L) {
  const io::ParticleColumns &p = frame.particles;
  // The manual: black no bond (broken), red bonded in tension, blue bonded in compression.
  const Rgb kinds[3] = {{0, 0, 0}, {0.85, 0, 0}, {0, 0, 0.85}};
  cairo_set_line_width(cr, o.lineWidth * 0.4);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (int kind = 0; kind < 3; ++kind) {
    bool any = false;
    for (const io::BondLink &b : frame.bonds) {
      int k = !b.intact ? 0 : (b.normalForce > 0 ? 1 : 2);
      if (k != kind)
        continue;
      cairo_move_to(cr, L.pageX(p.x[b.a] + o.xmove), L.pageY(p.y[b.a] + o.ymove));
      cairo_line_to(cr, L.pageX(p.x[b.b] + o.xmove), L.pageY(p.y[b.b] + o.ymove));
      any = true;
    }
    if (any) {
      setColour(cr, kinds[kind]);
      cairo_stroke(cr);
    }
  }
}

void paintSurface(cairo_t *cr, const io::Frame &frame, const PlotOptions &o, const PlotLayout &L) {
  cairo_set_line_width(cr, o.lineWidth);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (const auto &run : topSurface(frame.particles)) {
    for (size_t k = 0; k < run.size(); ++k) {
      double x = L.pageX(run[k].x + o.xmove), y = L.pageY(run[k].y + o.ymove);
      k == 0 ? cairo_move_to(cr, x, y) : cairo_line_to(cr, x, y);
    }
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_stroke(cr);
}

void paintWalls(cairo_t *cr, const io::Frame &frame, const PlotOptions &o, const PlotLayout &L) {
  cairo_set_line_width(cr, o.lineWidth * 2);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  for (const io::WallSegment &w : frame.walls) {
    cairo_move_to(cr, L.pageX(w.x1 + o.xmove), L.pageY(w.y1 + o.ymove));
    cairo_line_to(cr, L.pageX(w.x2 + o.xmove), L.pageY(w.y2 + o.ymove));
    setColour(cr, o.colours[static_cast<size_t>(std::clamp(w.colour, 0, 9))]);
    cairo_stroke(cr);
  }
}

void paintAxes(cairo_t *cr, const PlotOptions &o, const PlotLayout &L) {
  const double left = L.plotLeft, top = L.plotTop, right = left + L.plotWidth, bottom = top + L.plotHeight;
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, o.lineWidth);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_SQUARE);
  if (o.leftShow) {
    cairo_move_to(cr, left, top);
    cairo_line_to(cr, left, bottom);
  }
  if (o.rightShow) {
    cairo_move_to(cr, right, top);
    cairo_line_to(cr, right, bottom);
  }
  if (o.bottomShow) {
    cairo_move_to(cr, left, bottom);
    cairo_line_to(cr, right, bottom);
  }
  if (o.topShow) {
    cairo_move_to(cr, left, top);
    cairo_line_to(cr, right, top);
  }
  cairo_stroke(cr);

  // Ticks point outwards on the bottom and left axes; labels in km.
  const double major = o.fontSize * 0.45, minor = o.fontSize * 0.25;
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  auto strokeTicks = [&](double step, double length, double width) {
    cairo_set_line_width(cr, width);
    for (double x : ticks(L.xmin, L.xmax, step)) {
      cairo_move_to(cr, L.pageX(x), bottom);
      cairo_rel_line_to(cr, 0, length);
    }
    for (double y : ticks(L.ymin, L.ymax, step)) {
      cairo_move_to(cr, left, L.pageY(y));
      cairo_rel_line_to(cr, -length, 0);
    }
    cairo_stroke(cr);
  };
  strokeTicks(o.minorLocator, minor, o.lineWidth * 0.8);
  strokeTicks(o.majorLocator, major, o.lineWidth);

  cairo_select_font_face(cr, kFontFamily, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, o.fontSize);
  for (double x : ticks(L.xmin, L.xmax, o.majorLocator))
    showText(cr, L.pageX(x), bottom + major + o.fontSize * 0.35, kmLabel(x), 0.5, 0.0);
  for (double y : ticks(L.ymin, L.ymax, o.majorLocator))
    showText(cr, left - major - o.fontSize * 0.35, L.pageY(y), kmLabel(y), 1.0, 0.5);
  showText(cr, left + L.plotWidth / 2, bottom + major + o.fontSize * 1.75, "Distance (km)", 0.5, 0.0);
  cairo_save(cr);
  cairo_translate(cr, o.fontSize * 0.6, top + L.plotHeight / 2);
  cairo_rotate(cr, -M_PI / 2);
  showText(cr, 0, 0, "Height (km)", 0.5, 0.0);
  cairo_restore(cr);
}

void paintScaleBar(cairo_t *cr, const PlotOptions &o, const PlotLayout &L) {
  double length = niceLength(0.25 * (L.xmax - L.xmin));
  double widthPt = length / (L.xmax - L.xmin) * L.plotWidth;
  double right = L.plotLeft + L.plotWidth, barH = o.fontSize * 0.35;
  double y = L.plotTop - o.fontSize * 0.8 - barH;
  cairo_set_line_width(cr, o.lineWidth * 0.6);
  for (int half = 0; half < 2; ++half) {
    cairo_rectangle(cr, right - widthPt + half * widthPt / 2, y, widthPt / 2, barH);
    half == 0 ? cairo_set_source_rgb(cr, 0, 0, 0) : cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_stroke(cr);
  }
  cairo_set_font_size(cr, o.fontSize * 0.9);
  showText(cr, right - widthPt, y - o.fontSize * 0.25, "0", 0.5, 1.0);
  showText(cr, right, y - o.fontSize * 0.25, kmLabel(length) + " km", 1.0, 1.0);
  if (!o.caption.empty()) {
    cairo_set_font_size(cr, o.fontSize);
    showText(cr, L.plotLeft, y + barH, o.caption, 0.0, 1.0);
  }
}

/// Everything, in page points.
void paint(cairo_t *cr, const io::Frame &frame, const PlotOptions &o, const PlotLayout &L) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_save(cr);
  cairo_rectangle(cr, L.plotLeft, L.plotTop, L.plotWidth, L.plotHeight);
  cairo_clip(cr);
  paintParticles(cr, frame, o, L);
  if (o.bondPlot)
    paintBonds(cr, frame, o, L);
  if (o.surfaceShow)
    paintSurface(cr, frame, o, L);
  if (o.wallShow)
    paintWalls(cr, frame, o, L);
  cairo_restore(cr);
  paintAxes(cr, o, L);
  paintScaleBar(cr, o, L);
}

/// cairo stamps PostScript with the wall-clock time; a fixed stamp keeps pictures reproducible.
void fixPostScriptDate(std::string &ps) {
  const std::string key = "%%CreationDate:";
  size_t at = ps.find(key);
  if (at == std::string::npos)
    return;
  size_t end = ps.find('\n', at);
  ps.replace(at, end - at, key + " (reproducible)");
}

/// cairo numbers the top-level SVG group from a process-wide counter; pictures drawn in one
/// process (vboxplot's workers) must not differ by it.
void fixSvgSurfaceId(std::string &svg) {
  const std::string key = "<g id=\"surface";
  size_t at = svg.find(key);
  if (at == std::string::npos)
    return;
  size_t digits = at + key.size(), end = svg.find('"', digits);
  std::string id = svg.substr(digits - 7, end - digits + 7);
  if (svg.find("#" + id + "\"") == std::string::npos)
    svg.replace(digits, end - digits, "1");
}

cairo_surface_t *rasterSurface(const io::Frame &frame, const PlotOptions &o, PlotLayout &L, double &ppp) {
  L = layoutPlot(frame, o);
  ppp = o.dpi / 72.0;
  int w = static_cast<int>(std::ceil(L.pageWidth * ppp)), h = static_cast<int>(std::ceil(L.pageHeight * ppp));
  cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
  cairo_t *cr = cairo_create(s);
  cairo_scale(cr, ppp, ppp);
  paint(cr, frame, o, L);
  cairo_destroy(cr);
  cairo_surface_flush(s);
  return s;
}

std::string encodeJpeg(const RasterImage &img) {
  jpeg_compress_struct info{};
  jpeg_error_mgr err{};
  info.err = jpeg_std_error(&err);
  jpeg_create_compress(&info);
  unsigned char *buffer = nullptr;
  unsigned long size = 0;
  jpeg_mem_dest(&info, &buffer, &size);
  info.image_width = static_cast<JDIMENSION>(img.width);
  info.image_height = static_cast<JDIMENSION>(img.height);
  info.input_components = 3;
  info.in_color_space = JCS_RGB;
  jpeg_set_defaults(&info);
  jpeg_set_quality(&info, 92, TRUE);
  info.density_unit = 1;
  info.X_density = info.Y_density = static_cast<UINT16>(std::lround(img.pixelsPerPoint * 72));
  jpeg_start_compress(&info, TRUE);
  while (info.next_scanline < info.image_height) {
    JSAMPROW row = const_cast<JSAMPROW>(&img.rgb[static_cast<size_t>(info.next_scanline) * img.width * 3]);
    jpeg_write_scanlines(&info, &row, 1);
  }
  jpeg_finish_compress(&info);
  std::string out(reinterpret_cast<char *>(buffer), size);
  jpeg_destroy_compress(&info);
  free(buffer);
  return out;
}

} // namespace

std::string encodePng(const RasterImage &img) {
  cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, img.width, img.height);
  cairo_surface_flush(s);
  unsigned char *data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  for (int y = 0; y < img.height; ++y) {
    auto *row = reinterpret_cast<std::uint32_t *>(data + static_cast<size_t>(y) * stride);
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t *p = &img.rgb[(static_cast<size_t>(y) * img.width + x) * 3];
      row[x] = (std::uint32_t{p[0]} << 16) | (std::uint32_t{p[1]} << 8) | p[2];
    }
  }
  cairo_surface_mark_dirty(s);
  std::string bytes;
  if (cairo_surface_write_to_png_stream(s, appendToString, &bytes) != CAIRO_STATUS_SUCCESS)
    bytes.clear();
  cairo_surface_destroy(s);
  return bytes;
}

bool parseImageFormat(const std::string &name, ImageFormat &out) {
  if (name == "ps")
    out = ImageFormat::Ps;
  else if (name == "pdf")
    out = ImageFormat::Pdf;
  else if (name == "svg")
    out = ImageFormat::Svg;
  else if (name == "png")
    out = ImageFormat::Png;
  else if (name == "jpg" || name == "jpeg")
    out = ImageFormat::Jpeg;
  else
    return false;
  return true;
}

const char *imageExtension(ImageFormat format) {
  switch (format) {
  case ImageFormat::Ps: return ".ps";
  case ImageFormat::Pdf: return ".pdf";
  case ImageFormat::Svg: return ".svg";
  case ImageFormat::Png: return ".png";
  case ImageFormat::Jpeg: return ".jpg";
  }
  return "";
}

std::string checkPlotOptions(const PlotOptions &o) {
  if (o.xmin && o.xmax && *o.xmax <= *o.xmin)
    return "--xmax must be greater than --xmin";
  if (o.ymin && o.ymax && *o.ymax <= *o.ymin)
    return "--ymax must be greater than --ymin";
  if (!(o.majorLocator > 0) || !(o.minorLocator > 0))
    return "--major_locator and --minor_locator must be positive";
  if (!(o.fontSize > 0) || o.fontSize > 200)
    return "--fontsize must be between 0 and 200";
  if (o.dpi < 10 || o.dpi > 2400)
    return "--dpi must be between 10 and 2400";
  if (!(o.lineWidth > 0))
    return "--linewidth must be positive";
  if (!(o.pageSize >= 2 && o.pageSize <= 200))
    return "--pagesize must be between 2 and 200 (cm)";
  return "";
}

PlotLayout layoutPlot(const io::Frame &frame, const PlotOptions &o) {
  PlotLayout L{};
  L.xmin = o.xmin.value_or(0.0);
  L.ymin = o.ymin.value_or(0.0);
  double dataXmax = L.xmin, dataYmax = L.ymin;
  const io::ParticleColumns &p = frame.particles;
  for (size_t i = 0; i < p.size(); ++i) {
    dataXmax = std::max(dataXmax, p.x[i] + o.xmove + p.radius[i]);
    dataYmax = std::max(dataYmax, p.y[i] + o.ymove + p.radius[i]);
  }
  for (const io::WallSegment &w : frame.walls) {
    dataXmax = std::max({dataXmax, w.x1 + o.xmove, w.x2 + o.xmove});
    dataYmax = std::max({dataYmax, w.y1 + o.ymove, w.y2 + o.ymove});
  }
  L.xmax = o.xmax.value_or(dataXmax);
  L.ymax = o.ymax.value_or(dataYmax);
  if (!(L.xmax > L.xmin))
    L.xmax = L.xmin + o.majorLocator;
  if (!(L.ymax > L.ymin))
    L.ymax = L.ymin + o.majorLocator;
  const double f = o.fontSize;
  L.pageWidth = o.pageSize * kPointsPerCm;
  L.plotLeft = f * 4.2;
  L.plotTop = f * 3.2;
  L.plotWidth = L.pageWidth - L.plotLeft - f * 1.5;
  L.plotHeight = L.plotWidth * (L.ymax - L.ymin) / (L.xmax - L.xmin);
  L.pageHeight = L.plotTop + L.plotHeight + f * 4.0;
  return L;
}

RasterImage renderRaster(const io::Frame &frame, const PlotOptions &o) {
  PlotLayout L;
  RasterImage img;
  cairo_surface_t *s = rasterSurface(frame, o, L, img.pixelsPerPoint);
  img.width = cairo_image_surface_get_width(s);
  img.height = cairo_image_surface_get_height(s);
  int stride = cairo_image_surface_get_stride(s);
  const unsigned char *data = cairo_image_surface_get_data(s);
  img.rgb.resize(static_cast<size_t>(img.width) * img.height * 3);
  for (int y = 0; y < img.height; ++y) {
    const auto *row = reinterpret_cast<const std::uint32_t *>(data + static_cast<size_t>(y) * stride);
    for (int x = 0; x < img.width; ++x) {
      std::uint8_t *px = &img.rgb[(static_cast<size_t>(y) * img.width + x) * 3];
      px[0] = static_cast<std::uint8_t>(row[x] >> 16);
      px[1] = static_cast<std::uint8_t>(row[x] >> 8);
      px[2] = static_cast<std::uint8_t>(row[x]);
    }
  }
  cairo_surface_destroy(s);
  return img;
}

io::IoStatus renderFrame(const io::Frame &frame, const PlotOptions &o, ImageFormat format, std::string &bytes,
                         const std::string &path) {
  bytes.clear();
  if (std::string why = checkPlotOptions(o); !why.empty())
    return io::IoStatus::failure(path, why);
  if (format == ImageFormat::Jpeg) {
    bytes = encodeJpeg(renderRaster(frame, o));
    return io::IoStatus::success();
  }
  cairo_status_t status;
  if (format == ImageFormat::Png) {
    bytes = encodePng(renderRaster(frame, o));
    status = bytes.empty() ? CAIRO_STATUS_WRITE_ERROR : CAIRO_STATUS_SUCCESS;
  } else {
    PlotLayout L = layoutPlot(frame, o);
    cairo_surface_t *s = nullptr;
    if (format == ImageFormat::Ps) {
      s = cairo_ps_surface_create_for_stream(appendToString, &bytes, L.pageWidth, L.pageHeight);
      cairo_ps_surface_set_eps(s, 0);
    } else if (format == ImageFormat::Pdf) {
      s = cairo_pdf_surface_create_for_stream(appendToString, &bytes, L.pageWidth, L.pageHeight);
      cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATOR, "vboxc");
      cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATE_DATE, "2000-01-01T00:00:00Z");
    } else {
      s = cairo_svg_surface_create_for_stream(appendToString, &bytes, L.pageWidth, L.pageHeight);
      cairo_svg_surface_set_document_unit(s, CAIRO_SVG_UNIT_PT);
    }
    cairo_t *cr = cairo_create(s);
    paint(cr, frame, o, L);
    cairo_show_page(cr);
    cairo_destroy(cr);
    cairo_surface_finish(s);
    status = cairo_surface_status(s);
    cairo_surface_destroy(s);
    if (format == ImageFormat::Ps)
      fixPostScriptDate(bytes);
    if (format == ImageFormat::Svg)
      fixSvgSurfaceId(bytes);
  }
  if (status != CAIRO_STATUS_SUCCESS)
    return io::IoStatus::failure(path, std::string("drawing failed: ") + cairo_status_to_string(status));
  return io::IoStatus::success();
}

io::IoStatus drawFrameToFile(const io::Frame &frame, const PlotOptions &o, ImageFormat format,
                             const std::string &path) {
  std::string bytes;
  if (io::IoStatus s = renderFrame(frame, o, format, bytes, path); !s.ok())
    return s;
  return io::writeFileAtomically(path, bytes);
}

} // namespace vbox::draw
