// vboxsim: builds the push-like benchmark scene (issue 3 "Speed") through the C ABI vboxrt.h
// and reports particle-steps per second per phase: settling, then bonded push at 2 m/s.
//
// Scene: `columns` x `rows` spheres of radius 60/80 m (deterministic mix) on a staggered
// lattice in a box with a floor and two side walls; Hertz G = 2.9e9 Pa, nu = 0.2,
// rho = 2500 kg/m^3, SET DISK off, DT = 0.05 s. Settling: gravity, DAMP 0.4, FRIC 0. Then
// elastic bonds (EBMOD = GBMOD = 2e8 Pa, TSTRENGTH 2e7, SSTRENGTH 4e7, FRIC 0.3) and the
// left wall pushes at 2 m/s.
#include "PushLikeScene.h"
#include "vboxrt.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <string>

namespace {

struct Options {
  int columns = 250, rows = 40;
  uint64_t settleSteps = 2000, pushSteps = 2000;
  uint64_t blocks = 1; // the push phase as this many engine calls, timed each
  int threads = 0;
  double skin = 0.0; // Verlet skin / largest radius, 0: the engine default
  bool json = false;
  std::string lammpsData; // write the initial lattice as a LAMMPS data file and stop
};

[[noreturn]] void usage(const char *argv0) {
  std::fprintf(stderr,
               "usage: %s [--columns N] [--rows N] [--settle STEPS] [--push STEPS] "
               "[--threads N] [--skin F] [--blocks N] [--json] [--lammps-data FILE]\n",
               argv0);
  std::exit(2);
}

Options parse(int argc, char **argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto next = [&]() -> const char * {
      if (i + 1 >= argc)
        usage(argv[0]);
      return argv[++i];
    };
    char *end = nullptr;
    auto number = [&](const char *s) {
      long long v = std::strtoll(s, &end, 10);
      if (*end != '\0' || v < 0)
        usage(argv[0]);
      return v;
    };
    if (a == "--columns") o.columns = static_cast<int>(number(next()));
    else if (a == "--rows") o.rows = static_cast<int>(number(next()));
    else if (a == "--settle") o.settleSteps = static_cast<uint64_t>(number(next()));
    else if (a == "--push") o.pushSteps = static_cast<uint64_t>(number(next()));
    else if (a == "--threads") o.threads = static_cast<int>(number(next()));
    else if (a == "--json") o.json = true;
    else if (a == "--blocks") o.blocks = static_cast<uint64_t>(number(next()));
    else if (a == "--skin") o.skin = std::strtod(next(), nullptr);
    else if (a == "--lammps-data") o.lammpsData = next();
    else usage(argv[0]);
  }
  if (o.columns < 2 || o.rows < 1 || o.blocks < 1 || (o.blocks > 1 && o.blocks > o.pushSteps))
    usage(argv[0]);
  return o;
}

int check(vbox_world *w, int status) {
  if (status != VBOX_OK) {
    std::fprintf(stderr, "vboxsim: %s\n", vbox_last_error(w));
    std::exit(status);
  }
  return status;
}

double residentMiB() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmRSS:", 0) == 0)
      return std::strtod(line.c_str() + 6, nullptr) / 1024.0;
  return 0.0;
}

double seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// CPU time of the whole process (all threads), s: on a shared machine it shows the work
// done even when the wall clock includes time the scheduler gave to others.
double cpuSeconds() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The same lattice for bench/engine/push.lmp: atom_style sphere lines
// "id type diameter density x y z".
int writeLammpsData(vbox_world *w, const std::string &path, double width, double height) {
  vbox_particle_view v;
  vbox_particles_view(w, &v);
  std::FILE *f = std::fopen(path.c_str(), "w");
  if (!f) {
    std::fprintf(stderr, "vboxsim: cannot write %s\n", path.c_str());
    return 4;
  }
  std::fprintf(f, "vboxsim push-like lattice\n\n%llu atoms\n1 atom types\n\n",
               static_cast<unsigned long long>(v.n));
  std::fprintf(f, "%.1f %.1f xlo xhi\n%.1f %.1f ylo yhi\n-100 100 zlo zhi\n\nAtoms\n\n",
               -200.0, width + 200.0, -200.0, height + 2000.0);
  for (uint64_t i = 0; i < v.n; ++i)
    std::fprintf(f, "%llu 1 %.6f 2500 %.6f %.6f 0\n", static_cast<unsigned long long>(i + 1),
                 2.0 * v.radius[i], v.x[i], v.y[i]);
  std::fclose(f);
  vbox_destroy(w);
  return 0;
}

} // namespace

