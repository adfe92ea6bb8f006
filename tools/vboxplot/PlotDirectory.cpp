// Drawing a folder of all_*.dat files with a bounded pool of threads (PlotDirectory.h).
#include "PlotDirectory.h"

#include "io/AtomicFile.h"
#include "io/DatFile.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <dirent.h>
#include <thread>

namespace vbox::plot {

namespace {

bool isDatName(const std::string &name) {
  if (name.size() <= 8 || name.rfind("all_", 0) != 0 || name.substr(name.size() - 4) != ".dat")
    return false;
  return std::all_of(name.begin() + 4, name.end() - 4, [](char c) { return c >= '0' && c <= '9'; });
}

std::string caption(const io::FrameData &f) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "step %llu   t = %g s", static_cast<unsigned long long>(f.step), f.time);
  return buf;
}

} // namespace

io::IoStatus listDatFiles(const std::string &dir, std::vector<std::string> &files) {
  files.clear();
  DIR *d = ::opendir(dir.c_str());
  if (!d)
    return io::IoStatus::fromErrno("read the folder", dir, errno);
  std::vector<std::string> names;
  while (dirent *e = ::readdir(d))
    if (isDatName(e->d_name))
      names.emplace_back(e->d_name);
  ::closedir(d);
  // Digits of different lengths (a step past 10 digits) sort by value, not by text.
  std::sort(names.begin(), names.end(), [](const std::string &a, const std::string &b) {
    return a.size() != b.size() ? a.size() < b.size() : a < b;
  });
  for (const std::string &n : names)
    files.push_back(dir + "/" + n);
  return io::IoStatus::success();
}

std::string picturePath(const std::string &datPath, const std::string &outputDir, draw::ImageFormat format) {
  std::string base = io::baseNameOf(datPath);
  base = base.substr(0, base.size() - 4);
  return outputDir + "/" + base + draw::imageExtension(format);
}

PlotResult plotDirectory(const PlotRequest &request, const std::vector<std::string> &datFiles) {
  PlotResult result;
  const size_t n = datFiles.size();
  std::vector<io::IoStatus> status(n, io::IoStatus::success());
  std::vector<draw::RasterImage> frames(request.animationDpi > 0 ? n : 0);
  draw::PlotOptions options = request.options;

  // One window for the whole run (unless the user gave it).
  if (n > 0 && (!options.xmax || !options.ymax)) {
    double xmax = 0, ymax = 0;
    for (size_t k : {size_t{0}, n - 1}) {
      io::FrameData f;
      if (io::readDat(datFiles[k], f).ok()) {
        draw::PlotLayout L = draw::layoutPlot(f.view(), request.options);
        xmax = std::max(xmax, L.xmax);
        ymax = std::max(ymax, L.ymax);
      }
    }
    if (!options.xmax && xmax > 0)
      options.xmax = xmax;
    if (!options.ymax && ymax > 0)
      options.ymax = ymax;
  }

  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t k = next++; k < n; k = next++) {
      io::FrameData f;
      if (status[k] = io::readDat(datFiles[k], f); !status[k].ok())
        continue;
      draw::PlotOptions o = options;
      if (request.captions)
        o.caption = caption(f);
      status[k] = draw::drawFrameToFile(f.view(), o, request.format,
                                        picturePath(datFiles[k], request.outputDir, request.format));
      if (status[k].ok() && request.animationDpi > 0) {
        o.dpi = request.animationDpi;
        frames[k] = draw::renderRaster(f.view(), o);
      }
    }
  };
  unsigned workers = std::max(1u, std::min<unsigned>(request.workers, static_cast<unsigned>(std::max<size_t>(n, 1))));
  std::vector<std::thread> pool;
  for (unsigned w = 1; w < workers; ++w)
    pool.emplace_back(work);
  work();
  for (std::thread &t : pool)
    t.join();

  for (size_t k = 0; k < n; ++k) {
    if (!status[k].ok()) {
      result.errors.push_back(status[k]);
      continue;
    }
    result.written.push_back(picturePath(datFiles[k], request.outputDir, request.format));
    if (request.animationDpi > 0)
      result.animation.push_back(std::move(frames[k]));
  }
  return result;
}

} // namespace vbox::plot
