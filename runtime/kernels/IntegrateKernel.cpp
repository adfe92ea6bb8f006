// Phase 2 of a step: per particle, add the incoming pairs (body B) to the own-side sum of phase
// 1 in a fixed order (no atomics, identical for any thread count), add gravity, apply
// local damping and the leapfrog update of PHYSICS.md §2.1 steps 3-5, §2.3, §6.
// Same kernel rules as ContactForceKernel.cpp.
#include "contact/LocalDamping.h"
#include "vbox_kernel.h"

#include <math.h>

namespace {

using namespace vbox;

// x - x == 0 fails exactly for NaN and Inf; one test covers position and velocity (a
// non-finite velocity makes the position non-finite). Bitwise &, so no branch in the update.
inline bool allFinite(double x, double y, double w) {
  return (x - x == 0.0) & (y - y == 0.0) & (w - w == 0.0);
}

// The incoming pairs (body B) onto particle j's own-side sum, in pair order: its `count`
// entries, from `entries`.
struct IncomingForces {
  const uint32_t *__restrict inOffset, *__restrict inPair;
  const double *__restrict pairFx, *__restrict pairFy, *__restrict pairMb;
  double *__restrict fx, *__restrict fy, *__restrict moment;

  // With a constant count (addFixed) the loop unrolls completely in both compilers. The
  // pragma is needed for clang: the kernel bitcode is compiled with -fno-unroll-loops
  // (codegen/EmbedBitcode.cmake), which marks every loop without one "unroll.disable", so
  // vboxc's O3 kept each bucket's fixed-count loop as a loop (g++ -O3 peels it).
  inline void add(uint64_t j, const uint32_t *__restrict entries, uint32_t count) const {
    double gx = fx[j], gy = fy[j], gm = moment[j];
#pragma GCC unroll 8
    for (uint32_t c = 0; c < count; ++c) {
      uint32_t k = entries[c];
      gx += pairFx[k];
      gy += pairFy[k];
      gm += pairMb[k];
    }
    fx[j] = gx;
    fy[j] = gy;
    moment[j] = gm;
  }
  inline uint32_t count(uint64_t j) const { return inOffset[j + 1] - inOffset[j]; }
  // All of particle j's entries, from the transpose.
  inline void addAll(uint64_t j) const { add(j, inPair + inOffset[j], count(j)); }

