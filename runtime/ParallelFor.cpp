// parallelFor over chunks and the thread team of a parallel session: the only OpenMP in the
// project (TEAM.md, TOOLCHAIN.md). Why the team exists: docs/performance.md "Thread team".
#include "engine/ParallelFor.h"

#include <linux/futex.h>
#include <omp.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cassert>
#include <climits>
#include <chrono>
#include <exception>
#include <memory>
#include <vector>

namespace vbox {

namespace {

// How long a waiting thread polls before it sleeps, at most. A step's hand-offs (start of a
// loop, end of a loop) come within a few microseconds on an idle machine; a longer wait is a
// serial phase (list build, output) or a partner that is not running. Where other processes
// want our CPUs, polling through such a wait only takes the CPU from them (our partner among
// them), so the cap is kMaxPoll. Where nothing else wants them (a node of our own, a batch
// job's cores), a partner that is not running is one the hypervisor has paused, and sleeping
// only adds the wake-up of a halted CPU to the wait: docs/performance.md measured +18-49 % on
// 2 threads with a 500 us cap on such a VM. So the cap is kQuietMaxPoll while the waiter has
// not been preempted (no involuntary context switch) since its previous wait that slept. Each waiter
// adapts its window (PollWindow) under the cap: halved after every wait longer than the cap,
// doubled after every shorter one. Polling never yields: on a loaded machine a yielded CPU
// comes back only after the others' time slices (milliseconds), a sleeper is woken at once.
constexpr std::chrono::nanoseconds kMaxPoll{50000};
constexpr std::chrono::nanoseconds kQuietMaxPoll{500000};
constexpr std::chrono::nanoseconds kMinPoll{500};

// Involuntary context switches of the calling thread so far (the kernel preempted it for
// another runnable thread), or -1 if the count is not available.
long preemptions() {
  rusage usage;
  return getrusage(RUSAGE_THREAD, &usage) == 0 ? usage.ru_nivcsw : -1;
}

struct PollWindow {
  std::chrono::nanoseconds length = kMaxPoll;
  std::chrono::nanoseconds cap = kMaxPoll;
  long preempted = -1; // preemptions() at the end of the previous wait that slept
  // The cap for the next wait: kQuietMaxPoll only when the count is known and did not change
  // since the previous wait that slept.
  void updateCap() {
    long now = preemptions();
    cap = preempted >= 0 && now == preempted ? kQuietMaxPoll : kMaxPoll;
    preempted = now;
    length = std::min(length, cap);
  }
  void met() { length = std::min(cap, 2 * length + kMinPoll); }
  void slept() { length /= 2; }
};

// Sleep while *word == expected (FUTEX_WAIT: the kernel checks the value atomically), and wake
// every sleeper on word. Raw futexes rather than std::atomic::wait, whose spin phase yields the
// CPU (see kMaxPoll).
void futexWait(std::atomic<uint32_t> &word, uint32_t expected) {
  syscall(SYS_futex, reinterpret_cast<uint32_t *>(&word), FUTEX_WAIT_PRIVATE, expected, nullptr,
          nullptr, 0);
}
void futexWakeAll(std::atomic<uint32_t> &word) {
  syscall(SYS_futex, reinterpret_cast<uint32_t *>(&word), FUTEX_WAKE_PRIVATE, INT_MAX, nullptr,
          nullptr, 0);
}

// A word that threads wait on until `ready()` holds: poll, then sleep on the word; whoever
// changes it calls wake(). `sleepers` makes wake() a plain load when nobody sleeps
// (sequentially consistent on both sides: a sleeper either sees the change or is seen).
struct WaitWord {
  std::atomic<uint32_t> value{0};
  std::atomic<int> sleepers{0};

  template <typename Ready> void waitUntil(PollWindow &window, Ready &&ready) {
    if (ready())
      return;
    auto start = std::chrono::steady_clock::now();
    if (window.length >= kMinPoll) {
      do {
        for (int k = 0; k < 64; ++k) {
#if defined(__x86_64__) || defined(__i386__)
          __builtin_ia32_pause();
#endif
          if (ready()) {
            window.met();
            return;
          }
        }
      } while (std::chrono::steady_clock::now() - start < window.length);
    }
    for (;;) {
      uint32_t seen = value.load();
      sleepers.fetch_add(1);
      if (ready()) {
        sleepers.fetch_sub(1);
        break;
      }
      futexWait(value, seen);
      sleepers.fetch_sub(1);
      if (ready())
        break;
    }
    // A wait that a full window would have met widens it again (a window shrunk under load
    // recovers when the load goes).
    if (std::chrono::steady_clock::now() - start <= window.cap)
      window.met();
    else
      window.slept();
    window.updateCap();
  }

  void wake() {
    if (sleepers.load() > 0)
      futexWakeAll(value);
  }

