// Critical time step of a starting pack whose particles are known (a RES checkpoint, a LOAD
// file) from its actual contacts, bonds and wall contacts (PHYSICS.md §9): per particle the
// PFC min(√(m/k_tran), √(I/k_rot)) of its real stiffness sums, the quantity the engine's
// running estimate (World::criticalTimeStep, `SET FRAC`) takes, with the factors of
// CriticalTimeStep.h. The a-priori estimate still covers what the pack does not show (impacts
// from moving walls, new contacts); withPack() takes the stricter of the two.
#pragma once

#include "stability/CriticalTimeStep.h"

#include <cstddef>
#include <limits>
#include <vector>

namespace vbox::stability {

/// One particle of the pack with the material it holds (or, where a script may have changed
/// it, the conservative extreme: lightest density, stiffest moduli, highest friction).
struct PackParticle {
  double x = 0.0, y = 0.0, radius = 0.0; // m
  double mass = 0.0;                     // kg
  double inertia = 0.0;                  // kg·m²
  ContactModel model = ContactModel::Linear;
  double kn = 0.0, ks = 0.0;        // N/m, linear
  double shear = 0.0, poiss = 0.0;  // Pa, Hertz
  double fric = 0.0;                // 0: a contact's shear spring slips at zero force
  double damp = 0.0;                // local damping α
};

enum class BondKind { Contact, Elastic };

/// An intact bond between particles a and b (indices into PackInput::particles). A contact
/// bond keeps the contact's springs (normal and shear) even apart; an elastic bond adds its
/// own springs k̄_nA, k̄_sA (N/m) and bending k̄_nI (N·m/rad) (PHYSICS §7, §8).
struct PackBond {
  std::size_t a = 0, b = 0;
  BondKind kind = BondKind::Contact;
  double knA = 0.0, ksA = 0.0, knI = 0.0;
};

/// A wall segment as it stands when the run starts.
struct PackWall {
  double x1 = 0.0, y1 = 0.0, x2 = 0.0, y2 = 0.0; // m
  double kn = 0.0, ks = 0.0;                      // N/m (ignored by Hertz, PHYSICS §5.2)
  double fric = 0.0;
};

struct PackInput {
  std::vector<PackParticle> particles;
  std::vector<PackBond> bonds;
  std::vector<PackWall> walls;
  HertzWallMode hertzWall = HertzWallMode::A;
};

struct PackEstimate {
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  double critical = kInf;     // s: kPackFactor · min over particles of pfcStep·damping
  double safeStep = kInf;     // s: kGuaranteedFactor · the same
  double pfcStep = kInf;      // s, undamped, of the limiting particle
  double dampingFactor = 1.0; // localDampingFactor of the limiting particle
  std::size_t particle = 0;   // index of the limiting particle
  StepLimit limit = StepLimit::None;
  int contacts = 0;           // touching particles and walls of the limiting particle
  int bonds = 0;              // its intact bonds
  double maxOverlapRatio = 0.0; // its largest contact overlap / its radius
  double kTran = 0.0;         // N/m, its sum
  double kRot = 0.0;          // N·m/rad
  std::size_t pairContacts = 0; // touching particle pairs in the pack
  std::size_t wallContacts = 0; // touching particle-wall pairs
};

/// Sums every contact's springs into its particles: Hertz tangent normal stiffness
/// 1.5·hn·√U at the contact's overlap and Mindlin shear stiffness at its force hn·U^{3/2};
/// linear k_n, k_s in series; a shear spring counts only where friction (both sides) or a
/// contact bond makes it carry force; lever arm R − U/2 as in the engine. Intact bonds add
/// their springs; a contact bond apart keeps the contact springs at its separation.
PackEstimate estimatePack(const PackInput& pack);

/// The stricter of the a-priori scene estimate and the pack's: when the pack limits, the
/// result carries its steps and a reason naming the particle ("a 60 m Hertz disk of the
/// starting pack at (x, y) m: ...").
SceneEstimate withPack(const SceneEstimate& prior, const PackEstimate& pack,
                       const PackInput& input, MassConvention mass);

} // namespace vbox::stability
