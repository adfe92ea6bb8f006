// The DEM world: particles, walls, bonds, neighbour lists and the step loop of PHYSICS.md §2.1;
// the C ABI (vboxrt.h) is a thin layer over this class.
#ifndef VBOX_ENGINE_WORLD_H
#define VBOX_ENGINE_WORLD_H

#include "engine/BondTable.h"
#include "integrate/EnergyLedger.h"
#include "integrate/InstabilityGuard.h"
#include "neighbour/PairSlices.h"
#include "neighbour/VerletList.h"
#include "particles/ParticleStore.h"
#include "particles/Walls.h"
#include "stability/CriticalTimeStep.h"
#include "vbox_kernel.h"

#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace vbox {

/// Result of an engine call; the values equal the project's exit codes (TEAM.md).
enum class Status : int { Ok = 0, InvalidInput = 1, Instability = 3, Io = 4 };

/// Which particles a command applies to: indices into the current store order.
using Selection = std::vector<uint32_t>;

/// Execution plan: never changes results (ARCHITECTURE.md §3; Halide's schedule).
struct ExecutionPlan {
  int threads = 0;              ///< 0: the OpenMP default
  uint64_t chunkSize = 1024;    ///< particles per kernel chunk
  double skinFactor = 0.3;      ///< Verlet skin as a fraction of the largest radius
  uint64_t resortEvery = 20;    ///< Morton re-sort every this many list builds (0: never)
  /// A step's two kernels chunk after chunk (parallelForChained: on one thread, each chunk
  /// integrated right after its forces; on a thread team, each thread its share's forces,
  /// then their integrations) where the guard allows it (World::fusedStepSafe;
  /// docs/performance.md "One loop per step"); the same results either way.
  bool fuseSteps = true;
  /// The force kernel's sliced pass where it covers the scene (World::slicedPassCovers,
  /// docs/performance.md "The sliced pair list in the engine"); off: the CSR pass for every
  /// scene. The same motion either way (the ledger's sums may differ in their last bits).
  bool slicePairs = true;
};

/// Physical parameters set by SET (PHYSICS.md §1.3, §2, §5.3, §8.1).
struct WorldParams {
  double dt = 0.0, gx = 0.0, gy = 0.0;
  double frac = 0.0; ///< SET FRAC safety factor, 0 when DT is fixed
  bool disk = true;
  unsigned hertzWallMode = VBOX_HERTZ_WALL_A;
  /// Elastic-bond cross-section: -1 follows SET DISK (slab when on), 0 circle, 1 slab.
  int bondSlab = -1;
  /// Whether elastic bonds made now get a slab's cross-section (else a circle's).
  bool slabBonds() const { return bondSlab < 0 ? disk : bondSlab == 1; }
};

/// Material fields a PROP command sets (bit per field of Material).
enum MaterialField : uint32_t {
  kDensity = 1u << 0, kFric = 1u << 1, kDamp = 1u << 2, kKn = 1u << 3, kKs = 1u << 4,
  kShear = 1u << 5, kPoiss = 1u << 6, kModel = 1u << 7
};

/// Everything a SAV checkpoint gives back to a world (io/WorldCheckpoint fills it). `lists`
/// holds the saved rows and history in its public arrays (pairOffset, pairJ, pairFs,
/// pairBond, wallOffset, wallIndex, wallFs, x0, y0); empty rows mean "rebuild at the next
/// step" (the physics then differs from an uninterrupted run only by the list timing).
struct WorldState {
  ParticleStore particles; ///< groups and next id included
  Walls walls;
  BondTable bonds;
  VerletList lists;
  uint64_t listBuilds = 0;
  WorldParams params;
  bool hasBox = false;
  double box[4] = {0, 0, 0, 0};
  uint64_t step = 0;
  double time = 0.0;
  uint64_t removed = 0;
  EnergyLedger ledger;
  bool listsDirty = false; ///< the lists were due for a rebuild at the next step
  bool edited = false;     ///< a command changed the state since the last step (ledger rebase)
};

class World {
public:
  World();