  // For a word whose waiters test other memory (ready() reads it, not value): after that
  // memory changed, bump the value so that a sleeper's FUTEX_WAIT does not miss the change,
  // and wake. Only when someone sleeps: a sleeper counts itself before it tests ready(), so a
  // changer that sees no sleeper has made its change visible to every later test.
  void notify() {
    if (sleepers.load() > 0) {
      value.fetch_add(1);
      futexWakeAll(value);
    }
  }
};

// The first exception a loop's tasks threw, on whichever thread: an exception must not leave
// an OpenMP thread (that terminates the process), so each task's is caught where it is thrown
// and the loop's caller rethrows the first once every chunk is done (the C ABI turns it into
// an error; only bad_alloc is expected). Later ones of the same loop are dropped.
struct FirstFailure {
  std::atomic<bool> caught{false};
  std::exception_ptr error; // written once, by the thread that set `caught`

  void run(void (*task)(void *, uint64_t), void *closure, uint64_t chunk) noexcept {
    try {
      task(closure, chunk);
    } catch (...) {
      if (!caught.exchange(true))
        error = std::current_exception();
    }
  }
  // Called by the loop's caller after every chunk has finished.
  void rethrow() {
    if (!caught.load())
      return;
    std::exception_ptr e = std::move(error);
    error = nullptr;
    caught.store(false);
    std::rethrow_exception(e);
  }
};

// The team of one parallel session: thread 0 (the caller) posts loops, and every member,
// thread 0 included, claims the loop's chunks one at a time: first from its own share (the
// contiguous range schedule(static) gives it, so a balanced loop keeps a chunk on the same
// thread from loop to loop), then from the others' shares. A member that comes late (asleep,
// or its vCPU paused by the host) costs no wait: the others run its chunks, and the poster
// waits only for chunks already claimed. Which thread runs a chunk never changes a result
// (chunks write disjoint outputs).
//
// A chained loop (then(c) once first(needed(c)) .. first(c) are done) is one loop of 2 n tasks:
// each member runs the firsts of its share in order, each followed by its then where that is
// ready without waiting (the lower chunks it needs are the member's own: a chunk integrated
// right after its forces, as on one thread), and then the share's thens left over, waiting
// for the other members' firsts they need. So both phases of a chunk stay on the thread (and
// core cache) that had them in the previous step, and a member waits only where its share
// has lower neighbours (docs/performance.md "Each thread's share chained on the team"). Then
// it takes the others' leftovers, share by share, as in a plain loop.
struct Team {
  // A share's next chunk for the loop's (first) tasks, tagged with the loop it belongs to
  // (loop << 32 | chunk), so that a member still reading a finished loop's share cannot claim
  // a chunk of the next one.
  struct alignas(64) Share {
    std::atomic<uint64_t> next{0};
  };
  // A chunk of a chained loop: its then's claim (loop << 1, set by the poster; | 1 once
  // claimed: so a member still in a finished loop cannot claim the next loop's), and the
  // number of the last chained loop whose first(c) has finished.
  struct ChunkState {
    std::atomic<uint64_t> then{0};
    std::atomic<uint32_t> firstDoneIn{0};
  };
  static constexpr uint64_t kChunkMask = 0xffffffffu;
  // shape: loop << 32 | kChained if the loop is chained | its number of chunks.
  static constexpr uint64_t kChained = uint64_t{1} << 31;
  static constexpr uint64_t kCountMask = kChained - 1;

  explicit Team(int members) : size(members), shares(new Share[static_cast<size_t>(members)]) {}

  const int size;
  WaitWord start;    // value: loops posted (the current loop's number)
  WaitWord finished; // value: tasks of the current loop done
  // Waited on for the firsts a then needs, notified after each first of a chained loop (a
  // line of its own: a member loads its sleeper count after every first).
  alignas(64) WaitWord firstDone;
  std::atomic<uint64_t> shape{0};
  std::unique_ptr<Share[]> shares;
  // The chained loops' chunk states; a larger array replaces the current one, and the old ones
  // stay until the team ends, since a member still in a finished loop may read them.
  std::atomic<ChunkState *> chunks{nullptr};
  std::vector<std::unique_ptr<ChunkState[]>> chunkArrays;
  uint64_t chunkCapacity = 0;
  void (*task)(void *, uint64_t) = nullptr;
  void (*then)(void *, uint64_t) = nullptr; // a chained loop's second task
  const uint64_t *needed = nullptr;         // its then(c) needs first(needed[c]) .. first(c)
  void *closure = nullptr;
  std::atomic<bool> quit{false};
  PollWindow posterWindow; // thread 0's, for the end of its loops
  FirstFailure failure;     // of the current loop

  uint64_t shareBegin(uint64_t n, int member) const {
    return n * static_cast<uint64_t>(member) / static_cast<uint64_t>(size);
  }

