/* The POD interface of the step kernels (TEAM.md "Physics kernels are written once"): the
 * feature/constant block KernelConfig, the raw-array KernelView, and the extern "C" chunk
 * entry points. Plain C so that generated code, clang-19 bitcode and g++ agree on layout. */
#ifndef VBOX_KERNEL_H
#define VBOX_KERNEL_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Feature bits of vbox_kernel_config.features. A specialised kernel has them as constants. */
enum {
  VBOX_FEAT_LINEAR = 1u << 0,           /* some particle uses the linear model (PHYSICS §4) */
  VBOX_FEAT_HERTZ = 1u << 1,            /* some particle uses Hertz-Mindlin (§5) */
  VBOX_FEAT_CONTACT_BONDS = 1u << 2,    /* contact bonds exist (§7) */
  VBOX_FEAT_ELASTIC_BONDS = 1u << 3,    /* elastic (parallel) bonds exist (§8) */
  VBOX_FEAT_WALLS = 1u << 4,            /* wall contacts exist (§3.2) */
  VBOX_FEAT_DAMPING = 1u << 5,          /* some DAMP > 0 (§6) */
  VBOX_FEAT_GRAVITY = 1u << 6,          /* gravity non-zero (§2.2) */
  VBOX_FEAT_UNIFORM_MATERIAL = 1u << 7, /* every particle has the material in the config */
  VBOX_FEAT_FIXITIES = 1u << 8,         /* some particle has a FIX flag (§2.3) */
  VBOX_FEAT_LEDGER = 1u << 9            /* accumulate the energy ledger (ARCHITECTURE §5) */
};

/* Particle fix flags (ParticleStore::fixFlags). */
enum { VBOX_FIX_X = 1u, VBOX_FIX_Y = 2u, VBOX_FIX_SPIN = 4u };

/* Contact model of a particle (ParticleStore::model). */
enum { VBOX_MODEL_LINEAR = 0u, VBOX_MODEL_HERTZ = 1u };

/* Hertz ball-wall overlap convention, PHYSICS §5.3. */
enum { VBOX_HERTZ_WALL_A = 0u, VBOX_HERTZ_WALL_B = 1u, VBOX_HERTZ_WALL_C = 2u };

/* Bond kinds and states (vbox_bond.kind / .broken). */
enum { VBOX_BOND_CONTACT = 1u, VBOX_BOND_ELASTIC = 2u };

/* Per-chunk ledger slots (vbox_kernel_view.chunkLedger, VBOX_LEDGER_SLOTS doubles a chunk). */
enum {
  VBOX_LEDGER_CONTACT_STRAIN = 0, /* J, contacts' elastic energy at x^n (§10) */
  VBOX_LEDGER_BOND_STRAIN,        /* J, elastic bonds' strain energy */
  VBOX_LEDGER_SLIP,               /* J this step, shear springs' dissipation (EnergyLedger.h) */
  VBOX_LEDGER_BOND_BREAK,         /* J this step, strain energy lost when bonds broke */
  VBOX_LEDGER_WALL_WORK,          /* J this step, work of moving walls on balls */
  VBOX_LEDGER_KINETIC,            /* J, kinetic energy at t^n, 1/2 m v^{n-1/2} v^{n+1/2} */
  VBOX_LEDGER_GRAVITY,            /* J, gravitational potential -m g.x at x^n */
  VBOX_LEDGER_DAMPING,            /* J this step, local damping dissipation */
  VBOX_LEDGER_PRESCRIBED,         /* J this step, work of the prescribed (fixed) velocities */
  VBOX_LEDGER_MAX_DISP2,          /* m^2, largest squared displacement since the list build */
  VBOX_LEDGER_BONDS_BROKEN,       /* count of bonds broken this step */
  VBOX_LEDGER_SLOTS
};

/* Guard codes (vbox_kernel_view.chunkStatus: code, particle index per chunk). */
enum { VBOX_GUARD_OK = 0, VBOX_GUARD_NOT_FINITE = 1, VBOX_GUARD_OVERLAP = 2 };

/* Material fields every particle shares in a partly uniform material
 * (vbox_kernel_config.uniformFields; only the compiler's specialised kernels set them). */
enum {
  VBOX_UNIFORM_FRIC = 1u << 0,
  VBOX_UNIFORM_DAMP = 1u << 1,
  VBOX_UNIFORM_KN = 1u << 2,
  VBOX_UNIFORM_KS = 1u << 3,
  VBOX_UNIFORM_SHEAR = 1u << 4,
  VBOX_UNIFORM_POISS = 1u << 5,
  VBOX_UNIFORM_MODEL = 1u << 6
};

/* Constants and feature flags of one cycle. The uniform material fields are read only when
 * VBOX_FEAT_UNIFORM_MATERIAL is set (all of them) or the field's uniformFields bit is (that
 * one); otherwise the per-particle arrays are. */