  // --- set-up commands -----------------------------------------------------------------
  Status setBox(double xmin, double ymin, double xmax, double ymax);
  Status createWall(int32_t id, double x1, double y1, double x2, double y2, double kn,
                    double ks, double fric);
  Status setWallVelocity(int32_t id, double vx, double vy);
  Status setWallProperties(int32_t id, uint32_t mask, double kn, double ks, double fric);
  Status setWallNodes(int32_t id, double x1, double y1, double x2, double y2);
  /// Add a particle with the default material (see setDefaultMaterial); returns its index.
  Status addParticle(double x, double y, double r, int32_t group, uint64_t *stableId);
  void setDefaultMaterial(const Material &m) { defaultMaterial_ = m; }
  Status setMaterial(const Selection &sel, uint32_t mask, const Material &m);
  Status setColour(const Selection &sel, int colour);
  Status setGroup(const Selection &sel, int32_t group);
  Status fix(const Selection &sel, uint8_t flags);
  Status free(const Selection &sel, uint8_t flags);
  /// INI/PROP xv yv spin: the stored value is the half-step velocity v^{-1/2} (§2.1).
  Status setVelocity(const Selection &sel, uint32_t mask, double vx, double vy, double spin);
  Status deleteParticles(const Selection &sel);

  Status setTimeStep(double dt);
  /// SET FRAC f: DT = f x the PFC critical step (min over particles of sqrt(m/k_tran),
  /// sqrt(I/k_rot) from the current contacts, stability/CriticalTimeStep.h), recomputed at
  /// every neighbour-list build. SET DT switches it off again.
  Status setTimeFraction(double frac);
  Status setGravity(double gx, double gy);
  Status setDisk(bool disk);
  Status setHertzWallMode(unsigned mode);
  Status setBondSection(int slab);
  void setPlan(const ExecutionPlan &plan) { plan_ = plan; listDirty_ = true; }

  /// RES: replace the whole state by a checkpoint's, checking its consistency (array
  /// sizes, bond and list indices); a resumed run continues bit for bit.
  Status restore(WorldState state);

  // --- bonds (PHYSICS §7, §8) ------------------------------------------------------------
  Status createContactBonds(const Selection &sel, double fnc, double fsc, double tolerate,
                            double rext);
  Status createElasticBonds(const Selection &sel, double eb, double gb, double sigc,
                            double tauc, double tolerate, double rext, bool setFric, double fric);
  Status breakBonds(const Selection &sel);
  uint64_t intactBondCount() const;
  uint64_t brokenBondCount() const;

  // --- running -----------------------------------------------------------------------------
  Status cycle(uint64_t steps);
  /// Cycle until wall `id` has travelled `distance` m from now (at most maxSteps, 0: no cap).
  Status runUntilWallMoved(int32_t id, double distance, uint64_t maxSteps);

  /// Replace the reference kernels by specialised ones valid for the feature bits
  /// `supported`; cycles whose features are not covered use the reference path.
  void setStepKernels(uint32_t supported, vbox_chunk_kernel forces, vbox_chunk_kernel integrate);
  /// Called with the last good state restored, before an instability returns (SAV hook).
  void setInstabilityHook(std::function<void(World &)> hook) { hook_ = std::move(hook); }
  /// Called once, at the first physically deep contact (InstabilityGuard.h), with the warning.
  void setWarningHook(std::function<void(const std::string &)> hook) { warningHook_ = std::move(hook); }
  /// Called after every step of cycle and runUntilWallMoved; true ends the run there (Ok).
  /// Lets a caller meet its output events inside one engine call, so results never depend
  /// on how a run is cut into calls (SET FRAC re-estimates DT at the start of each call).
  void setStepObserver(std::function<bool()> observer) { observer_ = std::move(observer); }

  // --- queries ---------------------------------------------------------------------------
  /// {top}: highest particle top y + R (0 without particles); over `sel` when non-null.
  double top(const Selection *sel = nullptr) const;
  uint64_t step() const { return step_; }
  double time() const { return time_; }
  uint64_t removedCount() const { return removed_; }
  const EnergyLedger &ledger() const { return ledger_; }
  const std::string &lastError() const { return error_; }
  /// Record a failure message from outside the engine (the C ABI's argument checks).
  void reportFailure(std::string message) { error_ = std::move(message); }
  /// Whether the next step rebuilds the lists, and whether a command changed the state since
  /// the last step (both saved by SAV, so a resumed run takes the same next step).
  bool listsDirty() const { return listDirty_; }
  bool editedSinceStep() const { return edited_; }
  /// Contacts past R/2 closing fast that the guard judged physical, and the deepest overlap.
  const DeepOverlapReport &deepOverlaps() const { return deepLog_.report(); }
  /// Wall crossings so far: a particle touching a wall from its active side at the start of a
  /// step and behind the wall's line, within the segment, at its end (docs/physics.md).
  uint64_t wallCrossings() const { return wallCrossings_; }

