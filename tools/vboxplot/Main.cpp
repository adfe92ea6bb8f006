// vboxplot (alias vbox2jpg): draws every all_*.dat of a run folder like the manual's vbox2jpg
// (chapter 6), and optionally animates them (--gif, --mp4). Exit codes: 0, 2 usage, 4 I/O.
#include "GifAnimation.h"
#include "Mp4Animation.h"
#include "PlotDirectory.h"

#include "draw/ColourTable.h"
#include "io/AtomicFile.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <thread>

using namespace vbox;

namespace {

constexpr int kExitUsage = 2;

int fail(const io::IoStatus &s) {
  std::fprintf(stderr, "vboxplot: error: %s\n", s.message().c_str());
  return io::kExitIoError;
}

} // namespace

int main(int argc, char **argv) {
  CLI::App app{"vboxplot: draw the all_*.dat files of a VBOX run (the manual's vbox2jpg)", "vboxplot"};
  plot::PlotRequest req;
  draw::PlotOptions &o = req.options;
  double xmin = 0, ymin = 0, xmax = 0, ymax = 0;
  std::string format = "jpg", colormap, gif, mp4;
  unsigned workers = 24;
  int delay = 100, animationDpi = 100;
  bool noCaption = false, quiet = false;

  app.add_option("--dir", req.dataDir, "folder with the all_*.dat files")->required();
  app.add_option("--out", req.outputDir, "folder for the pictures (default: --dir)");
  app.add_option("--format", format, "ps, pdf, svg, png or jpg (default jpg, as vbox2jpg)");
  auto *xminOpt = app.add_option("--xmin", xmin, "x axis minimum, m (default 0)");
  auto *xmaxOpt = app.add_option("--xmax", xmax, "x axis maximum, m (default: the data's extent)");
  auto *yminOpt = app.add_option("--ymin", ymin, "y axis minimum, m (default 0)");
  auto *ymaxOpt = app.add_option("--ymax", ymax, "y axis maximum, m (default: the data's extent)");
  app.add_option("--xmove", o.xmove, "shift of every x coordinate, m (default 0)");
  app.add_option("--ymove", o.ymove, "shift of every y coordinate, m (default 0)");
  app.add_option("--major_locator", o.majorLocator, "major tick spacing, m (default 10000)");
  app.add_option("--minor_locator", o.minorLocator, "minor tick spacing, m (default 1000)");
  app.add_option("--fontsize", o.fontSize, "tick label size, pt (default 9)");
  app.add_option("--max_workers", workers, "pictures drawn at once (default 24, at most the cores present)");
  app.add_option("--dpi", o.dpi, "resolution of png/jpg pictures (default 600)");
  app.add_option("--linewidth", o.lineWidth, "line width, pt (default 0.8)");
  app.add_option("--pagesize", o.pageSize, "picture width, cm (default 14)");
  app.add_flag("--leftshow{true}", o.leftShow, "draw the left frame line (default true)");
  app.add_flag("--rightshow{true}", o.rightShow, "draw the right frame line (default true)");
  app.add_flag("--bottomshow{true}", o.bottomShow, "draw the bottom frame line (default true)");
  app.add_flag("--topshow{true}", o.topShow, "draw the top frame line (default true)");
  app.add_flag("--wallshow{true}", o.wallShow, "draw the walls (default true)");
  app.add_flag("--surfaceshow{true}", o.surfaceShow, "draw the top surface of the model (default true)");
  app.add_flag("--bondplot{true}", o.bondPlot,
               "draw bonds: black broken, red bonded in tension, blue bonded in compression (default false)");
  app.add_option("--colormap", colormap, "file of ten 'r g b' lines (searched in ., --dir, $HOME)");
  app.add_flag("--no-caption", noCaption, "no 'step N  t = T s' line above the pictures");
  app.add_option("--gif", gif, "also write this looping GIF animation of all frames");
  app.add_option("--mp4", mp4, "also write this MP4 animation (needs ffmpeg)");
  app.add_option("--delay", delay, "animation frame time, 1/100 s (convert's -delay, default 100)");
  app.add_option("--animation_dpi", animationDpi, "resolution of the animation frames (default 100)");
  app.add_flag("-q,--quiet", quiet, "print nothing but errors");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp &e) {
    return app.exit(e);
  } catch (const CLI::ParseError &e) {
    app.exit(e);
    return kExitUsage;
  }

  if (*xminOpt)
    o.xmin = xmin;
  if (*xmaxOpt)
    o.xmax = xmax;
  if (*yminOpt)
    o.ymin = ymin;
  if (*ymaxOpt)
    o.ymax = ymax;
  if (!draw::parseImageFormat(format, req.format)) {
    std::fprintf(stderr, "vboxplot: error: unknown --format '%s' (ps, pdf, svg, png, jpg)\n", format.c_str());
    return kExitUsage;
  }
  if (std::string why = draw::checkPlotOptions(o); !why.empty()) {
    std::fprintf(stderr, "vboxplot: error: %s\n", why.c_str());
    return kExitUsage;
  }
  if ((!gif.empty() || !mp4.empty()) && (delay < 1 || animationDpi < 10 || animationDpi > 600)) {
    std::fprintf(stderr, "vboxplot: error: --delay must be >= 1 and --animation_dpi between 10 and 600\n");
    return kExitUsage;
  }
  std::string ffmpeg;
  if (!mp4.empty()) {
    ffmpeg = plot::findProgram("ffmpeg");
    if (ffmpeg.empty()) {
      std::fprintf(stderr, "vboxplot: error: --mp4 needs ffmpeg, which is not on PATH; install ffmpeg "
                           "or use --gif for the animation\n");
      return kExitUsage;
    }
  }
  if (!colormap.empty())
    if (io::IoStatus s = draw::loadColourTable(colormap, req.dataDir, o.colours); !s.ok())
      return fail(s);
  if (req.outputDir.empty())
    req.outputDir = req.dataDir;
  else if (io::IoStatus s = io::makeDirectories(req.outputDir); !s.ok())
    return fail(s);

  std::vector<std::string> files;
  if (io::IoStatus s = plot::listDatFiles(req.dataDir, files); !s.ok())
    return fail(s);
  if (files.empty())
    return fail(io::IoStatus::failure(req.dataDir, "no all_<step>.dat files (written by SET PRINT)"));

  req.workers = std::max(1u, std::min(workers, std::max(1u, std::thread::hardware_concurrency())));
  req.captions = !noCaption;
  req.animationDpi = (!gif.empty() || !mp4.empty()) ? animationDpi : 0;
  plot::PlotResult result = plot::plotDirectory(req, files);
  for (const io::IoStatus &e : result.errors)
    std::fprintf(stderr, "vboxplot: error: %s\n", e.message().c_str());
  if (!quiet)
    std::printf("vboxplot: %zu of %zu pictures written to %s\n", result.written.size(), files.size(),
                req.outputDir.c_str());

  int code = result.errors.empty() ? 0 : io::kExitIoError;
  if (!gif.empty() && !result.animation.empty()) {
    std::string bytes;
    io::IoStatus s = plot::encodeGif(result.animation, delay, bytes, gif);
    if (s.ok())
      s = io::writeFileAtomically(gif, bytes);
    if (!s.ok())
      code = fail(s);
    else if (!quiet)
      std::printf("vboxplot: animation %s (%zu frames)\n", gif.c_str(), result.animation.size());
  }
  if (!mp4.empty() && !result.animation.empty()) {
    io::IoStatus s = plot::encodeMp4(result.animation, 100.0 / delay, ffmpeg, mp4);
    if (!s.ok())
      code = fail(s);
    else if (!quiet)
      std::printf("vboxplot: animation %s (%zu frames)\n", mp4.c_str(), result.animation.size());
  }
  return code;
}
