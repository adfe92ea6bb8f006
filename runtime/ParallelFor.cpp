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
// thread 0 included, claims the loop's chunks one at a time: first from the front of its own
// share (the contiguous range schedule(static) gives it, so a chunk stays on the same thread
// from loop to loop), then from the backs of the others' shares. So a member that is slower
// (its vCPU shares a core with other work, or is paused by the host) or comes late hands the
// end of its share to the others, the chunk next to theirs, and the poster waits only for
// chunks already claimed (docs/performance.md "Shares taken from the back"). Which thread
// runs a chunk never changes a result (chunks write disjoint outputs).
//
// A chained loop (then(c) once first(needed(c)) .. first(c) are done) is one loop of 2 n tasks:
// each member runs the firsts it claims, each followed by its then where that is ready
// without waiting (the lower chunks it needs are the member's own: a chunk integrated right
// after its forces, as on one thread). Once no share has a first left, it runs the thens of
// its own firsts that were not ready, waiting for the other members' firsts they need. So
// both phases of a chunk stay on the thread (and core cache) that had its forces, and a
// member waits only where its chunks have lower neighbours that are not its own
// (docs/performance.md "Each thread's share chained on the team").
struct Team {
  // A share's ends for the loop's (first) tasks, each tagged with the loop it belongs to
  // (loop << 32 | chunk), so that a member still reading a finished loop's share cannot claim
  // a chunk of the next one: `front` is the owner's next chunk, `back` one past the last
  // chunk the others may take. Each on a line of its own: the owner and the others move them.
  struct Share {
    alignas(64) std::atomic<uint64_t> front{0};
    alignas(64) std::atomic<uint64_t> back{0};
  };
  // A chunk: the claim of its first (loop << 1, set by the poster; | 1 once claimed: so a
  // member still in a finished loop cannot claim the next loop's), and the number of the last
  // chained loop whose first(c) has finished.
  struct ChunkState {
    std::atomic<uint64_t> first{0};
    std::atomic<uint32_t> firstDoneIn{0};
  };
  // The chunk states of a loop of up to `capacity` chunks, and each member's list of the
  // thens it left for later (`capacity` entries from member * capacity).
  struct ChunkArrays {
    ChunkArrays(uint64_t chunks, int members)
        : capacity((chunks + 7) / 8 * 8), state(new ChunkState[capacity]),
          thensLeft(new uint64_t[capacity * static_cast<uint64_t>(members)]) {}
    const uint64_t capacity; // a multiple of 8 (64 bytes): two lists share at most one line
    std::unique_ptr<ChunkState[]> state;
    std::unique_ptr<uint64_t[]> thensLeft;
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
  // The loops' chunk arrays; larger ones replace the current ones, and the old ones stay
  // until the team ends, since a member still in a finished loop may read them.
  std::atomic<ChunkArrays *> chunks{nullptr};
  std::vector<std::unique_ptr<ChunkArrays>> chunkArrays;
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

  static bool claimFirst(ChunkState &chunk, uint32_t loop) {
    uint64_t unclaimed = uint64_t{loop} << 1;
    return chunk.first.compare_exchange_strong(unclaimed, unclaimed | 1);
  }

  // Claim the owner's next chunk of its share (loop `loop`, below `end`) into *chunk. The
  // front and the back each hand out each chunk at most once, and the chunk's own claim
  // decides between them: so once the owner meets a chunk taken from the back, the rest of
  // the share was taken from the back too, and it stops.
  bool claimFront(int owner, uint32_t loop, uint64_t end, ChunkState *cs, uint64_t *chunk) {
    std::atomic<uint64_t> &front = shares[owner].front;
    uint64_t w = front.load();
    while (static_cast<uint32_t>(w >> 32) == loop && (w & kChunkMask) < end)
      if (front.compare_exchange_weak(w, w + 1)) {
        *chunk = w & kChunkMask;
        return claimFirst(cs[*chunk], loop);
      }
    return false;
  }

  // Claim the last chunk of `owner`'s share not handed out yet (loop `loop`, not below
  // `begin`) into *chunk; stops where the owner's front has come.
  bool claimBack(int owner, uint32_t loop, uint64_t begin, ChunkState *cs, uint64_t *chunk) {
    std::atomic<uint64_t> &back = shares[owner].back;
    uint64_t w = back.load();
    while (static_cast<uint32_t>(w >> 32) == loop && (w & kChunkMask) > begin)
      if (back.compare_exchange_weak(w, w - 1)) {
        *chunk = (w & kChunkMask) - 1;
        return claimFirst(cs[*chunk], loop);
      }
    return false;
  }

