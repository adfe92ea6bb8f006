// The allocator's policy for the engine's arrays (runtime/engine/MemoryPolicy.h): an array
// freed and allocated again at the same size reuses the pages it had, as the lists and slices
// are at every list build, instead of faulting in fresh ones.
#include "engine/MemoryPolicy.h"
#include "vboxrt.h"

#include <gtest/gtest.h>

#include <sys/resource.h>

#include <cstddef>
#include <vector>

namespace {

long minorFaults() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt;
}

// Above glibc's default mmap threshold (128 KiB), below the policy's 32 MiB: 6,144 pages.
constexpr std::size_t kArrayBytes = 24u << 20;

long faultsOfAFilledArray() {
  const long before = minorFaults();
  {
    std::vector<char> array(kArrayBytes, 1);
    volatile char last = array.back();
    (void)last;
  }
  return minorFaults() - before;
}

} // namespace

TEST(MemoryPolicy, AnArrayAllocatedAgainReusesItsPages) {
  vbox::keepFreedMemoryMapped();
  const long first = faultsOfAFilledArray();
  const long again = faultsOfAFilledArray();
  EXPECT_GT(first, 1000) << "the first array's pages are new";
  EXPECT_LT(again, 64) << "the second array faulted in " << again << " pages";
}

TEST(MemoryPolicy, CreatingAWorldSetsThePolicy) {
  vbox_world *world = vbox_create();
  ASSERT_NE(world, nullptr);
  faultsOfAFilledArray();
  EXPECT_LT(faultsOfAFilledArray(), 64);
  vbox_destroy(world);
}
