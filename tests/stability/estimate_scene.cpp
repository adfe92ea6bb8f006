// stability_estimate: prints estimateScene() for a scene given on the command line, so the
// LAMMPS calibration (lammps/bisect.py) compares measured limits with the real estimator.
// Usage: stability_estimate mass=disk|sphere [g=9.8] [H=m] [packing=0.85] [v=m/s]
//   [overlap=U/R] [Z=4] [wallmode=A|B|C]
//   kind=linear|hertz,rho,kn,ks,G,nu,R,fric[,damp[,ebmod,gbmod]] ... [wall=kn,ks,fric] ...
#include "stability/CriticalTimeStep.h"

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

using namespace vbox::stability;

namespace {
std::vector<double> numbers(const std::string& text) {
  std::vector<double> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
    out.push_back(std::strtod(item.c_str(), nullptr));
  return out;
}

int usage(const char* arg) {
  std::fprintf(stderr, "stability_estimate: cannot read '%s'\n", arg);
  return 2;
}
} // namespace

int main(int argc, char** argv) {
  SceneInput scene;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    auto eq = arg.find('=');
    if (eq == std::string::npos)
      return usage(argv[i]);
    std::string key = arg.substr(0, eq), value = arg.substr(eq + 1);
    if (key == "mass")
      scene.mass = value == "sphere" ? MassConvention::Sphere : MassConvention::Disk;
    else if (key == "g")
      scene.load.gravity = std::strtod(value.c_str(), nullptr);
    else if (key == "H")
      scene.load.pileHeight = std::strtod(value.c_str(), nullptr);
    else if (key == "packing")
      scene.load.packing = std::strtod(value.c_str(), nullptr);
    else if (key == "v")
      scene.load.impactSpeed = std::strtod(value.c_str(), nullptr);
    else if (key == "overlap")
      scene.load.overlapRatio = std::strtod(value.c_str(), nullptr);
    else if (key == "Z")
      scene.coordination = std::atoi(value.c_str());
    else if (key == "wallmode")
      scene.hertzWall = value == "B" ? HertzWallMode::B
                        : value == "C" ? HertzWallMode::C
                                       : HertzWallMode::A;
    else if (key == "kind") {
      auto comma = value.find(',');
      if (comma == std::string::npos)
        return usage(argv[i]);
      std::vector<double> v = numbers(value.substr(comma + 1));
      if (v.size() < 7)
        return usage(argv[i]);
      MaterialKind k;
      k.model = value.substr(0, comma) == "hertz" ? ContactModel::Hertz : ContactModel::Linear;
      k.density = v[0], k.kn = v[1], k.ks = v[2], k.shear = v[3], k.poiss = v[4];
      k.radius = v[5], k.fric = v[6];
      if (v.size() >= 8)
        k.damp = v[7];
      if (v.size() >= 10)
        k.bondEbmod = v[8], k.bondGbmod = v[9];
      scene.kinds.push_back(k);
    } else if (key == "wall") {
      std::vector<double> v = numbers(value);
      if (v.size() != 3)
        return usage(argv[i]);
      scene.walls.push_back({v[0], v[1], v[2]});
    } else
      return usage(argv[i]);
  }
  SceneEstimate e = estimateScene(scene);
  std::printf("critical %.6g\npfc %.6g\nsafe %.6g\nrayleigh %.6g\nkind %zu\nlimit %s\n"
              "load %.6g\nforce %.6g\nktran %.6g\nkrot %.6g\nlabel %s\nreason %s\n",
              e.critical, e.pfcStep, e.safeStep, e.rayleigh, e.kind,
              e.limit == StepLimit::Translation ? "translation"
              : e.limit == StepLimit::Rotation  ? "rotation"
                                                : "none",
              e.loadFactor, e.contactForce, e.kTran, e.kRot, e.label.c_str(), e.reason.c_str());
  return 0;
}
