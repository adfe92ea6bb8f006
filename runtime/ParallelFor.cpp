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
#include <climits>
#include <chrono>
#include <exception>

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
};

// The team of one parallel session: thread 0 (the caller) posts loops, threads 1.. run their
// share of every loop. `start` counts posted loops, `finished` the workers done with the
// current one.
struct Team {
  int size = 1;
  WaitWord start, finished;
  void (*task)(void *, uint64_t) = nullptr;
  void *closure = nullptr;
  uint64_t nChunks = 0;
  bool quit = false;
  PollWindow posterWindow; // thread 0's, for the end of its loops

  // Thread `member`'s contiguous share of the chunks, as OpenMP's schedule(static) gives it.
  void runShare(int member) {
    uint64_t n = nChunks, t = static_cast<uint64_t>(size), m = static_cast<uint64_t>(member);
    uint64_t begin = n * m / t, end = n * (m + 1) / t;
    for (uint64_t c = begin; c < end; ++c)
      task(closure, c);
  }

  void post(void (*f)(void *, uint64_t), void *c, uint64_t n) {
    task = f;
    closure = c;
    nChunks = n;
    finished.value.store(0);
    start.value.fetch_add(1);
    start.wake();
    runShare(0);
    const uint32_t workers = static_cast<uint32_t>(size - 1);
    finished.waitUntil(posterWindow, [&] { return finished.value.load() == workers; });
  }

  void serve(int member) {
    uint32_t done = 0;
    PollWindow window;
    for (;;) {
      start.waitUntil(window, [&] { return start.value.load() != done; });
      done = start.value.load();
      if (quit)
        return;
      runShare(member);
      finished.value.fetch_add(1);
      finished.wake();
    }
  }

  void dismiss() {
    quit = true;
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
    postingTeam->post(task, closure, nChunks);
    return;
  }
  if (threads == 1 || n <= 1 || teamWorker) {
    for (int64_t c = 0; c < n; ++c)
      task(closure, static_cast<uint64_t>(c));
    return;
  }
  int t = threads > 0 ? threads : omp_get_max_threads();
#pragma omp parallel for schedule(static) num_threads(t)
  for (int64_t c = 0; c < n; ++c)
    task(closure, static_cast<uint64_t>(c));
}

void parallelSessionRun(int threads, void (*body)(void *), void *closure) {
  int t = threads > 0 ? threads : omp_get_max_threads();
  if (t <= 1 || postingTeam || teamWorker || omp_in_parallel()) {
    body(closure);
    return;
  }
  Team team;
  std::exception_ptr error;
#pragma omp parallel num_threads(t)
  {
    int member = omp_get_thread_num();
    if (member == 0) {
      team.size = omp_get_num_threads();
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
