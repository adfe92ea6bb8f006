// The particle store (TEAM.md contract): structure of arrays, stable ids, group-name table.
#ifndef VBOX_PARTICLES_PARTICLESTORE_H
#define VBOX_PARTICLES_PARTICLESTORE_H

#include "vbox_kernel.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace vbox {

/// Material of one particle (PHYSICS.md §4-§6); SI units.
struct Material {
  double density = 0.0; ///< kg/m^3
  double fric = 0.0;    ///< Coulomb coefficient
  double damp = 0.0;    ///< local damping alpha
  double kn = 0.0;      ///< N/m, linear model
  double ks = 0.0;      ///< N/m, linear model
  double shear = 0.0;   ///< Pa, Hertz model
  double poiss = 0.0;   ///< Hertz model
  uint8_t model = VBOX_MODEL_LINEAR;
};

/// All particles as parallel arrays. Index order is an implementation detail (the engine
/// re-sorts for locality and compacts on deletion); `id` is the stable identity.
class ParticleStore {
public:
  std::vector<double> x, y, vx, vy, spin, fx, fy, moment, radius, mass, inertia;
  std::vector<double> density, fric, damp, kn, ks, shear, poiss;
  std::vector<uint8_t> model, colour, fixFlags;
  std::vector<int32_t> group;
  std::vector<uint64_t> id;

  std::size_t size() const { return x.size(); }

  /// Append a particle at rest with the given material; returns its index. Mass and
  /// inertia follow from `disk` (PHYSICS §1.3).
  std::size_t add(double px, double py, double r, const Material &mat, int32_t groupIndex,
                  bool disk);

  /// Set the material of particle i and recompute its mass and inertia.
  void setMaterial(std::size_t i, const Material &mat, bool disk);
  /// Recompute mass and inertia of every particle (after SET DISK).
  void updateMassAll(bool disk);
  Material materialOf(std::size_t i) const;

  /// Keep the particles `order[0..m)` (old indices) in that order; every array follows.
  void reorder(const std::vector<uint32_t> &order);

  /// Group-name table: index of `name`, created when missing.
  int32_t groupIndex(std::string_view name);
  /// Index of `name`, or -1.
  int32_t findGroup(std::string_view name) const;
  const std::vector<std::string> &groupNames() const { return groupNames_; }

  /// Current index of the particle with stable id, or -1 (O(n), for tools and tests).
  int64_t indexOfId(uint64_t stableId) const;

  uint64_t nextId() const { return nextId_; }
  /// For a restored store: the id the next added particle gets (above every id present).
  void setNextId(uint64_t next) { nextId_ = next; }

private:
  void updateMass(std::size_t i, bool disk);

  uint64_t nextId_ = 0;
  std::vector<std::string> groupNames_;
  std::unordered_map<std::string, int32_t> groupIndex_;
};

} // namespace vbox

#endif
