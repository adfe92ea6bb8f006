// Phase 2 of a step: per particle, add the incoming pairs (body B) to the own-side sum of phase
// 1 in a fixed order (no atomics, identical for any thread count), add gravity, apply
// local damping and the leapfrog update of PHYSICS.md §2.1 steps 3-5, §2.3, §6.
// Same kernel rules as ContactForceKernel.cpp.
#include "contact/LocalDamping.h"
#include "kernels/BranchFree.h"
#include "vbox_kernel.h"

#include <math.h>

namespace {

using namespace vbox;

// This chunk's ledger sums, kept in registers and written once at the end.
struct Sums {
  double prescribed = 0.0, kinetic = 0.0, damping = 0.0, gravity = 0.0;
};

// Advance one degree of freedom: damping from the total force F and v^{n-1/2}, then
// v^{n+1/2} = v + (F + F_d) dt/M for a free DOF (dtOverM = dt/M, one division per body);
// a fixed DOF keeps its velocity and the prescribed motion does the work -F v dt.
// Returns v^{n+1/2}.
inline double advance(const KernelConfig *cfg, bool fixed, double alpha, double force,
                      double velocity, double inertia, double dtOverM, Sums &sums) {
  if (fixed) {
    if (cfg->features & VBOX_FEAT_LEDGER) {
      sums.prescribed -= force * velocity * cfg->dt;
      sums.kinetic += 0.5 * inertia * velocity * velocity;
    }
    return velocity;
  }
  double damping = 0.0;
  if (cfg->features & VBOX_FEAT_DAMPING)
    damping = localDampingForce(alpha, force, velocity);
  double next = velocity + (force + damping) * dtOverM;
  if (cfg->features & VBOX_FEAT_LEDGER) {
    sums.damping -= damping * 0.5 * (velocity + next) * cfg->dt;
    sums.kinetic += 0.5 * inertia * velocity * next;
  }
  return next;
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
  bool uniform = (cfg->features & VBOX_FEAT_UNIFORM_MATERIAL) != 0;
  double maxDisp2 = ledger[VBOX_LEDGER_MAX_DISP2];
  Sums sums;
  // The incoming pairs onto each particle's own-side sum, in pair order: one segmented sum
  // over the chunk's flat incoming range (entry q belongs to particle inOwner[q]), which
  // starts from the particle's own sum at its first entry without a branch.
  double gx = 0.0, gy = 0.0, gm = 0.0;
  for (uint32_t q = v->inOffset[begin], qEnd = v->inOffset[end]; q < qEnd; ++q) {
    uint32_t j = v->inOwner[q], k = v->inPair[q];
    bool first = q == v->inOffset[j];
    gx = selectBits(first, v->fx[j], gx) + v->pairFx[k];
    gy = selectBits(first, v->fy[j], gy) + v->pairFy[k];
    gm = selectBits(first, v->moment[j], gm) + v->pairMb[k];
    v->fx[j] = gx;
    v->fy[j] = gy;
    v->moment[j] = gm;
  }
  for (uint64_t i = begin; i < end; ++i) {
    double fx = v->fx[i], fy = v->fy[i], m = v->moment[i];
    double mass = v->mass[i];
    if (cfg->features & VBOX_FEAT_GRAVITY) {
      fx += mass * cfg->gx;
      fy += mass * cfg->gy;
      if (cfg->features & VBOX_FEAT_LEDGER)
        sums.gravity -= mass * (cfg->gx * v->x[i] + cfg->gy * v->y[i]);
    }
    v->fx[i] = fx;
    v->fy[i] = fy;
    v->moment[i] = m;

    unsigned fix = (cfg->features & VBOX_FEAT_FIXITIES) ? v->fixFlags[i] : 0u;
    double alpha = uniform ? cfg->damp : v->damp[i];
    double dtOverMass = cfg->dt / mass, dtOverInertia = cfg->dt / v->inertia[i];
    double vx = advance(cfg, fix & VBOX_FIX_X, alpha, fx, v->vx[i], mass, dtOverMass, sums);
    double vy = advance(cfg, fix & VBOX_FIX_Y, alpha, fy, v->vy[i], mass, dtOverMass, sums);
    double w = advance(cfg, fix & VBOX_FIX_SPIN, alpha, m, v->spin[i], v->inertia[i],
                       dtOverInertia, sums);
    double x = v->x[i] + vx * cfg->dt;
    double y = v->y[i] + vy * cfg->dt;
    v->vx[i] = vx;
    v->vy[i] = vy;
    v->spin[i] = w;
    v->x[i] = x;
    v->y[i] = y;
    double ddx = x - v->x0[i], ddy = y - v->y0[i];
    double disp2 = ddx * ddx + ddy * ddy;
    maxDisp2 = disp2 > maxDisp2 ? disp2 : maxDisp2;
    // x - x == 0 fails exactly for NaN and Inf; one test covers position and velocity.
    if (!(x - x == 0.0 && y - y == 0.0 && w - w == 0.0)) {
      int64_t *s = v->chunkStatus + 2 * chunk;
      if (s[0] == VBOX_GUARD_OK) {
        s[0] = VBOX_GUARD_NOT_FINITE;
        s[1] = (int64_t)i;
      }
    }
  }
  ledger[VBOX_LEDGER_MAX_DISP2] = maxDisp2;
  ledger[VBOX_LEDGER_PRESCRIBED] += sums.prescribed;
  ledger[VBOX_LEDGER_KINETIC] += sums.kinetic;
  ledger[VBOX_LEDGER_DAMPING] += sums.damping;
  ledger[VBOX_LEDGER_GRAVITY] += sums.gravity;
}