  // The particles order[t0, t1), which have Count entries each, taking them one after the
  // other from `entries` (the block's entries in gather order): a loop of a fixed trip count,
  // so the per-particle loop exit (0-6 entries, a mispredicted branch per particle in index
  // order) is gone, and a stream of entries instead of a lookup of each particle's row; the
  // same additions in the same order. Returns the entries after them.
  template <uint32_t Count>
  inline const uint32_t *addFixed(const uint32_t *__restrict order, uint32_t t0, uint32_t t1,
                                  const uint32_t *entries) const {
    for (uint32_t t = t0; t < t1; ++t, entries += Count)
      add(order[t], entries, Count);
    return entries;
  }
};

// One whole gather block bucket by bucket (the bucket of no entries has nothing to add, the
// last one any count): `start` holds its buckets' starts in `order`, `entries` its entries.
// Not inlined: inside the entry clang's specialised kernel had one pointer too many for the
// registers and reloaded it from the stack per particle (docs/performance.md).
__attribute__((noinline)) void gatherBlock(const IncomingForces &in,
                                           const uint32_t *__restrict order,
                                           const uint32_t *__restrict start,
                                           const uint32_t *__restrict entries) {
  static_assert(VBOX_GATHER_BUCKETS == 8, "one addFixed per bucket below");
  entries = in.addFixed<1>(order, start[1], start[2], entries);
  entries = in.addFixed<2>(order, start[2], start[3], entries);
  entries = in.addFixed<3>(order, start[3], start[4], entries);
  entries = in.addFixed<4>(order, start[4], start[5], entries);
  entries = in.addFixed<5>(order, start[5], start[6], entries);
  entries = in.addFixed<6>(order, start[6], start[7], entries);
  for (uint32_t t = start[7]; t < start[8]; ++t) {
    uint32_t j = order[t], c = in.count(j);
    in.add(j, entries, c);
    entries += c;
  }
}

// The gather of particles [begin, end): whole gather blocks by gatherBlock, the parts of
// blocks at the ends of the range particle by particle.
inline void gatherIncoming(const KernelView *v, uint64_t begin, uint64_t end) {
  const IncomingForces in{v->inOffset, v->inPair, v->pairFx, v->pairFy, v->pairMb,
                          v->fx,       v->fy,     v->moment};
  for (uint64_t b = begin / VBOX_GATHER_BLOCK; b * VBOX_GATHER_BLOCK < end; ++b) {
    uint64_t bBegin = b * VBOX_GATHER_BLOCK;
    uint64_t bEnd = bBegin + VBOX_GATHER_BLOCK < v->n ? bBegin + VBOX_GATHER_BLOCK : v->n;
    if (bBegin < begin || bEnd > end) {
      uint64_t lo = bBegin < begin ? begin : bBegin, hi = bEnd > end ? end : bEnd;
      for (uint64_t j = lo; j < hi; ++j)
        in.addAll(j);
      continue;
    }
    gatherBlock(in, v->inByCount, v->inCountStart + b * (VBOX_GATHER_BUCKETS + 1),
                v->inPairByCount + v->inOffset[bBegin]);
  }
}

// The update runs over blocks of kBlock particles in two loops: an element-wise one (no
// sums carried from particle to particle, so g++ and clang vectorise it), which keeps each
// particle's ledger terms, and one that adds them to kLanes lane sums: particle begin + t
// adds to lane t % kLanes, and the lanes are added in lane order at the end. The summation
// order is written here, not left to a vectoriser (which may not reorder FP sums without
// fast-math), so the reference path and the clang bitcode give the same bits.
constexpr uint64_t kLanes = 8;
constexpr uint64_t kBlock = 256;

// The fix flags of the particles of one block, widened, and their ledger terms.
struct BlockTerms {
  uint64_t fixFlags[kBlock];
  double prescribed[kBlock], kinetic[kBlock], damping[kBlock], gravity[kBlock];
  double disp2[kBlock];
};

// Advance one degree of freedom: damping from the total force F and v^{n-1/2}, then
// v^{n+1/2} = v + (F + F_d) dt/M for a free DOF (dtOverM = dt/M); a fixed DOF keeps its
// velocity and the prescribed motion does the work -F v dt. Selects instead of a branch, so
// the loop vectorises: a zero term leaves the sum it is added to exactly as it is, and a
// fixed DOF's kinetic term 1/2 I v v is the free formula with v^{n+1/2} = v.
// fixBit is the DOF's VBOX_FIX_* bit of the particle's flags (non-zero: fixed).
// Returns v^{n+1/2}; the DOF's ledger terms go to prescribed, kinetic and dampingWork.
inline double advance(const KernelConfig *cfg, uint64_t fixBit, double alpha, double force,
                      double velocity, double inertia, double dtOverM, double &prescribed,
                      double &kinetic, double &dampingWork) {
  bool fixed = fixBit != 0;
  double damping = 0.0;
  if (cfg->features & VBOX_FEAT_DAMPING)
    damping = localDampingForce(alpha, force, velocity);
  double next = fixed ? velocity : velocity + (force + damping) * dtOverM;
  prescribed = fixed ? -(force * velocity * cfg->dt) : 0.0;
  dampingWork = fixed ? 0.0 : -(damping * 0.5 * (velocity + next) * cfg->dt);
  kinetic = 0.5 * inertia * velocity * next;
  return next;
}

// Gravity, damping and the leapfrog update of the particles [b, b + count); their ledger
// terms go to t[0, count). The arrays are restrict-qualified: the view's arrays never
// overlap, and without the promise a vectoriser needs a run-time check per pair of arrays.
// The config comes by value: loads from it then cannot alias the stores.
// Returns non-zero when a particle's new position or spin is not finite.
inline unsigned updateBlock(const KernelConfig config, uint64_t b, uint64_t count,
                            double *__restrict px, double *__restrict py,
                            double *__restrict pvx, double *__restrict pvy,
                            double *__restrict pspin, double *__restrict pfx,
                            double *__restrict pfy, const double *__restrict pmoment,
                            const double *__restrict pmass, const double *__restrict pinertia,
                            const double *__restrict pdamp, const uint8_t *__restrict pfix,
                            const double *__restrict px0, const double *__restrict py0,
                            BlockTerms &__restrict t) {
  const KernelConfig *cfg = &config;
  // The flags widened to 64 bits first: a byte in the loop below would make g++ pick 32
  // particles per vector iteration (one byte vector), which spills.
  // Without FIXITIES every DOF is free whatever was stored, and the flags are neither widened
  // nor read: a compiler that knows the config then drops the fixed-DOF selects and the
  // widening loop (the specialised kernel saw through neither the stored zeros nor a mask
  // on them, and kept the loop's stores, which nothing read); g++'s generic kernel tests the
  // feature once per block.
  const bool hasFixities = (cfg->features & VBOX_FEAT_FIXITIES) != 0;
  if (hasFixities)
    for (uint64_t k = 0; k < count; ++k)
      t.fixFlags[k] = pfix[b + k];
  unsigned notFinite = 0u;
  for (uint64_t k = 0; k < count; ++k) {
    uint64_t i = b + k;
    double fx = pfx[i], fy = pfy[i], m = pmoment[i];
    double mass = pmass[i];
    double gravity = 0.0;
    if (cfg->features & VBOX_FEAT_GRAVITY) {
      fx += mass * cfg->gx;
      fy += mass * cfg->gy;
      gravity = -(mass * (cfg->gx * px[i] + cfg->gy * py[i]));
    }
    pfx[i] = fx;
    pfy[i] = fy;

    uint64_t fix = hasFixities ? t.fixFlags[k] : uint64_t{0};
    // An unconditional load (the array has n entries) and a select: g++ does not vectorise
    // a load under a condition here.
    double dampI = pdamp[i];
    double alpha = (cfg->features & VBOX_FEAT_UNIFORM_MATERIAL) ||
                           (cfg->uniformFields & VBOX_UNIFORM_DAMP)
                       ? cfg->damp
                       : dampI;
    double inertia = pinertia[i];
    double dtOverMass = cfg->dt / mass, dtOverInertia = cfg->dt / inertia;
    double presX, kinX, dampX, presY, kinY, dampY, presW, kinW, dampW;
    double vx = advance(cfg, fix & VBOX_FIX_X, alpha, fx, pvx[i], mass, dtOverMass, presX,
                        kinX, dampX);
    double vy = advance(cfg, fix & VBOX_FIX_Y, alpha, fy, pvy[i], mass, dtOverMass, presY,
                        kinY, dampY);
    double w = advance(cfg, fix & VBOX_FIX_SPIN, alpha, m, pspin[i], inertia, dtOverInertia,
                       presW, kinW, dampW);
    double x = px[i] + vx * cfg->dt;
    double y = py[i] + vy * cfg->dt;
    pvx[i] = vx;
    pvy[i] = vy;
    pspin[i] = w;
    px[i] = x;
    py[i] = y;
    double ddx = x - px0[i], ddy = y - py0[i];
    t.disp2[k] = ddx * ddx + ddy * ddy;
    t.prescribed[k] = (presX + presY) + presW;
    t.kinetic[k] = (kinX + kinY) + kinW;
    t.damping[k] = (dampX + dampY) + dampW;
    t.gravity[k] = gravity;
    notFinite |= !allFinite(x, y, w);
  }
  return notFinite;
}

// This chunk's ledger sums and largest squared displacement, per lane.
struct LaneSums {
  double prescribed[kLanes], kinetic[kLanes], damping[kLanes], gravity[kLanes];
  double maxDisp2[kLanes];
};

// Adds the block's terms to the lanes: term k to lane k % kLanes (kBlock is a multiple of
// kLanes, so that is the particle's lane in the chunk). The terms past count are first set to
// -0.0, which leaves every sum and maximum as it is, so the loop takes whole groups of kLanes
// and vectorises. The lane loop is unrolled by its pragma (the kernel bitcode forbids
// unrolling elsewhere, see IncomingForces): where a vector holds fewer than kLanes doubles
// (256-bit targets) clang kept it as a loop, with the lanes on the stack, a load, add and
// store per group of kLanes; unrolled, they stay in registers.
inline void addToLanes(const KernelConfig *cfg, BlockTerms &t, uint64_t count, LaneSums &s) {
  for (uint64_t k = count; k % kLanes != 0; ++k)
    t.prescribed[k] = t.kinetic[k] = t.damping[k] = t.gravity[k] = t.disp2[k] = -0.0;
  for (uint64_t k = 0; k < count; k += kLanes)
#pragma GCC unroll 8
    for (uint64_t l = 0; l < kLanes; ++l) {
      if (cfg->features & VBOX_FEAT_LEDGER) {
        s.prescribed[l] += t.prescribed[k + l];
        s.kinetic[l] += t.kinetic[k + l];
        s.damping[l] += t.damping[k + l];
        s.gravity[l] += t.gravity[k + l];
      }
      s.maxDisp2[l] = t.disp2[k + l] > s.maxDisp2[l] ? t.disp2[k + l] : s.maxDisp2[l];
    }
}

// The sum of the lanes in lane order.
inline double laneTotal(const double (&lanes)[kLanes]) {
  double total = lanes[0];
  for (uint64_t l = 1; l < kLanes; ++l)
    total += lanes[l];
  return total;
}

} // namespace