int main(int argc, char **argv) {
  Options o = parse(argc, argv);
  double rssStart = residentMiB();
  vbox_world *w = vbox_create();
  if (!w)
    return 4;
  check(w, vbox_set_param(w, VBOX_PARAM_THREADS, o.threads));
  if (o.skin > 0.0)
    check(w, vbox_set_param(w, VBOX_PARAM_SKIN, o.skin));
  vbox::PushLikeBox box;
  check(w, vbox::buildPushLikeScene(w, o.columns, o.rows, &box));
  const double n = static_cast<double>(vbox_particle_count(w));
  if (!o.lammpsData.empty())
    return writeLammpsData(w, o.lammpsData, box.width, box.height);

  auto t0 = std::chrono::steady_clock::now();
  double c0 = cpuSeconds();
  check(w, vbox_cycle(w, o.settleSteps));
  auto t1 = std::chrono::steady_clock::now();
  double c1 = cpuSeconds();
  uint64_t settleBuilds = vbox_list_builds(w);

  check(w, vbox::startPushLikePush(w));
  uint64_t bonds = vbox_bond_count_intact(w);
  // With --blocks B the push runs as B engine calls (the same steps: results do not depend on
  // how a run is cut into calls) and the fastest block is reported too: on a shared machine
  // the others' load only ever adds time, so the minimum over short blocks is the steadiest
  // figure for comparing builds.
  auto t2 = std::chrono::steady_clock::now();
  double c2 = cpuSeconds();
  double bestBlockWall = INFINITY, bestBlockCpu = INFINITY;
  const uint64_t blockSteps = o.pushSteps / o.blocks;
  for (uint64_t b = 0; b < o.blocks; ++b) {
    uint64_t steps = b + 1 < o.blocks ? blockSteps : o.pushSteps - blockSteps * (o.blocks - 1);
    auto b0 = std::chrono::steady_clock::now();
    double bc0 = cpuSeconds();
    check(w, vbox_cycle(w, steps));
    if (steps == blockSteps) {
      bestBlockWall = std::min(bestBlockWall, seconds(b0, std::chrono::steady_clock::now()));
      bestBlockCpu = std::min(bestBlockCpu, cpuSeconds() - bc0);
    }
  }
  auto t3 = std::chrono::steady_clock::now();
  double c3 = cpuSeconds();
  uint64_t pushBuilds = vbox_list_builds(w) - settleBuilds;

  vbox_energy e;
  vbox_energy_get(w, &e);
  double settle = seconds(t0, t1), push = seconds(t2, t3);
  double settleRate = settle > 0 ? n * o.settleSteps / settle : 0.0;
  double pushRate = push > 0 ? n * o.pushSteps / push : 0.0;
  double bytesPerParticle = (residentMiB() - rssStart) * 1048576.0 / n;
  if (o.json) {
    std::printf("{\"particles\": %.0f, \"threads\": %d, \"settle_steps\": %llu, "
                "\"settle_pss\": %.0f, \"push_steps\": %llu, \"push_pss\": %.0f, "
                "\"bonds\": %llu, \"bonds_intact_end\": %llu, \"bytes_per_particle\": %.0f, "
                "\"top\": %.3f, \"energy_residual\": %.3e, \"settle_cpu_s\": %.3f, "
                "\"push_cpu_s\": %.3f, \"settle_wall_s\": %.3f, \"push_wall_s\": %.3f, "
                "\"settle_builds\": %llu, \"push_builds\": %llu}\n",
                n, o.threads, static_cast<unsigned long long>(o.settleSteps), settleRate,
                static_cast<unsigned long long>(o.pushSteps), pushRate,
                static_cast<unsigned long long>(bonds),
                static_cast<unsigned long long>(vbox_bond_count_intact(w)), bytesPerParticle,
                vbox_top(w, nullptr), e.relativeResidual, c1 - c0, c3 - c2, settle, push,
                static_cast<unsigned long long>(settleBuilds),
                static_cast<unsigned long long>(pushBuilds));
    if (o.blocks > 1)
      std::printf("{\"push_block_steps\": %llu, \"push_block_best_pss\": %.0f, "
                  "\"push_block_best_wall_s\": %.4f, \"push_block_best_cpu_s\": %.4f}\n",
                  static_cast<unsigned long long>(blockSteps), n * blockSteps / bestBlockWall,
                  bestBlockWall, bestBlockCpu);
  } else {
    std::printf("particles %.0f, threads %d\n", n, o.threads);
    std::printf("settling: %llu steps in %.3f s (cpu %.3f s) = %.3g particle-steps/s\n",
                static_cast<unsigned long long>(o.settleSteps), settle, c1 - c0, settleRate);
    std::printf("push:     %llu steps in %.3f s (cpu %.3f s) = %.3g particle-steps/s (%llu bonds, %llu intact)\n",
                static_cast<unsigned long long>(o.pushSteps), push, c3 - c2, pushRate,
                static_cast<unsigned long long>(bonds),
                static_cast<unsigned long long>(vbox_bond_count_intact(w)));
    if (o.blocks > 1)
      std::printf("fastest push block: %llu steps in %.4f s (cpu %.4f s) = %.3g particle-steps/s\n",
                  static_cast<unsigned long long>(blockSteps), bestBlockWall, bestBlockCpu,
                  n * blockSteps / bestBlockWall);
    std::printf("memory:   %.0f bytes per particle (resident growth)\n", bytesPerParticle);
    std::printf("top %.1f m, energy residual %.2e\n", vbox_top(w, nullptr), e.relativeResidual);
  }
  vbox_destroy(w);
  return 0;
}