typedef struct vbox_kernel_config {
  uint32_t features;
  uint32_t hertzWallMode;  /* VBOX_HERTZ_WALL_* */
  uint64_t chunkSize;      /* chunks start at multiples of it; chunk index = begin / chunkSize */
  double dt;               /* s */
  double gx, gy;           /* m/s^2 */
  double fric, damp;       /* uniform material: friction coefficient, local damping */
  double kn, ks;           /* uniform linear ball stiffnesses, N/m */
  double shear, poiss;     /* uniform Hertz shear modulus (Pa) and Poisson ratio */
  uint32_t model;          /* uniform VBOX_MODEL_* */
  uint32_t uniformFields;  /* VBOX_UNIFORM_* bits; the engine's own config sets none */
} vbox_kernel_config;

/* A one-sided wall segment P1 -> P2 (PHYSICS §3.2); ex, ey, len are derived from the nodes. */
typedef struct vbox_wall_segment {
  double x1, y1, x2, y2;   /* m */
  double ex, ey, len;      /* unit direction P1->P2 and length */
  double vx, vy;           /* m/s */
  double kn, ks, fric;     /* N/m, N/m, - */
  int32_t partner1;        /* index of another wall sharing node P1, or -1 */
  int32_t partner2;        /* index of another wall sharing node P2, or -1 */
} vbox_wall_segment;

/* A bond is two records with the same index (docs/performance.md "Bond hot/cold split") and a
 * third it shares: vbox_bond, what the step reads and writes for every intact bond (32 bytes,
 * streamed in pair order), vbox_bond_cold, what the step never reads, and its parameters
 * vbox_bond_params, which depend only on the two radii and the bond material, so that a scene
 * has few distinct ones (docs/performance.md "Bond parameters shared"). */
typedef struct vbox_bond {
  uint32_t broken;         /* 0 intact, 1 broken */
  uint32_t params;         /* index of its vbox_bond_params (vbox_kernel_view.bondParams) */
  double fn, fs, m;        /* elastic bond force (compression positive), shear force, moment */
} vbox_bond;

/* The kind, strengths and springs of a bond. A bond is one kind, so the contact bond's strengths
 * share their slots with the elastic bond's limits: both are the bond's tensile and shear
 * strengths as forces. Bonds with bit-identical parameters share one record. */
typedef struct vbox_bond_params {
  uint32_t kind;           /* VBOX_BOND_* */
  uint32_t reserved;       /* 0 */
  union {
    double fnc;            /* contact bond: tensile strength N_BOND, N (§7) */
    double fnLimit;        /* elastic bond: sigc A, N */
  };
  union {
    double fsc;            /* contact bond: shear strength S_BOND, N (§7) */
    double fsLimit;        /* elastic bond: tauc A, N */
  };
  double bendArm;          /* A rbar / I, 1/m: moment to equivalent normal force */
  double knA, ksA, knI;    /* elastic bond springs: N/m, N/m, N m/rad (§8.2) */
  double cn, cs, cb;       /* compliances 1/knA, 1/ksA, 1/knI (0 for a zero spring), for energy */
} vbox_bond_params;

/* The rest of bond k: its particles a < b (indices into the store at the current ordering)
 * and the section and strengths an elastic bond was made from. */
typedef struct vbox_bond_cold {
  uint32_t a, b;
  double area, inertia;    /* cross-section A (m^2) and I (m^4) */
  double rbar;             /* bond radius, m */
  double sigc, tauc;       /* tensile and shear strength, Pa */
} vbox_bond_cold;

/* Body B's side of a pair entry: the force on the row's partner j and the moment added to it
 * (A's side is summed in the force kernel). The incoming gather adds a record with one 4-double
 * vector load (IntegrateKernel.cpp), whose fourth lane is the next record's fx: so the array
 * holds one record more than the pairs (zero), and every record stays 24 bytes. */
typedef struct vbox_pair_force {
  double fx, fy, mb;
} vbox_pair_force;

/* The incoming gather's particle order (IntegrateKernel.cpp, VerletList::finishLists): the
 * particles are cut into blocks of VBOX_GATHER_BLOCK (block b holds [b B, min(n, (b + 1) B)))
 * and each block's particles are sorted stably by their count of incoming entries, so that
 * the gather runs loops of one fixed trip count. Bucket c < VBOX_GATHER_BUCKETS - 1 holds the
 * particles with c entries, the last one those with more. */
enum { VBOX_GATHER_BLOCK = 256, VBOX_GATHER_BUCKETS = 8 };

/* The rows per slice of the sliced pair list (vbox_kernel_view.sliceStart): two vectors of
 * 8 doubles per column, whose latency chains overlap (docs/performance.md, "The pair list
 * sliced by rows: a measured study"). */
enum { VBOX_SLICE_LANES = 16 };

/* Raw views of the engine state for one cycle. Arrays indexed by particle have n entries,
 * pair arrays have pairOffset[n] entries, wall-contact arrays wallOffset[n] entries. */
