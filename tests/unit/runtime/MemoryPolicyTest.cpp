// The allocator's policy for the engine's arrays (runtime/engine/MemoryPolicy.h): an array
// freed and allocated again at the same size reuses the pages it had, as the lists and slices
// are at every list build, instead of faulting in fresh ones.
#include "engine/MemoryPolicy.h"
#include "vboxrt.h"

#include <gtest/gtest.h>

#include <sys/mman.h>
#include <sys/resource.h>

#include <cstddef>
#include <cstring>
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

// The same size filled in a fresh mapping of its own, which malloc's history cannot have
// touched: the count sees every page.
long faultsOfFreshPages() {
  const long before = minorFaults();
  void *pages =
      mmap(nullptr, kArrayBytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (pages == MAP_FAILED)
    return -1;
  std::memset(pages, 1, kArrayBytes);
  munmap(pages, kArrayBytes);
  return minorFaults() - before;
}

} // namespace

// Whether the first array faults depends on what the process freed before (other tests in
// the same process leave room in the heap); fresh pages always do, which shows that the count
// would see the second array's if it had any.
TEST(MemoryPolicy, AnArrayAllocatedAgainReusesItsPages) {
  vbox::keepFreedMemoryMapped();
  EXPECT_GT(faultsOfFreshPages(), 1000) << "fresh pages fault in";
  faultsOfAFilledArray();
  const long again = faultsOfAFilledArray();
  EXPECT_LT(again, 64) << "the second array faulted in " << again << " pages";
}

TEST(MemoryPolicy, CreatingAWorldSetsThePolicy) {
  vbox_world *world = vbox_create();
  ASSERT_NE(world, nullptr);
  faultsOfAFilledArray();
  EXPECT_LT(faultsOfAFilledArray(), 64);
  vbox_destroy(world);
}