  // Claim a chunk of another member's share from its back, the share below the member's
  // first (its chunks are the ones a chained loop's thens wait for).
  bool claimOthers(uint32_t loop, uint64_t n, int member, ChunkState *cs, uint64_t *chunk) {
    for (int k = 1; k < size; ++k) {
      const int owner = (member + size - k) % size;
      if (claimBack(owner, loop, shareBegin(n, owner), cs, chunk))
        return true;
    }
    return false;
  }

  // Run chunks of loop `loop` (n chunks) until no share has one left. A chunk's task and
  // closure are read only after it was claimed: the poster cannot post the next loop before
  // that chunk is done.
  // The member counts its chunks once, at the end: one write to the shared counter per loop.
  void work(uint32_t loop, uint64_t n, int member) {
    ChunkState *cs = chunks.load()->state.get();
    uint32_t ran = 0;
    uint64_t c;
    while (claimFront(member, loop, shareBegin(n, member + 1), cs, &c)) {
      failure.run(task, closure, c);
      ++ran;
    }
    while (claimOthers(loop, n, member, cs, &c)) {
      failure.run(task, closure, c);
      ++ran;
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

  // Whether first(d) of loop `loop` is done for every d from *from to c; *from moves past
  // those found done. Read only while holding an unfinished task of the loop.
  static bool firstsDone(ChunkState *cs, uint32_t loop, uint64_t *from, uint64_t c) {
    while (*from <= c && cs[*from].firstDoneIn.load() == loop)
      ++*from;
    return *from > c;
  }

  // first(c), claimed by the caller, then then(c) if the firsts that needs are done. Neither
  // ever waits. Returns whether then(c) is left for later.
  bool runFirst(uint32_t loop, uint64_t c, ChunkState *cs, uint32_t &ran) {
    failure.run(task, closure, c); // a first that threw counts as done: the loop rethrows
    cs[c].firstDoneIn.store(loop);
    firstDone.notify();
    ++ran;
    uint64_t from = lowestNeeded(c);
    if (!firstsDone(cs, loop, &from, c))
      return true;
    failure.run(then, closure, c);
    ++ran;
    return false;
  }

  // A chained loop: the firsts of the member's share from its front, then the others' from
  // their backs (each with its then if that is ready at once), then the thens left of the
  // firsts the member ran, each once the firsts it needs are done. Every first is run by one
  // member, which also runs its then: so each then is run, and a member waits only for firsts
  // already claimed, which never wait.
  void workChained(uint32_t loop, uint64_t n, int member, PollWindow &window) {
    ChunkArrays *arrays = chunks.load();
    ChunkState *cs = arrays->state.get();
    uint64_t *left = arrays->thensLeft.get() + static_cast<uint64_t>(member) * arrays->capacity;
    uint64_t nLeft = 0;
    uint32_t ran = 0;
    uint64_t c;
    while (claimFront(member, loop, shareBegin(n, member + 1), cs, &c))
      if (runFirst(loop, c, cs, ran))
        left[nLeft++] = c;
    while (claimOthers(loop, n, member, cs, &c))
      if (runFirst(loop, c, cs, ran))
        left[nLeft++] = c;
    // In chunk order, as on one thread.
    std::sort(left, left + nLeft);
    for (uint64_t k = 0; k < nLeft; ++k) {
      const uint64_t d = left[k];
      uint64_t from = lowestNeeded(d);
      firstDone.waitUntil(window, [&] { return firstsDone(cs, loop, &from, d); });
      failure.run(then, closure, d);
      ++ran;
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
    if (chunkArrays.empty() || n > chunkArrays.back()->capacity) {
      const uint64_t capacity = chunkArrays.empty() ? 0 : chunkArrays.back()->capacity;
      chunkArrays.emplace_back(new ChunkArrays(std::max(n, 2 * capacity), size));
      chunks.store(chunkArrays.back().get());
    }
    ChunkState *cs = chunks.load()->state.get();
    for (uint64_t k = 0; k < n; ++k)
      cs[k].first.store(uint64_t{loop} << 1);
    for (int m = 0; m < size; ++m) {
      shares[m].front.store(uint64_t{loop} << 32 | shareBegin(n, m));
      shares[m].back.store(uint64_t{loop} << 32 | shareBegin(n, m + 1));
    }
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
