// The layout study's force passes (LayoutKernels.h): one per-pair law (the formulas and
// operation order of runtime/kernels/ContactForceKernel.cpp's pairBlock for a uniform Hertz
// material), driven by (a) the engine's CSR block + scalar pass and (b) slices of rows.
// Kernel rules (TEAM.md): no STL, no exceptions, no I/O; plain loops the compilers vectorise.
#include "LayoutKernels.h"

#include "contact/ElasticBond.h"
#include "contact/HertzMindlin.h"
#include "contact/ShearSpring.h"
#include "kernels/BranchFree.h"
#include "stability/ContactDepthLimits.h"

#include <math.h>

#define LAYOUT_CAT2(a, b) a##_##b
#define LAYOUT_CAT(a, b) LAYOUT_CAT2(a, b)
#define LAYOUT_FN(name) LAYOUT_CAT(name, LAYOUT_COMPILER)

namespace {

using namespace vbox;

// The per-call constants of a uniform Hertz material (uniformHertz's ball-ball coefficients).
struct Coeffs {
  double dt, mu, hn, hs;
};

inline Coeffs coeffsOf(const KernelConfig *cfg) {
  HertzCoefficients h =
      hertzCoefficients(0.5 * (cfg->shear + cfg->shear), 0.5 * (cfg->poiss + cfg->poiss));
  double mu = cfg->fric < cfg->fric ? cfg->fric : cfg->fric; // smaller(fric_A, fric_B)
  return {cfg->dt, mu, h.normal, h.shear};
}

// One side of a pair: what the law reads of a particle.
struct Body {
  double x, y, vx, vy, spin, r;
};

inline Body bodyOf(const double *x, const double *y, const double *vx, const double *vy,
                   const double *spin, const double *r, uint32_t i) {
  return {x[i], y[i], vx[i], vy[i], spin[i], r[i]};
}

// Pair A-B's frame, increments and contact law (no bond), branch-free: pairBlock's operations
// in its order, so the same bits.
struct PairLaw {
  double nx, ny, dU, dUs, dTheta, leverA, leverB, fn, fs, strain, slip;
  bool apart, runaway, opened;
};

inline PairLaw pairLaw(const Coeffs &c, const Body &a, const Body &b, double fsOld) {
  PairLaw L;
  double dx = b.x - a.x, dy = b.y - a.y;
  double d2 = dx * dx + dy * dy;
  double d = sqrt(d2), rSum = a.r + b.r;
  double inv = 1.0 / (d * rSum);
  double invD = rSum * inv;
  L.nx = dx * invD;
  L.ny = dy * invD;
  double U = rSum - d;
  L.leverA = a.r - 0.5 * U;
  L.leverB = b.r - 0.5 * U;
  double dvx = b.vx - a.vx, dvy = b.vy - a.vy;
  double vn = dvx * L.nx + dvy * L.ny;
  L.dU = -vn * c.dt;
  L.dUs = (dvx * -L.ny + dvy * L.nx - (a.spin * L.leverA + b.spin * L.leverB)) * c.dt;
  ContactStiffness h =
      hertzMindlin(HertzCoefficients{c.hn, c.hs}, hertzRadiusBallBall(a.r, b.r, d * inv), U);
  double fsTrial = shearIncrement(fsOld, h.ks, L.dUs);
  double fsSlid = coulombLimit(fsTrial, c.mu * h.fn);
  double strainTouching = 0.4 * h.fn * U;
  double workTouching = shearWork(fsOld, fsSlid, L.dUs);
  double slipOpened = shearWork(fsOld, 0.0, L.dUs); // releasedShearEnergy of a Hertz spring
  slipOpened = fsOld != 0.0 ? slipOpened : 0.0;
  bool contact = U > 0.0;
  L.fn = contact ? h.fn : 0.0;
  L.fs = contact ? fsSlid : 0.0;
  L.strain = contact ? strainTouching : 0.0;
  L.slip = contact ? workTouching : slipOpened;
  L.apart = d2 >= rSum * rSum;
  L.dTheta = (b.spin - a.spin) * c.dt;
  double rMin = a.r < b.r ? a.r : b.r;
  bool deep = U > kDeepOverlapRatio * rMin, fast = L.dU > kFastClosingRatio * rMin;
  L.runaway = deep & fast;
  L.opened = L.apart && fsOld != 0.0;
  return L;
}

// The energy an unbonded pair's spring releases when it opened (openedPairRelease): the frame
// at d = R_A + R_B.
inline double openedRelease(const Coeffs &c, const Body &a, const Body &b, double fsOld) {
  double dx = b.x - a.x, dy = b.y - a.y;
  double inv = 1.0 / (a.r + b.r);
  double sx = -dy * inv, sy = dx * inv;
  double dvx = b.vx - a.vx, dvy = b.vy - a.vy;
  double dUs = (dvx * sx + dvy * sy - (a.spin * a.r + b.spin * b.r)) * c.dt;
  return shearWork(fsOld, 0.0, dUs);
}

inline void flag(layout_sums &s, uint32_t particle) {
  if (s.flagged < 0 || (int64_t)particle < s.flagged)
    s.flagged = particle;
}

// ---- (a) the CSR half list: a 16-pair block, then a scalar pass with the row sums ----------

constexpr uint32_t kBlock = 16;

struct CsrBlock {
  double nx[kBlock], ny[kBlock], dU[kBlock], dUs[kBlock], dTheta[kBlock];
  double leverA[kBlock], leverB[kBlock], fn[kBlock], fs[kBlock], strain[kBlock], slip[kBlock];
  uint64_t apart[kBlock], runaway[kBlock], opened[kBlock];
};

// An unbonded pair's outputs, filled by the block where no pair has a bond (UnbondedOutputs).
struct CsrOutputs {
  double fs[kBlock], fx[kBlock], fy[kBlock], mb[kBlock], ma[kBlock];
  double addStrain[kBlock], addSlip[kBlock];
};

template <bool kBonds>
__attribute__((always_inline)) inline void csrBlock(const Coeffs &c, const KernelView *v,
                                                    const uint32_t *pi, const uint32_t *pj,
                                                    const double *pfs, CsrBlock &p,
                                                    CsrOutputs &out) {
#if defined(__clang__)
#pragma clang loop interleave_count(2)
#endif
  for (uint32_t t = 0; t < kBlock; ++t) {
    Body a = bodyOf(v->x, v->y, v->vx, v->vy, v->spin, v->radius, pi[t]);
    Body b = bodyOf(v->x, v->y, v->vx, v->vy, v->spin, v->radius, pj[t]);
    PairLaw L = pairLaw(c, a, b, pfs[t]);
    if (kBonds) {
      p.nx[t] = L.nx;
      p.ny[t] = L.ny;
      p.dU[t] = L.dU;
      p.dUs[t] = L.dUs;
      p.dTheta[t] = L.dTheta;
      p.leverA[t] = L.leverA;
      p.leverB[t] = L.leverB;
      p.fn[t] = L.fn;
      p.fs[t] = L.fs;
      p.strain[t] = L.strain;
      p.slip[t] = L.slip;
    } else {
      double fx = L.fn * L.nx + L.fs * -L.ny, fy = L.fn * L.ny + L.fs * L.nx;
      double bondMoment = 0.0;
      double mb = -L.leverB * L.fs + bondMoment, ma = -L.leverA * L.fs - bondMoment;
      out.fs[t] = L.apart ? 0.0 : L.fs;
      out.fx[t] = L.apart ? 0.0 : fx;
      out.fy[t] = L.apart ? 0.0 : fy;
      out.mb[t] = L.apart ? 0.0 : mb;
      out.ma[t] = L.apart ? 0.0 : ma;
      out.addStrain[t] = L.apart ? -0.0 : L.strain;
      out.addSlip[t] = L.apart ? -0.0 : L.slip;
    }
    p.apart[t] = L.apart;
    p.runaway[t] = L.runaway;
    p.opened[t] = L.opened;
  }
}

struct OwnSide {
  double fx, fy, m;
};

inline void storeB(KernelView *v, uint32_t k, double fx, double fy, double mb) {
  v->pairB[k].fx = fx;
  v->pairB[k].fy = fy;
  v->pairB[k].mb = mb;
}

inline Body bodyOf(const KernelView *v, uint32_t i) {
  return bodyOf(v->x, v->y, v->vx, v->vy, v->spin, v->radius, i);
}

// pairForceWithBonds for an elastic bond or none (the kind test kept, as the engine has it).
__attribute__((always_inline)) inline OwnSide csrBondedPair(const Coeffs &c, KernelView *v,
                                                            uint32_t i, uint32_t k,
                                                            const CsrBlock &p, uint32_t t,
                                                            vbox_bond *bond, layout_sums &s) {
  const vbox_bond_params *law =
      bond ? v->bondParams + (v->bondParamsByBond ? (uint64_t)(bond - v->bonds) : bond->params)
           : 0;
  if (bond) {
    __builtin_prefetch((const void *)(bond + 16));
    if (v->bondParamsByBond) {
      __builtin_prefetch((const void *)(law + 8));
      __builtin_prefetch((const char *)(law + 8) + 64);
    }
  }
  if (!bond && p.apart[t]) {
    if (p.opened[t])
      s.slip += openedRelease(c, bodyOf(v, i), bodyOf(v, v->pairJ[k]), v->pairFs[k]);
    v->pairFs[k] = 0.0;
    storeB(v, k, 0.0, 0.0, 0.0);
    return {0.0, 0.0, 0.0};
  }
  double nx = p.nx[t], ny = p.ny[t];
  if (p.runaway[t])
    flag(s, i);
  double fn = p.fn[t], fs = p.fs[t];
  v->pairFs[k] = fs;
  double bondMoment = 0.0;
  if (bond && law->kind == VBOX_BOND_ELASTIC) {
    const vbox_bond before = *bond;
    if (elasticBondStep(bond, law, p.dU[t], p.dUs[t], p.dTheta[t])) {
      s.bondsBroken += 1.0;
      s.bondBreak += elasticBondStrain(&before, law);
    } else {
      fn += bond->fn;
      fs += bond->fs;
      bondMoment = bond->m;
      s.bondStrain += elasticBondStrain(bond, law);
    }
  }
  s.contactStrain += p.strain[t];
  s.slip += p.slip[t];
  double fx = fn * nx + fs * -ny, fy = fn * ny + fs * nx;
  storeB(v, k, fx, fy, -p.leverB[t] * fs + bondMoment);
  return {fx, fy, -p.leverA[t] * fs - bondMoment};
}

template <bool kBonds>
__attribute__((always_inline)) inline void csrRows(const KernelConfig *config,
                                                   KernelView *view, uint64_t begin,
                                                   uint64_t end, layout_sums *out) {
  const Coeffs c = coeffsOf(config);
  KernelView local = *view;
  KernelView *v = &local;
  for (uint64_t i = begin; i < end; ++i)
    if (v->pairOffset[i] == v->pairOffset[i + 1]) {
      v->fx[i] = 0.0;
      v->fy[i] = 0.0;
      v->moment[i] = 0.0;
    }
  layout_sums s = {0.0, 0.0, 0.0, 0.0, 0.0, -1};
  double fx = 0.0, fy = 0.0, m = 0.0;
  CsrBlock p;
  CsrOutputs outputs;
  uint32_t tailI[kBlock], tailJ[kBlock];
  double tailFs[kBlock];
  const uint32_t kEnd = v->pairOffset[end];
  for (uint32_t k0 = v->pairOffset[begin]; k0 < kEnd; k0 += kBlock) {
    const uint32_t *pi = v->pairI + k0, *pj = v->pairJ + k0;
    const double *pfs = v->pairFs + k0;
    if (kEnd - k0 < kBlock) { // the chunk's last block: its last pair repeated (blockPairs)
      for (uint32_t t = 0; t < kBlock; ++t) {
        uint32_t k = k0 + t < kEnd ? k0 + t : kEnd - 1;
        tailI[t] = v->pairI[k];
        tailJ[t] = v->pairJ[k];
        tailFs[t] = v->pairFs[k];
      }
      pi = tailI;
      pj = tailJ;
      pfs = tailFs;
    }
    csrBlock<kBonds>(c, v, pi, pj, pfs, p, outputs);
    const uint32_t tEnd = kEnd - k0 < kBlock ? kEnd - k0 : kBlock;
    for (uint32_t t = 0; t < tEnd; ++t) {
      uint32_t k = k0 + t, i = v->pairI[k];
      OwnSide own;
      if (kBonds) {
        int32_t b = v->pairBond[k];
        vbox_bond *bond = b >= 0 && !v->bonds[b].broken ? v->bonds + b : 0;
        own = csrBondedPair(c, v, i, k, p, t, bond, s);
      } else {
        if (p.runaway[t] | p.opened[t]) {
          if (p.opened[t])
            s.slip += openedRelease(c, bodyOf(v, i), bodyOf(v, v->pairJ[k]), v->pairFs[k]);
          else if (!p.apart[t])
            flag(s, i);
        }
        v->pairFs[k] = outputs.fs[t];
        storeB(v, k, outputs.fx[t], outputs.fy[t], outputs.mb[t]);
        s.contactStrain += outputs.addStrain[t];
        s.slip += outputs.addSlip[t];
        own = {outputs.fx[t], outputs.fy[t], outputs.ma[t]};
      }
      fx -= own.fx;
      fy -= own.fy;
      m += own.m;
      v->fx[i] = fx;
      v->fy[i] = fy;
      v->moment[i] = m;
      bool rowGoesOn = k + 1 != v->pairOffset[i + 1];
      fx = selectBits(rowGoesOn, fx, 0.0);
      fy = selectBits(rowGoesOn, fy, 0.0);
      m = selectBits(rowGoesOn, m, 0.0);
    }
  }
  *out = s;
}

// ---- (b) slices of kLayoutLanes rows, column by column ------------------------------------

// Slice s: the rows' own fields once, then each column as one vector of C pairs (the law, the
// bond step, the outputs and the lanes' row sums), without a branch; the rare events (an
// opened unbonded contact that still had shear force, a runaway overlap) in a scalar pass of
// the column where any lane has one. The ledger sums are per lane, added up at the end.
template <uint32_t C, bool kBonds, bool kSlotParams, bool kContiguousRows, bool kBondTable,
          bool kRecords>
__attribute__((always_inline)) inline void slicedRows(const KernelConfig *config,
                                                      layout_sliced_view *view,
                                                      uint32_t sBegin, uint32_t sEnd,
                                                      layout_sums *out) {
  const Coeffs c = coeffsOf(config);
  layout_sliced_view local = *view;
  layout_sliced_view *v = &local;
  double laneStrain[C], laneSlip[C], laneBondStrain[C], laneBreak[C], laneBroken[C];
  for (uint32_t l = 0; l < C; ++l) {
    laneStrain[l] = 0.0;
    laneSlip[l] = 0.0;
    laneBondStrain[l] = 0.0;
    laneBreak[l] = 0.0;
    laneBroken[l] = 0.0;
  }
  layout_sums s = {0.0, 0.0, 0.0, 0.0, 0.0, -1};
  for (uint32_t sl = sBegin; sl < sEnd; ++sl) {
    const uint32_t *rows = v->sliceRows + (uint64_t)sl * C;
    const uint32_t *len = v->rowLen + (uint64_t)sl * C;
    double ax[C], ay[C], avx[C], avy[C], aspin[C], ar[C];
    double sumFx[C], sumFy[C], sumM[C];
    for (uint32_t l = 0; l < C; ++l) {
      uint32_t i = kContiguousRows ? sl * C + l : rows[l];
      ax[l] = v->x[i];
      ay[l] = v->y[i];
      avx[l] = v->vx[i];
      avy[l] = v->vy[i];
      aspin[l] = v->spin[i];
      ar[l] = v->radius[i];
      sumFx[l] = 0.0;
      sumFy[l] = 0.0;
      sumM[l] = 0.0;
    }
    const uint32_t q0 = v->sliceStart[sl], width = (v->sliceStart[sl + 1] - q0) / C;
    for (uint32_t col = 0; col < width; ++col) {
      const uint32_t qc = q0 + col * C;
      // The column's results go to the stack first and to the slots in a loop of their own:
      // stores through the view's pointers in the loop with the gathers would make the
      // vectorisers prove that they never alias the particle arrays (they cannot).
      // Arrays of their own, not one struct: clang's alias analysis stops following the uses
      // of a stack object after about 100 (capture tracking), and then cannot bound the
      // gathers (docs/performance.md, "The clang-built pair block as fast as g++'s").
      double colFs[C], colFx[C], colFy[C], colMb[C], colBondFn[C], colBondFs[C], colBondM[C];
      double colFsOld[C];
      uint64_t colIntact[C], colOpened[C], colRare[C], colBonded[C];
      int32_t colTableBond[C];
#if defined(__clang__)
#pragma clang loop vectorize(enable) vectorize_width(8)
#endif
      for (uint32_t l = 0; l < C; ++l) {
        const uint32_t q = qc + l, j = v->slotJ[q];
        const bool valid = col < len[l];
        Body a = {ax[l], ay[l], avx[l], avy[l], aspin[l], ar[l]};
        Body b = bodyOf(v->x, v->y, v->vx, v->vy, v->spin, v->radius, j);
        const double fsOld = v->slotFs[q];
        colFsOld[l] = fsOld;
        PairLaw L = pairLaw(c, a, b, fsOld);
        bool bonded = false, keep = false, broke = false;
        double fn = L.fn, fs = L.fs, bondMoment = 0.0;
        if (kBonds) {
          // The bond's record: in slot order (bondFn .. bondIntact), or the table's, found
          // through slotBond (kBondTable: gathered here, scattered back below).
          const int32_t tableBond = kBondTable ? v->slotBond[q] : -1;
          const vbox_bond *record = v->bonds + (tableBond >= 0 ? tableBond : 0);
          colTableBond[l] = tableBond;
          bonded = kBondTable ? (tableBond >= 0) & (record->broken == 0u)
                              : v->bondIntact[q] != 0;
          vbox_bond_params params;
          if (kBondTable) {
            params = v->bondParams[v->bondParamsByBond ? (uint32_t)(tableBond >= 0 ? tableBond : 0)
                                                       : record->params];
          } else if (kSlotParams) { // the fields the step reads, from their slot arrays
            const double *f = v->slotParams;
            const uint64_t n = v->slots;
            params.fnLimit = f[q];
            params.fsLimit = f[n + q];
            params.bendArm = f[2 * n + q];
            params.knA = f[3 * n + q];
            params.ksA = f[4 * n + q];
            params.knI = f[5 * n + q];
            params.cn = f[6 * n + q];
            params.cs = f[7 * n + q];
            params.cb = f[8 * n + q];
          } else {
            params = v->bondParams[v->bondParamIndex[q]];
          }
          const vbox_bond_params *law = &params;
          vbox_bond before = kBondTable
                                 ? vbox_bond{0u, 0u, record->fn, record->fs, record->m}
                                 : vbox_bond{0u, 0u, v->bondFn[q], v->bondFs[q], v->bondM[q]};
          vbox_bond after = before;
          after.fn += law->knA * L.dU;
          after.fs -= law->ksA * L.dUs;
          after.m -= law->knI * L.dTheta;
          bool overLimit = (-after.fn + fabs(after.m) * law->bendArm >= law->fnLimit) |
                           (fabs(after.fs) >= law->fsLimit);
          bool loaded = (after.fn != 0.0) | (after.fs != 0.0) | (after.m != 0.0);
          broke = bonded & overLimit & loaded;
          colBonded[l] = bonded;
          keep = bonded & !broke;
          double strainAfter = elasticBondStrain(&after, law);
          double strainBefore = elasticBondStrain(&before, law);
          colBondFn[l] = keep ? after.fn : (broke ? 0.0 : before.fn);
          colBondFs[l] = keep ? after.fs : (broke ? 0.0 : before.fs);
          colBondM[l] = keep ? after.m : (broke ? 0.0 : before.m);
          colIntact[l] = keep;
          fn = keep ? L.fn + after.fn : L.fn;
          fs = keep ? L.fs + after.fs : L.fs;
          bondMoment = keep ? after.m : 0.0;
          laneBondStrain[l] += keep ? strainAfter : -0.0;
          laneBreak[l] += broke ? strainBefore : -0.0;
          laneBroken[l] += broke ? 1.0 : -0.0;
        }
        const bool unbondedApart = !bonded & L.apart;
        double fx = fn * L.nx + fs * -L.ny, fy = fn * L.ny + fs * L.nx;
        double mb = -L.leverB * fs + bondMoment, ma = -L.leverA * fs - bondMoment;
        fx = unbondedApart ? 0.0 : fx;
        fy = unbondedApart ? 0.0 : fy;
        mb = unbondedApart ? 0.0 : mb;
        ma = unbondedApart ? 0.0 : ma;
        colFs[l] = unbondedApart ? 0.0 : L.fs;
        colFx[l] = fx;
        colFy[l] = fy;
        colMb[l] = mb;
        const bool adds = valid & !unbondedApart;
        laneStrain[l] += adds ? L.strain : -0.0;
        laneSlip[l] += adds ? L.slip : -0.0;
        sumFx[l] = valid ? sumFx[l] - fx : sumFx[l];
        sumFy[l] = valid ? sumFy[l] - fy : sumFy[l];
        sumM[l] = valid ? sumM[l] + ma : sumM[l];
        colOpened[l] = valid & unbondedApart & L.opened;
        colRare[l] = colOpened[l] | (valid & !unbondedApart & L.runaway);
      }
      for (uint32_t l = 0; l < C; ++l) {
        const uint32_t q = qc + l;
        v->slotFs[q] = colFs[l];
        if (kRecords) {
          v->slotRecords[q].fx = colFx[l];
          v->slotRecords[q].fy = colFy[l];
          v->slotRecords[q].mb = colMb[l];
        } else {
          v->slotBx[q] = colFx[l];
          v->slotBy[q] = colFy[l];
          v->slotBm[q] = colMb[l];
        }
        if (kBonds && kBondTable) {
          if (colBonded[l]) { // the slot's intact bond: its record in the table
            vbox_bond *record = v->bonds + colTableBond[l];
            record->fn = colBondFn[l];
            record->fs = colBondFs[l];
            record->m = colBondM[l];
            record->broken = colIntact[l] ? 0u : 1u;
          }
        } else if (kBonds) {
          v->bondFn[q] = colBondFn[l];
          v->bondFs[q] = colBondFs[l];
          v->bondM[q] = colBondM[l];
          v->bondIntact[q] = colIntact[l];
        }
      }
      uint64_t any = 0;
      for (uint32_t l = 0; l < C; ++l)
        any |= colRare[l];
      if (any)
        for (uint32_t l = 0; l < C; ++l) {
          if (!colRare[l])
            continue;
          const uint32_t j = v->slotJ[qc + l];
          if (colOpened[l]) {
            Body a = {ax[l], ay[l], avx[l], avy[l], aspin[l], ar[l]};
            Body b = bodyOf(v->x, v->y, v->vx, v->vy, v->spin, v->radius, j);
            laneSlip[l] += openedRelease(c, a, b, colFsOld[l]);
          } else {
            flag(s, rows[l]);
          }
        }
    }
    if (kContiguousRows) { // padded lanes write their own unused positions
      for (uint32_t l = 0; l < C; ++l) {
        v->fx[sl * C + l] = sumFx[l];
        v->fy[sl * C + l] = sumFy[l];
        v->moment[sl * C + l] = sumM[l];
      }
    } else {
      const uint32_t real = v->sliceRealRows[sl];
      for (uint32_t l = 0; l < real; ++l) {
        v->fx[rows[l]] = sumFx[l];
        v->fy[rows[l]] = sumFy[l];
        v->moment[rows[l]] = sumM[l];
      }
    }
  }
  for (uint32_t l = 0; l < C; ++l) {
    s.contactStrain += laneStrain[l];
    s.slip += laneSlip[l];
    s.bondStrain += laneBondStrain[l];
    s.bondBreak += laneBreak[l];
    s.bondsBroken += laneBroken[l];
  }
  *out = s;
}

template <uint32_t C>
void slicedMode(const KernelConfig *cfg, layout_sliced_view *v, uint32_t sBegin, uint32_t sEnd,
                int mode, layout_sums *out) {
  switch (mode) {
  case LAYOUT_BONDED | LAYOUT_SLOT_PARAMS:
    slicedRows<C, true, true, false, false, false>(cfg, v, sBegin, sEnd, out);
    break;
  case LAYOUT_BONDED | LAYOUT_BOND_TABLE:
    slicedRows<C, true, false, false, true, false>(cfg, v, sBegin, sEnd, out);
    break;
  case LAYOUT_BONDED | LAYOUT_RECORDS:
    slicedRows<C, true, false, false, false, true>(cfg, v, sBegin, sEnd, out);
    break;
  case LAYOUT_RECORDS:
    slicedRows<C, false, false, false, false, true>(cfg, v, sBegin, sEnd, out);
    break;
  case LAYOUT_BONDED | LAYOUT_CONTIGUOUS_ROWS:
    slicedRows<C, true, false, true, false, false>(cfg, v, sBegin, sEnd, out);
    break;
  case LAYOUT_BONDED:
    slicedRows<C, true, false, false, false, false>(cfg, v, sBegin, sEnd, out);
    break;
  case LAYOUT_CONTIGUOUS_ROWS:
    slicedRows<C, false, false, true, false, false>(cfg, v, sBegin, sEnd, out);
    break;
  default:
    slicedRows<C, false, false, false, false, false>(cfg, v, sBegin, sEnd, out);
  }
}

} // namespace

