/* The pair-list layout study's kernels (docs/performance.md, "The pair list sliced by rows
 * (study)"): the bonded and unbonded contact-force pass of a uniform-Hertz scene over (a) the
 * engine's CSR half list, as runtime/kernels/ContactForceKernel.cpp computes it, and (b) the
 * same rows in slices of kLayoutLanes rows stored column by column (SELL-C-sigma). Each is
 * compiled twice, by g++ (suffix _gcc) and by clang-19 (suffix _clang), with the kernels'
 * options, so both compilers' code is timed on the same state. Plain C ABI over POD views. */
#ifndef VBOX_BENCH_LAYOUT_KERNELS_H
#define VBOX_BENCH_LAYOUT_KERNELS_H

#include "vbox_kernel.h"

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

enum { kLayoutLanes = 8 }; /* C: rows per slice, a 512-bit vector of doubles */

/* A chunk's ledger sums and the lowest particle a runaway overlap was flagged at (-1: none). */
typedef struct layout_sums {
  double contactStrain, bondStrain, slip, bondBreak, bondsBroken;
  int64_t flagged;
} layout_sums;

/* Slice s holds rows sliceRows[s C .. s C + C) (particle indices; a partial slice repeats its
 * first row in the unused lanes, whose rowLen is 0, and only its first sliceRealRows[s] rows
 * are written) and slots sliceStart[s] .. sliceStart[s + 1]: column c of lane l is slot
 * sliceStart[s] + c C + l, row l's partner c (in the row's order, j ascending) for
 * c < rowLen[s C + l], padding otherwise (slotJ = the lane's row, never read). */
typedef struct layout_sliced_view {
  const double *x, *y, *vx, *vy, *spin, *radius;
  double *fx, *fy, *moment; /* the rows' own sides (row sums as body A) */
  const uint32_t *sliceStart, *sliceRows, *sliceRealRows, *rowLen;
  const uint32_t *slotJ;
  double *slotFs;                    /* shear-force history per slot */
  double *slotBx, *slotBy, *slotBm;  /* body B's side per slot */
  /* The slot's intact elastic bond (bondIntact 1) in slot order: its forces and the index of
   * its parameters; 0 / 0 where the slot has no intact bond. */
  uint64_t *bondIntact;
  const uint32_t *bondParamIndex;
  double *bondFn, *bondFs, *bondM;
  const vbox_bond_params *bondParams;
} layout_sliced_view;

/* (a) Rows [begin, end) of the CSR view v, as vbox_kernel_contact_forces without walls
 * (uniform Hertz, elastic bonds where bonded != 0, the ledger on). */
void layout_csr_forces_gcc(const vbox_kernel_config *cfg, vbox_kernel_view *v, uint64_t begin,
                           uint64_t end, int bonded, layout_sums *out);
void layout_csr_forces_clang(const vbox_kernel_config *cfg, vbox_kernel_view *v,
                             uint64_t begin, uint64_t end, int bonded, layout_sums *out);
/* (b) Slices [sBegin, sEnd) of the sliced view v. */
void layout_sliced_forces_gcc(const vbox_kernel_config *cfg, layout_sliced_view *v,
                              uint32_t sBegin, uint32_t sEnd, int bonded, layout_sums *out);
void layout_sliced_forces_clang(const vbox_kernel_config *cfg, layout_sliced_view *v,
                                uint32_t sBegin, uint32_t sEnd, int bonded, layout_sums *out);

#ifdef __cplusplus
}
#endif

#endif
