// A select on doubles by bit masks, for the kernels' segmented sums over CSR lists (rows end
// at unpredictable places, so a branch there mispredicts about once per row).
#ifndef VBOX_KERNELS_BRANCHFREE_H
#define VBOX_KERNELS_BRANCHFREE_H

#include <stdint.h>

namespace vbox {

/// keepA ? a : b, exactly one of the two bit patterns (signed zeros and NaNs included).
inline double selectBits(bool keepA, double a, double b) {
  uint64_t ua, ub;
  __builtin_memcpy(&ua, &a, sizeof ua);
  __builtin_memcpy(&ub, &b, sizeof ub);
  uint64_t mask = 0u - static_cast<uint64_t>(keepA);
  uint64_t r = (ua & mask) | (ub & ~mask);
  double out;
  __builtin_memcpy(&out, &r, sizeof out);
  return out;
}

} // namespace vbox

#endif