extern "C" void LAYOUT_FN(layout_csr_forces)(const vbox_kernel_config *cfg,
                                             vbox_kernel_view *v, uint64_t begin,
                                             uint64_t end, int bonded, layout_sums *out) {
  if (bonded)
    csrRows<true>(cfg, v, begin, end, out);
  else
    csrRows<false>(cfg, v, begin, end, out);
}

extern "C" void LAYOUT_FN(layout_sliced_forces)(const vbox_kernel_config *cfg,
                                                layout_sliced_view *v, uint32_t sBegin,
                                                uint32_t sEnd, int mode, layout_sums *out) {
  if (v->lanes == 32)
    slicedMode<32>(cfg, v, sBegin, sEnd, mode, out);
  else if (v->lanes == 16)
    slicedMode<16>(cfg, v, sBegin, sEnd, mode, out);
  else
    slicedMode<8>(cfg, v, sBegin, sEnd, mode, out);
}

// The incoming side that integrate adds (its gather, in the engine's order): particle i's
// total is its own side plus the records of its incoming pair entries in pair order.
extern "C" void LAYOUT_FN(layout_gather_records)(uint64_t n, const uint32_t *inOffset,
                                                 const uint32_t *in,
                                                 const vbox_pair_force *records,
                                                 const double *own, double *total) {
  for (uint64_t i = 0; i < n; ++i) {
    double fx = own[3 * i], fy = own[3 * i + 1], m = own[3 * i + 2];
    for (uint32_t e = inOffset[i]; e < inOffset[i + 1]; ++e) {
      const vbox_pair_force &r = records[in[e]];
      fx += r.fx;
      fy += r.fy;
      m += r.mb;
    }
    total[3 * i] = fx;
    total[3 * i + 1] = fy;
    total[3 * i + 2] = m;
  }
}

extern "C" void LAYOUT_FN(layout_gather_slots)(uint64_t n, const uint32_t *inOffset,
                                               const uint32_t *inSlot, const double *bx,
                                               const double *by, const double *bm,
                                               const double *own, double *total) {
  for (uint64_t i = 0; i < n; ++i) {
    double fx = own[3 * i], fy = own[3 * i + 1], m = own[3 * i + 2];
    for (uint32_t e = inOffset[i]; e < inOffset[i + 1]; ++e) {
      const uint32_t q = inSlot[e];
      fx += bx[q];
      fy += by[q];
      m += bm[q];
    }
    total[3 * i] = fx;
    total[3 * i + 1] = fy;
    total[3 * i + 2] = m;
  }
}
