//===- Main.cpp - `vbox`, the VBOX-compatible front of `vboxc --run` ------===//
// `vbox [-j NUM] script.py` runs a script as the VBOX program did (LANGUAGE.md §8), by
// replacing itself with `vboxc --run script.py -- -j NUM` from its own directory (no shell).
// `-v` prints the version, `-h` the help; the manual's `-s`/`-g` (stress and strain from
// saved data) are refused with a message, since this build has no such post-processor.
#include <CLI/CLI.hpp>

#include <cerrno>
#include <climits>
#include <cstring>
#include <iostream>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

/// `vboxc` beside this executable.
std::string vboxcPath() {
  char self[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0)
    return "vboxc";
  std::string path(self, static_cast<std::size_t>(n));
  return path.substr(0, path.rfind('/') + 1) + "vboxc";
}

} // namespace

int main(int argc, char **argv) {
  CLI::App app{"vbox: run a VBOX 2D discrete-element script (compiled in-process by vboxc)", "vbox"};
  app.set_help_flag("-h,--help", "Print this help and exit");
  app.set_version_flag("-v,--version", std::string("vbox (vboxc ") + VBOXC_VERSION + ", VBOX 1.4 scripts)");
  std::string script;
  int threads = 0;
  std::string stressDir;
  double gridSize = 200.0;
  app.add_option("script", script, "The VBOX script (push.py ...)")->required();
  app.add_option("-j", threads, "Threads (default: OMP_NUM_THREADS, else the cores present)")
      ->check(CLI::Range(1, 4096));
  app.add_option("-s", stressDir, "Stress and strain from saved data into DIR/ss (not in this build)");
  app.add_option("-g", gridSize, "Grid size for -s (not in this build)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError &e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (!stressDir.empty()) {
    std::cerr << "vbox: error: -s (stress and strain from saved data) is not part of this build\n";
    return 2;
  }
  const std::string vboxc = vboxcPath();
  std::vector<std::string> args{vboxc, "--run", script};
  if (threads > 0)
    args.insert(args.end(), {"--", "-j", std::to_string(threads)});
  std::vector<char *> argvOut;
  for (std::string &arg : args)
    argvOut.push_back(arg.data());
  argvOut.push_back(nullptr);
  execv(vboxc.c_str(), argvOut.data());
  std::cerr << "vbox: error: cannot start '" << vboxc << "': " << std::strerror(errno) << "\n";
  return 2;
}