  ParticleStore &particles() { return p_; }
  const ParticleStore &particles() const { return p_; }
  Walls &walls() { return walls_; }
  const Walls &walls() const { return walls_; }
  /// The bonds and the lists with the kernels' latest pair state (syncPairState).
  const BondTable &bonds() const {
    syncPairState();
    return bonds_;
  }
  const VerletList &neighbours() const {
    syncPairState();
    return list_;
  }
  /// The slices of the lists as of the last step (empty where it ran the CSR pass).
  const PairSlices &pairSlices() const { return slices_; }
  /// Whether the last step ran the sliced pass.
  bool ranSlicedPass() const { return slicesBuilt_ && !slotsStale_; }
  const WorldParams &params() const { return params_; }
  const ExecutionPlan &plan() const { return plan_; }
  bool hasBox() const { return hasBox_; }
  /// Box as xmin, ymin, xmax, ymax.
  const double *box() const { return box_; }

  /// The PFC critical time step of the current state, s (PHYSICS.md §9). Particles without
  /// contacts count one like contact at the force of their own weight (1 % of R overlap
  /// without gravity), so a loose pack still gets a finite estimate.
  double criticalTimeStep();
  /// The largest DT at which no moving wall advances more than a tenth of the smallest
  /// radius per step (the checker's warning, stability::classifyWallSpeed); +inf without
  /// moving walls or particles. SET FRAC takes the smaller of this and f times the estimate.
  double movingWallTimeStep() const;
  /// The limits an instability message compares DT with (InstabilityGuard.h StepLimits).
  StepLimits stepLimits();

  /// The feature set of the current state (KernelConfig::features).
  uint32_t features() const;
  /// The kernel config of the next cycle.
  KernelConfig kernelConfig() const;
  /// Where the kernel chunks of the current lists start, and the particle count last
  /// (placeChunks).
  const std::vector<uint64_t> &kernelChunks() const { return chunkBegin_; }
  /// Per kernel chunk c: the lowest chunk with a row that has a partner in c (c if none), so
  /// a fused step on a thread team integrates c once the forces of those chunks up to c are
  /// done. Found only where the plan runs several threads (empty otherwise).
  const std::vector<uint64_t> &kernelChunkNeeds() const { return chunkNeeds_; }
  /// Steps run by parallelForChained (fusedStepSafe held) since the world was made; the
  /// others ran the two loops with the deep-contact check between them.
  uint64_t fusedSteps() const { return fusedSteps_; }

private:
  Status fail(Status s, std::string message);
  Status runUntil(uint64_t maxSteps, const std::function<bool()> &done);
  Status validateForCycle();
  void rebuildLists();
  void applyOrder(const std::vector<uint32_t> &order);
  void resortMorton();
  void removeOutsideBox();
  /// Places the kernel chunks of the current lists (chunkBegin_): by work, at multiples of
  /// chunkGranule(), as many as the plan's chunk size gives, rounded up to an even count
  /// (docs/performance.md "Chunks placed by work").
  void placeChunks();
  /// The particle index every kernel chunk starts at a multiple of; a chunk's ledger and
  /// guard slot is its begin / granule (KernelConfig::chunkSize).
  uint64_t chunkGranule() const;
  Status stepOnce(const KernelConfig &cfg, vbox_chunk_kernel forces, vbox_chunk_kernel integrate);
  /// Restore the last good state and stop with the message for the failure in step `badStep`.
  Status guardFailure(int64_t code, int64_t particle, const DeepContact &contact, uint64_t badStep);
  /// Between the force and integration phases of a step (state x^n, v^{n-1/2}, as the
  /// kernels saw it): judge every contact past R/2 (while `triggered` by the force kernel or
  /// within kDeepTrackingSteps of the last fast-closing one): stop or count it.
  Status trackDeepContacts(bool triggered);
  /// A chunk's wall crossings in a step: how many, and the first one's wall entry.
  struct ChunkCrossings {
    uint32_t count = 0, first = 0;
  };
  /// The crossings of particles [begin, end) in the step just integrated (movedWalls_).
  ChunkCrossings wallCrossingsIn(uint64_t begin, uint64_t end) const;
  /// Adds the chunks' crossings (chunkCrossings_) in chunk order; warns at the first ever.
  void countWallCrossings();
  /// Whether this step may integrate a chunk before the forces of the later chunks are done:
  /// only where the force kernel cannot flag VBOX_GUARD_OVERLAP (no contact can close by
  /// kFastClosingRatio of its smaller radius within a step of `dt`, from the particles' and
  /// walls' speeds) and no deep contact is tracked, so that the deep-contact check, which
  /// needs the state before any particle moves, has nothing to judge.
  bool fusedStepSafe(double dt) const;
  /// The bounds fusedStepSafe reads that steps do not keep: the largest speed of the
  /// particles and their smallest radius (at the start of every engine call and after edits).
  void measureFuseBounds();
  /// The smallest particle radius, m (+inf without particles).
  double smallestRadius() const;
  /// Each particle's k_tran and k_rot from its current contacts (PHYSICS §9); particles
  /// without contacts count one like contact at their own weight. Needs current lists.
  std::vector<stability::StiffnessSum> stiffnessSums() const;
  /// Overlap of ball i with wall w from its active side (<= 0: no contact), and the unit
  /// normal from the wall to the ball.
  double wallOverlap(std::size_t i, const WallSegment &w, double *nx, double *ny) const;
  /// kGuaranteedFactor x the PFC step of particle i x its DAMP factor.
  double guaranteedStep(std::size_t i, const stability::StiffnessSum &sum) const;
  void markEdited() { edited_ = true; }
  /// Whether the force kernels take the sliced pass for a step with the world's config `cfg`
  /// (ContactForceKernel.cpp slicedRows): a uniform Hertz material with intact elastic bonds
  /// and no intact contact bond. Every other scene keeps the CSR pass.
  static bool slicedPassCovers(const KernelConfig &cfg);
  /// The pair state's one source of truth for its readers: while the sliced pass runs, the
  /// kernels' working copy (slices_) is ahead of the list's pair arrays and the bond table;
  /// this stores it back. Every reader of pairFs, pairB or the bonds' state calls it (the
  /// accessors bonds() and neighbours() do), and every editor of them before its edit, then
  /// sets slotsStale_. Logically const: a reader sees the kernels' values either way.
  void syncPairState() const;
  /// Stores the working copy and forgets the slices: the list or its chunks change.
  void dropSlices();
  /// Forgets the slices and their working copy unstored: a restore replaced the state.
  void discardSlices();
  void saveGood();
  void restoreGood();
  template <typename MakeBond>
  Status createBonds(const Selection &sel, double tolerate, double rext, MakeBond &&make);

