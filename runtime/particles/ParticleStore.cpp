// The particle store: SoA arrays, mass and inertia from SET DISK (PHYSICS.md §1.3), reordering.
#include "particles/ParticleStore.h"

#include <cmath>

namespace vbox {

namespace {
constexpr double kPi = 3.14159265358979323846;

template <typename T> void permute(std::vector<T> &v, const std::vector<uint32_t> &order) {
  std::vector<T> out(order.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    out[k] = v[order[k]];
  v.swap(out);
}
} // namespace

std::size_t ParticleStore::add(double px, double py, double r, const Material &mat,
                               int32_t groupIndex, bool disk) {
  std::size_t i = size();
  x.push_back(px);
  y.push_back(py);
  for (auto *v : {&vx, &vy, &spin, &fx, &fy, &moment, &mass, &inertia})
    v->push_back(0.0);
  radius.push_back(r);
  density.push_back(0.0);
  fric.push_back(0.0);
  damp.push_back(0.0);
  kn.push_back(0.0);
  ks.push_back(0.0);
  shear.push_back(0.0);
  poiss.push_back(0.0);
  model.push_back(VBOX_MODEL_LINEAR);
  colour.push_back(0);
  fixFlags.push_back(0);
  group.push_back(groupIndex);
  id.push_back(nextId_++);
  setMaterial(i, mat, disk);
  return i;
}

void ParticleStore::setMaterial(std::size_t i, const Material &mat, bool disk) {
  density[i] = mat.density;
  fric[i] = mat.fric;
  damp[i] = mat.damp;
  kn[i] = mat.kn;
  ks[i] = mat.ks;
  shear[i] = mat.shear;
  poiss[i] = mat.poiss;
  model[i] = mat.model;
  updateMass(i, disk);
}

Material ParticleStore::materialOf(std::size_t i) const {
  Material m;
  m.density = density[i];
  m.fric = fric[i];
  m.damp = damp[i];
  m.kn = kn[i];
  m.ks = ks[i];
  m.shear = shear[i];
  m.poiss = poiss[i];
  m.model = model[i];
  return m;
}

// Disk: m = rho pi R^2 (t = 1), I = m R^2 / 2; sphere: m = rho 4/3 pi R^3, I = 2/5 m R^2.
void ParticleStore::updateMass(std::size_t i, bool disk) {
  double r = radius[i];
  if (disk) {
    mass[i] = density[i] * kPi * r * r;
    inertia[i] = 0.5 * mass[i] * r * r;
  } else {
    mass[i] = density[i] * 4.0 / 3.0 * kPi * r * r * r;
    inertia[i] = 0.4 * mass[i] * r * r;
  }
}

void ParticleStore::updateMassAll(bool disk) {
  for (std::size_t i = 0; i < size(); ++i)
    updateMass(i, disk);
}

void ParticleStore::reorder(const std::vector<uint32_t> &order) {
  for (auto *v : {&x, &y, &vx, &vy, &spin, &fx, &fy, &moment, &radius, &mass, &inertia,
                  &density, &fric, &damp, &kn, &ks, &shear, &poiss})
    permute(*v, order);
  permute(model, order);
  permute(colour, order);
  permute(fixFlags, order);
  permute(group, order);
  permute(id, order);
}

int32_t ParticleStore::groupIndex(std::string_view name) {
  if (int32_t g = findGroup(name); g >= 0)
    return g;
  int32_t g = static_cast<int32_t>(groupNames_.size());
  groupNames_.emplace_back(name);
  groupIndex_.emplace(groupNames_.back(), g);
  return g;
}

int32_t ParticleStore::findGroup(std::string_view name) const {
  auto it = groupIndex_.find(std::string(name));
  return it == groupIndex_.end() ? -1 : it->second;
}

int64_t ParticleStore::indexOfId(uint64_t stableId) const {
  for (std::size_t i = 0; i < id.size(); ++i)
    if (id[i] == stableId)
      return static_cast<int64_t>(i);
  return -1;
}

} // namespace vbox