// Local copies of the config and the view, as in ContactForceKernel.cpp.
extern "C" void vbox_kernel_integrate(const vbox_kernel_config *config, vbox_kernel_view *view,
                                      uint64_t begin, uint64_t end) {
  const KernelConfig local = *config;
  KernelView localView = *view;
  const KernelConfig *cfg = &local;
  KernelView *v = &localView;
  uint64_t chunk = begin / cfg->chunkSize;
  double *ledger = v->chunkLedger + chunk * VBOX_LEDGER_SLOTS;
  gatherIncoming(v, begin, end);

  LaneSums s;
  for (uint64_t l = 0; l < kLanes; ++l) {
    s.prescribed[l] = s.kinetic[l] = s.damping[l] = s.gravity[l] = 0.0;
    s.maxDisp2[l] = ledger[VBOX_LEDGER_MAX_DISP2];
  }
  unsigned notFinite = 0u;
  BlockTerms terms;
  for (uint64_t b = begin; b < end; b += kBlock) {
    uint64_t count = end - b < kBlock ? end - b : kBlock;
    notFinite |= updateBlock(*cfg, b, count, v->x, v->y, v->vx, v->vy, v->spin, v->fx, v->fy,
                             v->moment, v->mass, v->inertia, v->damp, v->fixFlags, v->x0,
                             v->y0, terms);
    addToLanes(cfg, terms, count, s);
  }

  double maxDisp2 = s.maxDisp2[0];
  for (uint64_t l = 1; l < kLanes; ++l)
    maxDisp2 = s.maxDisp2[l] > maxDisp2 ? s.maxDisp2[l] : maxDisp2;
  // The guard names the lowest such particle: found again only when one exists.
  if (notFinite) {
    int64_t *status = v->chunkStatus + 2 * chunk;
    for (uint64_t p = begin; p < end && status[0] == VBOX_GUARD_OK; ++p)
      if (!allFinite(v->x[p], v->y[p], v->spin[p])) {
        status[0] = VBOX_GUARD_NOT_FINITE;
        status[1] = (int64_t)p;
      }
  }
  ledger[VBOX_LEDGER_MAX_DISP2] = maxDisp2;
  ledger[VBOX_LEDGER_PRESCRIBED] += laneTotal(s.prescribed);
  ledger[VBOX_LEDGER_KINETIC] += laneTotal(s.kinetic);
  ledger[VBOX_LEDGER_DAMPING] += laneTotal(s.damping);
  ledger[VBOX_LEDGER_GRAVITY] += laneTotal(s.gravity);
}