typedef struct vbox_kernel_view {
  uint64_t n;
  double *x, *y, *vx, *vy, *spin;
  double *fx, *fy, *moment;               /* phase 1: own-side contact sum; phase 2: total force */
  const double *radius, *mass, *inertia;
  const double *fric, *damp, *kn, *ks, *shear, *poiss;
  const uint8_t *model, *fixFlags;
  const double *x0, *y0;                  /* positions at the last neighbour-list build */

  /* Half neighbour list in CSR: row i holds partners j > i in ascending order. */
  const uint32_t *pairOffset, *pairJ;
  double *pairFs;                          /* shear-force history, N */
  const int32_t *pairBond;                 /* bond index or -1 */
  vbox_pair_force *pairB;                  /* body B's side of each pair entry, and one more */
  const uint32_t *inOffset, *inPair;       /* per particle j: the pair entries with pairJ == j */

  vbox_bond *bonds;
  uint64_t nBonds;

  const vbox_wall_segment *walls;
  uint32_t nWalls;
  uint32_t reserved;
  const uint32_t *wallOffset, *wallIndex;  /* CSR per particle: candidate walls */
  double *wallFs;                          /* shear history per ball-wall entry */
  double *wallFx, *wallFy, *wallM;         /* force and moment on the ball */

  double *chunkLedger;                     /* VBOX_LEDGER_SLOTS per chunk index */
  int64_t *chunkStatus;                    /* 2 per chunk index: guard code, particle index */

  /* Owner of every pair entry, so the force kernel runs one flat loop over a chunk's pairs: */
  const uint32_t *pairI;                   /* the row i (body A) of pair entry k */

  /* The gather order: block b's bucket c is inByCount[inCountStart[b (BUCKETS + 1) + c]]
   * up to inCountStart[b (BUCKETS + 1) + c + 1] (particle indices, ascending in a bucket). */
  const uint32_t *inByCount, *inCountStart;

  /* The world's own feature word (its config's), for a specialised kernel, whose bound word
   * sets every bit its phase may use: the force kernel takes from it what the scene could not
   * say before the run (that the material is uniform). */
  uint32_t worldFeatures;

  /* Block b's incoming entries (inPair[inOffset[b B], inOffset[min(n, (b + 1) B)])) in the
   * gather order: particle after particle as inByCount lists them, each one's in pair order. */
  const uint32_t *inPairByCount;

  /* The bonds' shared parameters: bond k's are bondParams[bonds[k].params]. */
  const vbox_bond_params *bondParams;
  /* 1 when every bond has its own, bond k's at bondParams[k] (BondTable::paramsByBond). */
  uint32_t bondParamsByBond;

  /* Owner of every ball-wall entry, so the force kernel's wall loop visits only a chunk's
   * entries, not its particles: */
  const uint32_t *wallI;                   /* the particle of wall entry e */

  /* The pair list sliced by rows (runtime/neighbour/PairSlices.h), non-null when the world
   * runs the sliced pass (a uniform Hertz material with intact elastic bonds and no contact
   * bond): then pairFs and pairB are indexed by slot, not by pair entry, and inPair and
   * inPairByCount hold slots. The chunk starting at granule g (begin / cfg->chunkSize) has
   * slices granuleSlice[g] up to granuleSlice[(end + chunkSize - 1) / chunkSize]; slice s holds
   * rows sliceRows[s C .. s C + C) (C = VBOX_SLICE_LANES; lanes past sliceRealRows[s] repeat
   * the first row with length 0) and slots sliceStart[s] .. sliceStart[s + 1]: slot
   * sliceStart[s] + c C + l is lane l's pair c (its row's c-th entry) for c < sliceRowLen[s C
   * + l], padding otherwise (slotJ = the lane's row). */
  const uint32_t *granuleSlice, *sliceStart, *sliceRows, *sliceRowLen, *sliceRealRows;
  const uint32_t *slotJ;
  /* The intact elastic bond of each slot, in slot order: 1 and its forces, the index of its
   * parameters in bondParams; 0, zeros and 0 where the slot has none. */
  uint64_t *slotBondIntact;
  double *slotBondFn, *slotBondFs, *slotBondM;
  const uint32_t *slotBondParams;

  /* The number of records in bondParams. */
  uint32_t bondParamCount;
} vbox_kernel_view;

typedef void (*vbox_chunk_kernel)(const vbox_kernel_config *cfg, vbox_kernel_view *view,
                                  uint64_t begin, uint64_t end);

/* Phase 1: forces of the pair rows and wall entries of particles [begin, end), and their
 * own-side sums (row as body A, then walls) into fx, fy, moment. */
void vbox_kernel_contact_forces(const vbox_kernel_config *cfg, vbox_kernel_view *view,
                                uint64_t begin, uint64_t end);
/* Phase 2: add the incoming pairs in pair order, body force, damping, leapfrog. */
void vbox_kernel_integrate(const vbox_kernel_config *cfg, vbox_kernel_view *view,
                           uint64_t begin, uint64_t end);

#ifdef __cplusplus
}
namespace vbox {
using KernelConfig = ::vbox_kernel_config;
using KernelView = ::vbox_kernel_view;
using WallSegment = ::vbox_wall_segment;
using BondState = ::vbox_bond;
using BondCold = ::vbox_bond_cold;
using BondParams = ::vbox_bond_params;
using PairForce = ::vbox_pair_force;
} // namespace vbox
#endif

#endif
