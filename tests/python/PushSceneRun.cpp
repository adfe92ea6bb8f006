// Runs push.py on a model of a chosen size into a data folder (all_*.dat, VTK, PS), for
// docs/images and for looking at the pictures:
//   PushSceneRun OUTDIR WIDTH FILL KEEP R1 R2 PUSH EVERY   (m; push.py: 40000 10000 4000 60 80 10000 1000)
#include "../unit/io/PushScene.h"

#include <chrono>
#include <cstdlib>

int main(int argc, char **argv) {
  if (argc != 9) {
    std::fprintf(stderr, "usage: %s OUTDIR WIDTH FILL KEEP R1 R2 PUSH EVERY\n", argv[0]);
    return 2;
  }
  vbox::test::PushSceneSize s;
  s.outDir = argv[1];
  double *fields[] = {&s.width, &s.fillHeight, &s.keepHeight, &s.r1, &s.r2, &s.push, &s.outputEvery};
  for (int k = 0; k < 7; ++k)
    *fields[k] = std::atof(argv[k + 2]);
  if (vbox::io::IoStatus st = vbox::io::makeDirectories(s.outDir); !st.ok()) {
    std::fprintf(stderr, "%s\n", st.message().c_str());
    return 4;
  }
  vbox::World w;
  auto start = std::chrono::steady_clock::now();
  vbox::io::PvdCollection pvd(s.outDir);
  bool ok = vbox::test::settlePushScene(w, s, pvd) && vbox::test::pushPushScene(w, s, pvd);
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%zu particles, %llu steps, %.1f s, intact bonds %llu, broken %llu\n", w.particles().size(),
              static_cast<unsigned long long>(w.step()), seconds,
              static_cast<unsigned long long>(w.intactBondCount()),
              static_cast<unsigned long long>(w.brokenBondCount()));
  return ok ? 0 : 3;
}
