// Tests of runtime/generate/Random: published xoshiro256** and SplitMix64 vectors, state
// save/restore, uniform and bounded draws.
#include "generate/Random.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>

using namespace vbox;

TEST(Random, Xoshiro256StarStarReferenceOutput) {
  // The reference outputs of xoshiro256** for state {1, 2, 3, 4}.
  Random r;
  r.setState({1, 2, 3, 4});
  const std::uint64_t expected[10] = {11520ULL,
                                      0ULL,
                                      1509978240ULL,
                                      1215971899390074240ULL,
                                      1216172134540287360ULL,
                                      607988272756665600ULL,
                                      16172922978634559625ULL,
                                      8476171486693032832ULL,
                                      10595114339597558777ULL,
                                      2904607092377533576ULL};
  for (std::uint64_t e : expected)
    EXPECT_EQ(r.next(), e);
}

TEST(Random, SeedingIsSplitMix64) {
  // SplitMix64 from seed 0 gives 0xE220A8397B1DCDAF, 0x6E789E6AA1B965F4, 0x06C45D188009454F.
  Random zero(0);
  EXPECT_EQ(zero.state()[0], 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(zero.state()[1], 0x6E789E6AA1B965F4ULL);
  EXPECT_EQ(zero.state()[2], 0x06C45D188009454FULL);
  // ... and from seed 1234567: 6457827717110365317, 3203168211198807973, 9817491932198370423,
  // 4593380528125082431.
  Random r(1234567);
  EXPECT_EQ(r.state(), (Random::State{6457827717110365317ULL, 3203168211198807973ULL,
                                      9817491932198370423ULL, 4593380528125082431ULL}));
}

TEST(Random, SavedStateResumesTheSameSequence) {
  Random a(42);
  for (int i = 0; i < 1000; ++i)
    a.next();
  const Random::State saved = a.state();
  std::array<std::uint64_t, 16> first{};
  for (auto& v : first)
    v = a.next();
  Random b(7);
  b.setState(saved);
  for (auto v : first)
    EXPECT_EQ(b.next(), v);
}

TEST(Random, UniformIsTopBitsTimesTwoToMinus53) {
  Random r;
  r.setState({1, 2, 3, 4});
  // First output 11520 >> 11 = 5, so the first uniform is 5 * 2^-53.
  EXPECT_EQ(r.uniform(), 5.0 * 0x1.0p-53);
  EXPECT_EQ(r.uniform(), 0.0);
  Random s(99);
  double sum = 0;
  for (int i = 0; i < 100000; ++i) {
    const double u = s.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / 100000, 0.5, 0.005); // 5 sigma of the mean is 0.0046
}

TEST(Random, BelowIsUnbiasedMultiplyShift) {
  // below(n) is the high word of next() * n; a word is rejected only when its low product
  // word falls below 2^64 mod n, so a zero word (the second output of state {1,2,3,4}) is
  // redrawn, and a seeded stream of 10 words is all accepted (probability 1 - 1e-16).
  Random z;
  z.setState({1, 2, 3, 4});
  EXPECT_EQ(z.below(1000), 0u); // 11520 * 1000 < 2^64
  EXPECT_EQ(z.below(1000), static_cast<std::uint64_t>(
                               (static_cast<unsigned __int128>(1509978240ULL) * 1000) >> 64));
  Random r(123), ref(123);
  for (int i = 0; i < 10; ++i) {
    const std::uint64_t n = 1000 + i;
    const std::uint64_t word = ref.next();
    const auto expect = static_cast<std::uint64_t>(
        (static_cast<unsigned __int128>(word) * n) >> 64);
    EXPECT_EQ(r.below(n), expect);
  }
  Random s(5);
  int counts[3] = {0, 0, 0};
  for (int i = 0; i < 30000; ++i)
    ++counts[s.below(3)];
  for (int c : counts)
    EXPECT_NEAR(c, 10000, 500); // 5.8 sigma
  Random t(6);
  for (int i = 0; i < 100; ++i)
    EXPECT_EQ(t.below(1), 0u);
}

TEST(Random, DifferentSeedsDiffer) {
  Random a(1), b(2);
  EXPECT_NE(a.next(), b.next());
  Random c(1);
  Random d(1);
  for (int i = 0; i < 100; ++i)
    EXPECT_EQ(c.next(), d.next());
}
