// Random: the seedable generator of GEN (SET SEED), xoshiro256** seeded by SplitMix64, with
// its own uniform double and bounded integer so every platform draws the same numbers;
// docs/generation.md "Random numbers".
#pragma once

#include <array>
#include <cassert>
#include <cstdint>

namespace vbox {

/// xoshiro256** 1.0 (Blackman and Vigna, 2018). The whole state is four 64-bit words, so a
/// checkpoint stores state() and a resumed run continues the same sequence with setState().
/// Nothing here uses std:: distributions, whose output differs between standard libraries.
class Random {
public:
  using State = std::array<std::uint64_t, 4>;

  /// The seed used when a script has no SET SEED (fixed, so runs repeat; the digits are the
  /// date of the manual's push.py).
  static constexpr std::uint64_t kDefaultSeed = 0x5eedc0de20190113ULL;

  explicit Random(std::uint64_t seed = kDefaultSeed) { reseed(seed); }

  /// State from a seed by SplitMix64, as the xoshiro authors recommend: any seed, including
  /// 0, gives a state that is not all zero.
  void reseed(std::uint64_t seed) {
    for (std::uint64_t& word : s_) {
      seed += 0x9e3779b97f4a7c15ULL;
      std::uint64_t z = seed;
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
      word = z ^ (z >> 31);
    }
  }

  const State& state() const { return s_; }
  /// Restores a state saved by state(); an all-zero state is invalid (xoshiro's fixed point).
  void setState(const State& s) {
    assert((s[0] | s[1] | s[2] | s[3]) != 0 && "xoshiro256** state must not be all zero");
    s_ = s;
  }

  /// Next 64 random bits.
  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  /// Uniform double in [0, 1): the top 53 bits times 2^-53, exact in IEEE double.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  /// Uniform integer in [0, n), n > 0, without bias (Lemire 2019, multiply and reject).
  std::uint64_t below(std::uint64_t n) {
    assert(n > 0);
    unsigned __int128 m = static_cast<unsigned __int128>(next()) * n;
    std::uint64_t low = static_cast<std::uint64_t>(m);
    if (low < n) {
      const std::uint64_t threshold = (0 - n) % n; // 2^64 mod n
      while (low < threshold) {
        m = static_cast<unsigned __int128>(next()) * n;
        low = static_cast<std::uint64_t>(m);
      }
    }
    return static_cast<std::uint64_t>(m >> 64);
  }

private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

  State s_{};
};

} // namespace vbox
