// The thread team of a parallel session (runtime/ParallelFor.cpp): every chunk of every loop
// runs exactly once, a member that does not come leaves its chunks to the others, a slow one
// hands them the back of its share, and a
// chained loop's then(c) starts only after first(0) .. first(c) and waits for nothing else.
#include "engine/ParallelFor.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace vbox {
namespace {

TEST(ParallelFor, SessionRunsEveryChunkOncePerLoop) {
  constexpr uint64_t kMaxChunks = 37;
  constexpr int kLoops = 300;
  std::vector<std::atomic<int>> runs(kMaxChunks);
  std::vector<int> expected(kMaxChunks, 0);
  // Three members on a machine of two cores: shares are taken over too when a member lags.
  parallelSession(3, [&] {
    for (int loop = 0; loop < kLoops; ++loop) {
      uint64_t n = 1 + static_cast<uint64_t>(loop * 7) % kMaxChunks;
      for (uint64_t c = 0; c < n; ++c)
        ++expected[c];
      parallelFor(n, 3, [&](uint64_t c) { runs[c].fetch_add(1); });
    }
  });
  for (uint64_t c = 0; c < kMaxChunks; ++c)
    EXPECT_EQ(runs[c].load(), expected[c]) << "chunk " << c;
}

TEST(ParallelFor, LateMemberLeavesItsChunksToTheOthers) {
  constexpr uint64_t kChunks = 8;
  const std::thread::id caller = std::this_thread::get_id();
  std::vector<std::thread::id> ranOn(kChunks);
  std::vector<int> runs(kChunks, 0);
  std::mutex m;
  std::atomic<bool> stalled{false};
  parallelSession(2, [&] {
    parallelFor(kChunks, 2, [&](uint64_t c) {
      // The other member stalls in the first chunk it takes, as a descheduled thread would;
      // the caller holds its first chunk until then (for at most a second).
      if (std::this_thread::get_id() != caller) {
        if (!stalled.exchange(true))
          std::this_thread::sleep_for(std::chrono::milliseconds(200));
      } else {
        auto until = std::chrono::steady_clock::now() + std::chrono::seconds(1);
        while (!stalled.load() && std::chrono::steady_clock::now() < until)
          std::this_thread::yield();
      }
      std::lock_guard<std::mutex> lock(m);
      ranOn[c] = std::this_thread::get_id();
      ++runs[c];
    });
  });
  int byCaller = 0;
  for (uint64_t c = 0; c < kChunks; ++c) {
    EXPECT_EQ(runs[c], 1) << "chunk " << c;
    byCaller += ranOn[c] == caller;
  }
  // The caller's static share is 4 chunks; it took over the stalled member's others.
  EXPECT_GE(byCaller, static_cast<int>(kChunks) - 1);
}

// A member that is slower than the others keeps the front of its share and hands its back to
// them: here the worker is held in its first chunk (4) until the caller, done with its own
// share, has taken two of the worker's chunks; the caller is held in the second until the
// worker has gone on. Taken from the back, the caller's are 7 and 6 and the worker's next is 5
// (from the front, the caller would have taken 5 and 6 and left 7). The caller waits in its
// chunk 0 until the worker has come.
TEST(ParallelFor, SlowMemberHandsTheBackOfItsShareToTheOthers) {
  constexpr uint64_t kChunks = 8;
  const std::thread::id caller = std::this_thread::get_id();
  std::vector<std::thread::id> ranOn(kChunks);
  std::mutex m;
  std::atomic<int> taken{0};
  std::atomic<bool> workerCame{false}, workerWentOn{false};
  bool timedOut = false;
  auto holdUntil = [&](auto &&done) {
    auto until = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    while (!done() && std::chrono::steady_clock::now() < until)
      std::this_thread::yield();
    return done();
  };
  parallelSession(2, [&] {
    parallelFor(kChunks, 2, [&](uint64_t c) {
      const bool onCaller = std::this_thread::get_id() == caller;
      if (!onCaller && c == kChunks / 2) {
        workerCame = true;
        timedOut |= !holdUntil([&] { return taken.load() >= 2; });
      } else if (!onCaller) {
        workerWentOn = true;
      } else if (c == 0) {
        holdUntil([&] { return workerCame.load(); }); // so that the worker starts its share
      } else if (c >= kChunks / 2 && ++taken == 2) {
        timedOut |= !holdUntil([&] { return workerWentOn.load(); });
      }
      std::lock_guard<std::mutex> lock(m);
      ranOn[c] = std::this_thread::get_id();
    });
  });
  // A worker that never came, or came after the caller had taken its share, proves nothing.
  if (ranOn[kChunks / 2] == caller)
    GTEST_SKIP() << "the worker did not start its share";
  EXPECT_FALSE(timedOut);
  for (uint64_t c = 0; c < kChunks / 2; ++c)
    EXPECT_EQ(ranOn[c], caller) << "chunk " << c;
  EXPECT_NE(ranOn[kChunks / 2 + 1], caller);
  EXPECT_EQ(ranOn[kChunks - 2], caller);
  EXPECT_EQ(ranOn[kChunks - 1], caller);
}

// A task's exception (the list build's scratch buffers can throw bad_alloc) must not leave an
// OpenMP thread, which would terminate the process: parallelFor rethrows it to its caller once
// the loop's other chunks have run, and the team serves the next loop as before.
TEST(ParallelFor, ExceptionOfAnyChunkReachesTheCaller) {
  constexpr uint64_t kChunks = 8;
  for (uint64_t throwing : {uint64_t{0}, kChunks - 1}) {
    std::vector<std::atomic<int>> runs(kChunks);
    int caught = 0;
    auto loop = [&](int threads) {
      parallelFor(kChunks, threads, [&](uint64_t c) {
        runs[c].fetch_add(1);
        if (c == throwing)
          throw std::runtime_error("chunk " + std::to_string(c));
      });
    };
    parallelSession(2, [&] {
      try {
        loop(2);
      } catch (const std::runtime_error &e) {
        EXPECT_EQ(std::string(e.what()), "chunk " + std::to_string(throwing));
        ++caught;
      }
      parallelFor(kChunks, 2, [&](uint64_t c) { runs[c].fetch_add(1); });
    });
    // Outside a session: the OpenMP loop.
    EXPECT_THROW(loop(2), std::runtime_error);
    EXPECT_EQ(caught, 1) << "throwing chunk " << throwing;
    for (uint64_t c = 0; c < kChunks; ++c)
      EXPECT_EQ(runs[c].load(), 3) << "chunk " << c << ", throwing chunk " << throwing;
  }
}

// A chained loop (the fused step: forces, then integration): every first(c) and then(c) once
// per loop, then(c) only after first(0) .. first(c) have finished, on a team of 3 members
// (one more than the cores, so members lag), with plain loops between and chained loops of
// varying chunk counts.
TEST(ParallelFor, ChainedLoopStartsThenAfterEveryEarlierFirst) {
  constexpr uint64_t kMaxChunks = 41;
  constexpr int kLoops = 300;
  std::vector<std::atomic<int>> firsts(kMaxChunks), thens(kMaxChunks);
  std::vector<std::atomic<int>> firstDone(kMaxChunks); // loop number + 1 once first(c) finished
  std::vector<int> expected(kMaxChunks, 0);
  std::atomic<int> early{0}, plain{0};
  parallelSession(3, [&] {
    for (int loop = 0; loop < kLoops; ++loop) {
      uint64_t n = 2 + static_cast<uint64_t>(loop * 11) % (kMaxChunks - 1);
      for (uint64_t c = 0; c < n; ++c)
        ++expected[c];
      parallelForChained(
          n, 3,
          [&](uint64_t c) {
            firsts[c].fetch_add(1);
            firstDone[c].store(loop + 1);
          },
          [&](uint64_t c) {
            for (uint64_t k = 0; k <= c; ++k)
              if (firstDone[k].load() != loop + 1)
                early.fetch_add(1);
            thens[c].fetch_add(1);
          });
      parallelFor(3, 3, [&](uint64_t) { plain.fetch_add(1); });
    }
  });
  EXPECT_EQ(early.load(), 0);
  EXPECT_EQ(plain.load(), 3 * kLoops);
  for (uint64_t c = 0; c < kMaxChunks; ++c) {
    EXPECT_EQ(firsts[c].load(), expected[c]) << "chunk " << c;
    EXPECT_EQ(thens[c].load(), expected[c]) << "chunk " << c;
  }
}

// In a session the chained loop is one team loop: a member runs its share's firsts, then its
// share's thens, and then(c) waits for first(0) .. first(c) only. Here the worker holds its
// first chunk until the caller has run then() of the chunk just below the worker's share: a
// loop that waited for every first before any then (two loops), or that ran a member's thens
// before its firsts, would never get there. Each worker chunk waits at most 2 s, and says so.
TEST(ParallelFor, ChainedLoopInASessionWaitsOnlyForTheFirstsBelow) {
  for (int threads : {2, 3}) {
    constexpr uint64_t kChunks = 12;
    const std::thread::id caller = std::this_thread::get_id();
    const uint64_t below = kChunks / static_cast<uint64_t>(threads) - 1; // caller's last chunk
    std::vector<std::atomic<int>> firsts(kChunks), thens(kChunks);
    std::atomic<int> early{0}, timedOut{0}, heldBack{0};
    parallelSession(threads, [&] {
      parallelForChained(
          kChunks, threads,
          [&](uint64_t c) {
            if (std::this_thread::get_id() != caller && c > below) {
              auto until = std::chrono::steady_clock::now() + std::chrono::seconds(2);
              while (thens[below].load() == 0 && std::chrono::steady_clock::now() < until)
                std::this_thread::yield();
              heldBack.fetch_add(1);
              timedOut += thens[below].load() == 0;
            }
            firsts[c].fetch_add(1);
          },
          [&](uint64_t c) {
            for (uint64_t k = 0; k <= c; ++k)
              early += firsts[k].load() != 1;
            thens[c].fetch_add(1);
          });
    });
    EXPECT_EQ(timedOut.load(), 0) << threads << " threads, " << heldBack.load() << " held back";
    EXPECT_EQ(early.load(), 0) << threads << " threads";
    for (uint64_t c = 0; c < kChunks; ++c) {
      EXPECT_EQ(firsts[c].load(), 1) << "chunk " << c << ", " << threads << " threads";
      EXPECT_EQ(thens[c].load(), 1) << "chunk " << c << ", " << threads << " threads";
    }
  }
}

// With firstNeeded a then waits only for the firsts from firstNeeded[c] to c: here the
// worker's chunks need none below their own, so the worker runs all of its share, firsts and
// thens, while the caller is held in first(0) until the worker's last then has run (at most
// 2 s). Then random needs on 3 threads: every then(c) finds first(needed[c] .. c) done.
TEST(ParallelFor, ChainedLoopWaitsOnlyForTheFirstsItNeeds) {
  constexpr uint64_t kChunks = 8;
  const std::thread::id caller = std::this_thread::get_id();
  std::vector<uint64_t> own(kChunks);
  for (uint64_t c = 0; c < kChunks; ++c)
    own[c] = c;
  std::atomic<int> workerThens{0}, early{0};
  std::vector<std::atomic<int>> firsts(kChunks);
  bool timedOut = false, workerCame = false;
  parallelSession(2, [&] {
    parallelForChained(
        kChunks, 2,
        [&](uint64_t c) {
          if (c == 0 && std::this_thread::get_id() == caller) {
            auto until = std::chrono::steady_clock::now() + std::chrono::seconds(2);
            while (workerThens.load() < static_cast<int>(kChunks / 2) &&
                   std::chrono::steady_clock::now() < until)
              std::this_thread::yield();
            timedOut = workerThens.load() < static_cast<int>(kChunks / 2);
          }
          firsts[c].fetch_add(1);
        },
        [&](uint64_t c) {
          early += firsts[c].load() != 1;
          if (std::this_thread::get_id() != caller) {
            workerCame = true;
            workerThens.fetch_add(1);
          }
        },
        own.data());
  });
  EXPECT_EQ(early.load(), 0);
  // A worker that never came (the caller ran every chunk) proves nothing either way.
  if (workerCame)
    EXPECT_FALSE(timedOut) << workerThens.load() << " of the worker's thens ran";

  constexpr uint64_t kMaxChunks = 29;
  constexpr int kLoops = 200;
  std::vector<std::atomic<int>> firstDone(kMaxChunks); // loop number + 1 once first(c) finished
  std::vector<uint64_t> needed(kMaxChunks);
  std::atomic<int> thens{0};
  uint64_t expectedThens = 0;
  parallelSession(3, [&] {
    for (int loop = 0; loop < kLoops; ++loop) {
      uint64_t n = 2 + static_cast<uint64_t>(loop * 13) % (kMaxChunks - 1);
      for (uint64_t c = 0; c < n; ++c)
        needed[c] = c - std::min<uint64_t>(c, static_cast<uint64_t>(loop + 7 * c) % 4);
      expectedThens += n;
      parallelForChained(
          n, 3, [&](uint64_t c) { firstDone[c].store(loop + 1); },
          [&](uint64_t c) {
            for (uint64_t k = needed[c]; k <= c; ++k)
              early += firstDone[k].load() != loop + 1;
            thens.fetch_add(1);
          },
          needed.data());
    }
  });
  EXPECT_EQ(early.load(), 0);
  EXPECT_EQ(thens.load(), static_cast<int>(expectedThens));
}

// A member that stalls in the first chunk of its share (a descheduled thread) keeps only that
// chunk: the caller runs the share's other firsts, and the share's thens start once the
// stalled first is done.
TEST(ParallelFor, ChainedLoopLeavesAStalledMembersShareToTheOthers) {
  constexpr uint64_t kChunks = 8;
  const std::thread::id caller = std::this_thread::get_id();
  std::vector<std::thread::id> firstOn(kChunks), thenOn(kChunks);
  std::mutex m;
  std::atomic<bool> stalled{false};
  std::atomic<int> early{0};
  std::vector<std::atomic<int>> firsts(kChunks);
  parallelSession(2, [&] {
    parallelForChained(
        kChunks, 2,
        [&](uint64_t c) {
          if (std::this_thread::get_id() != caller) {
            if (!stalled.exchange(true))
              std::this_thread::sleep_for(std::chrono::milliseconds(200));
          } else if (c == 0) {
            // Hold the caller until the worker has come (for at most a second), so that the
            // worker, not the caller, starts its share.
            auto until = std::chrono::steady_clock::now() + std::chrono::seconds(1);
            while (!stalled.load() && std::chrono::steady_clock::now() < until)
              std::this_thread::yield();
          }
          std::lock_guard<std::mutex> lock(m);
          firstOn[c] = std::this_thread::get_id();
          firsts[c].fetch_add(1);
        },
        [&](uint64_t c) {
          for (uint64_t k = 0; k <= c; ++k)
            early += firsts[k].load() != 1;
          std::lock_guard<std::mutex> lock(m);
          thenOn[c] = std::this_thread::get_id();
        });
  });
  EXPECT_EQ(early.load(), 0);
  int firstsByCaller = 0, thens = 0;
  for (uint64_t c = 0; c < kChunks; ++c) {
    EXPECT_EQ(firsts[c].load(), 1) << "chunk " << c;
    firstsByCaller += firstOn[c] == caller;
    thens += thenOn[c] != std::thread::id{};
  }
  // Of the firsts the stalled worker ran only the one it stalled in, the first of its share;
  // the thens of its share waited for it (then by whichever member came first).
  EXPECT_EQ(firstsByCaller, static_cast<int>(kChunks) - 1);
  EXPECT_NE(firstOn[kChunks / 2], caller);
  EXPECT_EQ(thens, static_cast<int>(kChunks));
}

// An exception of a chained loop's task, first or then, on whichever member: rethrown to the
// caller once every task has run once, and the team serves the next loop.
TEST(ParallelFor, ChainedLoopExceptionReachesTheCaller) {
  constexpr uint64_t kChunks = 9;
  for (int threads : {2, 3})
    for (uint64_t throwing : {uint64_t{0}, uint64_t{4}, kChunks - 1, kChunks + 4}) {
      std::vector<std::atomic<int>> firsts(kChunks), thens(kChunks);
      int caught = 0;
      parallelSession(threads, [&] {
        try {
          parallelForChained(
              kChunks, threads,
              [&](uint64_t c) {
                firsts[c].fetch_add(1);
                if (c == throwing)
                  throw std::runtime_error("first " + std::to_string(c));
              },
              [&](uint64_t c) {
                thens[c].fetch_add(1);
                if (c + kChunks == throwing)
                  throw std::runtime_error("then " + std::to_string(c));
              });
        } catch (const std::runtime_error &e) {
          EXPECT_EQ(std::string(e.what()), throwing < kChunks
                                               ? "first " + std::to_string(throwing)
                                               : "then " + std::to_string(throwing - kChunks));
          ++caught;
        }
        parallelForChained(
            kChunks, threads, [&](uint64_t c) { firsts[c].fetch_add(1); },
            [&](uint64_t c) { thens[c].fetch_add(1); });
      });
      EXPECT_EQ(caught, 1) << threads << " threads, throwing task " << throwing;
      for (uint64_t c = 0; c < kChunks; ++c) {
        EXPECT_EQ(firsts[c].load(), 2) << "chunk " << c << ", throwing task " << throwing;
        EXPECT_EQ(thens[c].load(), 2) << "chunk " << c << ", throwing task " << throwing;
      }
    }
}

// On one thread the chained loop runs chunk after chunk, first(c) then then(c), so chunk c's
// data is still in cache; on several threads outside a session, as two loops.
TEST(ParallelFor, ChainedLoopOnOneThreadRunsChunkAfterChunk) {
  std::vector<int> order;
  parallelForChained(
      4, 1, [&](uint64_t c) { order.push_back(static_cast<int>(c)); },
      [&](uint64_t c) { order.push_back(10 + static_cast<int>(c)); });
  EXPECT_EQ(order, (std::vector<int>{0, 10, 1, 11, 2, 12, 3, 13}));
  std::vector<std::atomic<int>> runs(6);
  std::atomic<int> early{0};
  parallelForChained(
      6, 2, [&](uint64_t c) { runs[c].fetch_add(1); },
      [&](uint64_t c) {
        for (uint64_t k = 0; k <= c; ++k)
          early += runs[k].load() % 10 != 1;
        runs[c].fetch_add(10);
      });
  EXPECT_EQ(early.load(), 0);
  for (uint64_t c = 0; c < 6; ++c)
    EXPECT_EQ(runs[c].load(), 11) << "chunk " << c;
}

} // namespace
} // namespace vbox
