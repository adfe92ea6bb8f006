// MP4 through an ffmpeg child process (Mp4Animation.h).
#include "Mp4Animation.h"

#include "io/AtomicFile.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

extern char **environ;

namespace vbox::plot {

std::string findProgram(const std::string &name) {
  const char *path = std::getenv("PATH");
  if (!path)
    return "";
  std::string dirs = path;
  size_t start = 0;
  while (start <= dirs.size()) {
    size_t end = dirs.find(':', start);
    if (end == std::string::npos)
      end = dirs.size();
    std::string candidate = (end > start ? dirs.substr(start, end - start) : std::string(".")) + "/" + name;
    if (::access(candidate.c_str(), X_OK) == 0)
      return candidate;
    start = end + 1;
  }
  return "";
}

io::IoStatus encodeMp4(const std::vector<draw::RasterImage> &frames, double fps, const std::string &ffmpeg,
                       const std::string &path) {
  if (frames.empty())
    return io::IoStatus::failure(path, "no pictures to animate");
  std::string tmpDir = path + ".frames" + std::to_string(::getpid());
  if (io::IoStatus s = io::makeDirectories(tmpDir); !s.ok())
    return s;
  for (size_t k = 0; k < frames.size(); ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "/frame_%06zu.png", k);
    if (io::IoStatus s = io::writeFileAtomically(tmpDir + name, draw::encodePng(frames[k])); !s.ok()) {
      std::filesystem::remove_all(tmpDir);
      return s;
    }
  }
  std::string partial = path + ".part.mp4";
  std::string rate = std::to_string(fps), input = tmpDir + "/frame_%06d.png";
  // Even width and height, as yuv420p requires.
  std::vector<std::string> args{ffmpeg, "-v", "error", "-y", "-framerate", rate, "-i", input,
                                "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2:color=white", "-pix_fmt", "yuv420p", partial};
  std::vector<char *> argv;
  for (std::string &a : args)
    argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  int rc = ::posix_spawn(&pid, ffmpeg.c_str(), nullptr, nullptr, argv.data(), environ);
  io::IoStatus result = io::IoStatus::success();
  if (rc != 0) {
    result = io::IoStatus::fromErrno("run ffmpeg for", path, rc);
  } else {
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
      result = io::IoStatus::failure(path, "ffmpeg failed (exit status " + std::to_string(WEXITSTATUS(status)) + ")");
    else if (::rename(partial.c_str(), path.c_str()) != 0)
      result = io::IoStatus::fromErrno("rename onto", path, errno);
  }
  std::filesystem::remove_all(tmpDir);
  ::unlink(partial.c_str());
  return result;
}

} // namespace vbox::plot