  // Claim the next chunk of `next` (loop `loop`, below `end`) into *chunk.
  static bool claim(std::atomic<uint64_t> &next, uint32_t loop, uint64_t end, uint64_t *chunk) {
    uint64_t w = next.load();
    while (static_cast<uint32_t>(w >> 32) == loop && (w & kChunkMask) < end)
      if (next.compare_exchange_weak(w, w + 1)) {
        *chunk = w & kChunkMask;
        return true;
      }
    return false;
  }

  // Run chunks of loop `loop` (n chunks) until no share has one left. A chunk's task and
  // closure are read only after it was claimed: the poster cannot post the next loop before
  // that chunk is done.
  // The member counts its chunks once, at the end: one write to the shared counter per loop.
  void work(uint32_t loop, uint64_t n, int member) {
    uint32_t ran = 0;
    for (int k = 0; k < size; ++k) {
      const int owner = (member + k) % size;
      uint64_t c;
      while (claim(shares[owner].next, loop, shareBegin(n, owner + 1), &c)) {
        failure.run(task, closure, c);
        ++ran;
      }
    }
    countDone(ran, n);
  }

  void countDone(uint32_t ran, uint64_t tasks) {
    if (ran > 0 && finished.value.fetch_add(ran) + ran == tasks)
      finished.wake();
  }

  // The lowest chunk whose first then(c) needs (read only while holding a task of the loop).
  uint64_t lowestNeeded(uint64_t c) const {
    assert((!needed || needed[c] <= c) && "then(c) needs first(c)");
    return needed ? needed[c] : 0;
  }

  static bool claimThen(ChunkState &chunk, uint32_t loop) {
    uint64_t unclaimed = uint64_t{loop} << 1;
    return chunk.then.compare_exchange_strong(unclaimed, unclaimed | 1);
  }

  // Whether first(d) of loop `loop` is done for every d from *from to c; *from moves past
  // those found done. Read only while holding an unfinished task of the loop.
  static bool firstsDone(ChunkState *cs, uint32_t loop, uint64_t *from, uint64_t c) {
    while (*from <= c && cs[*from].firstDoneIn.load() == loop)
      ++*from;
    return *from > c;
  }

  // The firsts of `owner`'s share that nobody has claimed yet, each followed by its then if
  // the firsts that needs are done. Neither ever waits, so whoever claimed one of a share's
  // firsts goes on to claim the rest of them.
  void runFirsts(uint32_t loop, uint64_t n, int owner, ChunkState *cs, uint32_t &ran) {
    uint64_t c;
    while (claim(shares[owner].next, loop, shareBegin(n, owner + 1), &c)) {
      failure.run(task, closure, c); // a first that threw counts as done: the loop rethrows
      cs[c].firstDoneIn.store(loop);
      firstDone.notify();
      ++ran;
      uint64_t from = lowestNeeded(c);
      if (firstsDone(cs, loop, &from, c) && claimThen(cs[c], loop)) {
        failure.run(then, closure, c);
        ++ran;
      }
    }
  }

  // Wait until the firsts then(c) needs are done. Those of a share nobody has started are
  // run here (its owner may be asleep or paused); those of a started share are left to
  // whoever started it, which runs them without waiting: so the wait ends, and a share's
  // firsts stay on its owner's core when the owner is there.
  void awaitFirsts(uint32_t loop, uint64_t n, uint64_t c, ChunkState *cs, PollWindow &window,
                   uint32_t &ran) {
    const uint64_t lowest = lowestNeeded(c);
    for (int s = 0; s < size && shareBegin(n, s) <= c; ++s)
      if (shareBegin(n, s + 1) > lowest &&
          shares[s].next.load() == (uint64_t{loop} << 32 | shareBegin(n, s)))
        runFirsts(loop, n, s, cs, ran);
    uint64_t from = lowest;
    firstDone.waitUntil(window, [&] { return firstsDone(cs, loop, &from, c); });
  }

  // A chained loop: for each share from the member's own on, its remaining firsts (with the
  // thens that are ready at once), then its remaining thens, each once its firsts are done.
  void workChained(uint32_t loop, uint64_t n, int member, PollWindow &window) {
    ChunkState *cs = chunks.load();
    uint32_t ran = 0;
    for (int k = 0; k < size; ++k) {
      const int owner = (member + k) % size;
      runFirsts(loop, n, owner, cs, ran);
      for (uint64_t c = shareBegin(n, owner); c < shareBegin(n, owner + 1); ++c)
        if (claimThen(cs[c], loop)) {
          awaitFirsts(loop, n, c, cs, window, ran);
          failure.run(then, closure, c);
          ++ran;
        }
    }
    countDone(ran, 2 * n);
  }

  void run(uint32_t loop, uint64_t s, int member, PollWindow &window) {
    if (s & kChained)
      workChained(loop, s & kCountMask, member, window);
    else
      work(loop, s & kCountMask, member);
  }

