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

/* C, the rows per slice (layout_sliced_view.lanes): 8, one 512-bit vector of doubles per
 * column, or 16 or 32, two or four (whose latency chains overlap). */
enum { kLayoutLanesMax = 32 };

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
  uint32_t lanes; /* C: 8, 16 or 32 */
  uint32_t reserved;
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
  /* The same parameters copied per slot (for bonded == 2): field f of slot q at
   * slotParams[f slots + q], f in the order fnLimit, fsLimit, bendArm, knA, ksA, knI, cn, cs,
   * cb; a vector load each instead of a gather from bondParams. */
  const double *slotParams;
  uint64_t slots;
  /* For LAYOUT_BOND_TABLE: the slot's bond index or -1, and the table (vbox_kernel_view's). */
  const int32_t *slotBond;
  vbox_bond *bonds;
  uint32_t bondParamsByBond;
  vbox_pair_force *slotRecords; /* for LAYOUT_RECORDS */
} layout_sliced_view;

/* (a) Rows [begin, end) of the CSR view v, as vbox_kernel_contact_forces without walls
 * (uniform Hertz, elastic bonds where bonded != 0, the ledger on). */
void layout_csr_forces_gcc(const vbox_kernel_config *cfg, vbox_kernel_view *v, uint64_t begin,
                           uint64_t end, int bonded, layout_sums *out);
void layout_csr_forces_clang(const vbox_kernel_config *cfg, vbox_kernel_view *v,
                             uint64_t begin, uint64_t end, int bonded, layout_sums *out);
/* The sliced pass's modes (bits):
 * - LAYOUT_BONDED: elastic bonds;
 * - LAYOUT_SLOT_PARAMS (bonded only): their parameters from slotParams instead of bondParams;
 * - LAYOUT_CONTIGUOUS_ROWS: the particle arrays stored in slice order, so that slice s's rows
 *   are positions s C .. s C + C - 1 (one vector load per field; sliceRows keeps the rows'
 *   original indices, which a runaway overlap reports);
 * - LAYOUT_BOND_TABLE (with LAYOUT_BONDED alone): the bonds stay in the table (bonds, in table
 *   order), found per slot through slotBond, gathered and scattered back (instead of
 *   bondFn .. bondIntact);
 * - LAYOUT_RECORDS (with or without LAYOUT_BONDED, nothing else): body B's side as 24-byte
 *   records per slot (slotRecords, as the engine's pairB) instead of the three arrays. */
enum {
  LAYOUT_BONDED = 1,
  LAYOUT_SLOT_PARAMS = 2,
  LAYOUT_CONTIGUOUS_ROWS = 4,
  LAYOUT_BOND_TABLE = 8,
  LAYOUT_RECORDS = 16
};

/* (b) Slices [sBegin, sEnd) of the sliced view v in a mode of LAYOUT_* bits (without
 * LAYOUT_BONDED only LAYOUT_CONTIGUOUS_ROWS; not both of the others). */
void layout_sliced_forces_gcc(const vbox_kernel_config *cfg, layout_sliced_view *v,
                              uint32_t sBegin, uint32_t sEnd, int mode, layout_sums *out);
void layout_sliced_forces_clang(const vbox_kernel_config *cfg, layout_sliced_view *v,
                                uint32_t sBegin, uint32_t sEnd, int mode, layout_sums *out);

/* Integrate's incoming gather in the engine's order, for both layouts: total[3 i + d] =
 * own[3 i + d] + the fx, fy, mb of particle i's incoming entries in[inOffset[i] ..
 * inOffset[i + 1]) (CSR pair entries, as 24-byte records) or inSlot (slots, three arrays). */
void layout_gather_records_gcc(uint64_t n, const uint32_t *inOffset, const uint32_t *in,
                               const vbox_pair_force *records, const double *own,
                               double *total);
void layout_gather_records_clang(uint64_t n, const uint32_t *inOffset, const uint32_t *in,
                                 const vbox_pair_force *records, const double *own,
                                 double *total);
void layout_gather_slots_gcc(uint64_t n, const uint32_t *inOffset, const uint32_t *inSlot,
                             const double *bx, const double *by, const double *bm,
                             const double *own, double *total);
void layout_gather_slots_clang(uint64_t n, const uint32_t *inOffset, const uint32_t *inSlot,
                               const double *bx, const double *by, const double *bm,
                               const double *own, double *total);

#ifdef __cplusplus
}
#endif

#endif