  ParticleStore p_;
  Walls walls_;
  BondTable bonds_;
  VerletList list_;
  PairSlices slices_;
  bool slicesBuilt_ = false;        ///< slices_ are those of the current list and chunks
  bool slotsStale_ = true;          ///< slices_' working copy is to be loaded before a step
  mutable bool slotsAhead_ = false; ///< the kernels wrote the working copy since its store
  WorldParams params_;
  ExecutionPlan plan_;
  Material defaultMaterial_;
  EnergyLedger ledger_;
  bool hasBox_ = false;
  double box_[4] = {0, 0, 0, 0};
  uint64_t step_ = 0;
  double time_ = 0.0;
  uint64_t removed_ = 0;
  bool listDirty_ = true;
  double skin_ = 0.0; ///< Verlet skin of the current lists, m
  bool edited_ = false;
  std::string error_;
  std::vector<uint64_t> chunkBegin_; ///< kernel chunk c is [chunkBegin_[c], chunkBegin_[c + 1])
  std::vector<uint64_t> chunkNeeds_; ///< per chunk: the lowest chunk with a row reaching into it
  /// VBOX_LEDGER_SLOTS per granule, written at chunk starts: zeroed by placeChunks, and each
  /// chunk's slots by its force task before its step's kernels add to them.
  std::vector<double> chunkLedger_;
  std::vector<int64_t> chunkStatus_; ///< 2 per granule, as chunkLedger_
  /// The kernels' arguments, rewritten only when they change (stepOnce): the run's config, and
  /// the view of the step's arrays.
  KernelConfig config_{};
  KernelView view_{};
  double previousKinetic_ = 0.0;
  uint64_t kineticGrowthSteps_ = 0;
  uint64_t deepTracking_ = 0; ///< steps of deep-contact tracking left
  DeepOverlapLog deepLog_;
  uint64_t wallCrossings_ = 0;
  double speed2_ = INFINITY;  ///< largest |v|^2 of the particles (NaN if any is NaN), (m/s)^2
  double minRadius_ = 0.0;    ///< smallest radius at the last measureFuseBounds, m
  /// Per kernel chunk, written by its integration task every step (sized by placeChunks):
  /// the largest |v|^2 after it, and the step's wall crossings.
  std::vector<double> chunkSpeed2_;
  std::vector<ChunkCrossings> chunkCrossings_;
  std::vector<WallSegment> movedWalls_;        ///< the walls where the current step moves them
  uint64_t fusedSteps_ = 0;
  std::function<void(const std::string &)> warningHook_;

  uint32_t specialisedFeatures_ = 0;
  vbox_chunk_kernel specialisedForces_ = nullptr, specialisedIntegrate_ = nullptr;
  std::function<void(World &)> hook_;
  std::function<bool()> observer_;

  struct GoodState;
  std::shared_ptr<GoodState> good_;
};

} // namespace vbox

#endif