  // Post a loop of n chunks (then: a chained loop's second task, or null; need: its then(c)
  // needs first(need[c]) .. first(c), null: first(0) .. first(c)), take part in it, and return
  // once all of its tasks are done.
  void post(void (*f)(void *, uint64_t), void (*g)(void *, uint64_t), const uint64_t *need,
            void *c, uint64_t n) {
    assert(n <= kCountMask);
    task = f;
    then = g;
    needed = need;
    closure = c;
    finished.value.store(0);
    const uint32_t loop = start.value.load() + 1;
    if (g) {
      if (n > chunkCapacity) {
        chunkCapacity = std::max(n, 2 * chunkCapacity);
        chunkArrays.emplace_back(new ChunkState[chunkCapacity]);
        chunks.store(chunkArrays.back().get());
      }
      ChunkState *cs = chunks.load();
      for (uint64_t k = 0; k < n; ++k)
        cs[k].then.store(uint64_t{loop} << 1);
    }
    for (int m = 0; m < size; ++m)
      shares[m].next.store(uint64_t{loop} << 32 | shareBegin(n, m));
    const uint64_t s = uint64_t{loop} << 32 | (g ? kChained : 0) | n;
    shape.store(s);
    start.value.store(loop);
    start.wake();
    run(loop, s, 0, posterWindow);
    const uint64_t tasks = g ? 2 * n : n;
    finished.waitUntil(posterWindow, [&] { return finished.value.load() == tasks; });
    failure.rethrow();
  }

  void serve(int member) {
    uint32_t seen = 0;
    PollWindow window;
    for (;;) {
      start.waitUntil(window, [&] { return start.value.load() != seen; });
      seen = start.value.load();
      if (quit.load())
        return;
      // The loop may be over already (and the next one posted: then start moved on too).
      uint64_t s = shape.load();
      if (static_cast<uint32_t>(s >> 32) == seen)
        run(seen, s, member, window);
    }
  }

  void dismiss() {
    quit.store(true);
    start.value.fetch_add(1);
    start.wake();
  }
};

thread_local Team *postingTeam = nullptr; // set on thread 0 while its session runs
thread_local bool teamWorker = false;     // set on threads 1.. while they serve

} // namespace

void parallelForChunks(uint64_t nChunks, int threads, void (*task)(void *, uint64_t),
                       void *closure) {
  int64_t n = static_cast<int64_t>(nChunks);
  if (postingTeam && n > 1 && threads != 1) {
    postingTeam->post(task, nullptr, nullptr, closure, nChunks);
    return;
  }
  if (threads == 1 || n <= 1 || teamWorker) {
    for (int64_t c = 0; c < n; ++c)
      task(closure, static_cast<uint64_t>(c));
    return;
  }
  int t = threads > 0 ? threads : omp_get_max_threads();
  FirstFailure failure;
#pragma omp parallel for schedule(static) num_threads(t)
  for (int64_t c = 0; c < n; ++c)
    failure.run(task, closure, static_cast<uint64_t>(c));
  failure.rethrow();
}

// On a team a chained loop is one loop of the team (Team::workChained); on several threads
// without one, two OpenMP loops.
void parallelForChainedChunks(uint64_t nChunks, int threads, void (*first)(void *, uint64_t),
                              void (*then)(void *, uint64_t), void *closure,
                              const uint64_t *firstNeeded) {
  if (threads == 1 || nChunks <= 1 || teamWorker) {
    for (uint64_t c = 0; c < nChunks; ++c) {
      first(closure, c);
      then(closure, c);
    }
    return;
  }
  if (postingTeam) {
    postingTeam->post(first, then, firstNeeded, closure, nChunks);
    return;
  }
  parallelForChunks(nChunks, threads, first, closure);
  parallelForChunks(nChunks, threads, then, closure);
}

void parallelSessionRun(int threads, void (*body)(void *), void *closure) {
  int t = threads > 0 ? threads : omp_get_max_threads();
  if (t <= 1 || postingTeam || teamWorker || omp_in_parallel()) {
    body(closure);
    return;
  }
  // If the region gets fewer threads than t, the members that never come leave their shares
  // to the others.
  Team team(t);
  std::exception_ptr error;
#pragma omp parallel num_threads(t)
  {
    int member = omp_get_thread_num();
    if (member == 0) {
      postingTeam = &team;
      try {
        body(closure);
      } catch (...) {
        error = std::current_exception();
      }
      postingTeam = nullptr;
      team.dismiss();
    } else {
      teamWorker = true;
      team.serve(member);
      teamWorker = false;
    }
  }
  if (error)
    std::rethrow_exception(error);
}

int defaultThreadCount() { return omp_get_max_threads(); }

} // namespace vbox
