// Fork-join over a fixed team.  A job is published as one word (epoch, part
// count); each part has a flag holding the epoch of its last claim, and a
// thread claims a part by compare-and-swap of that flag to the job's epoch,
// its own parts (i, i + size, ...) first, then any left: part i stays on the
// same thread from job to job while all threads run (its data stays in that
// core's cache), and if a helper is not running (asleep, or its core taken
// by another process) the caller does its parts too instead of spinning for
// a helper the scheduler may not run for milliseconds.  A helper that wakes
// for a job already done finds every flag of it claimed.  The caller returns
// when as many parts have finished as there are.  The sleep
// hand-shake is the store-load (Dekker) pattern on sequentially consistent
// atomics: a helper announces itself in `sleepers` before its last look at
// the epoch, the caller bumps the epoch before looking at `sleepers`.
#include "motive/kernel/thread_team.h"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <exception>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace motive {

namespace {

inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#elif defined(__aarch64__)
  asm volatile("yield");
#endif
}

using Clock = std::chrono::steady_clock;

constexpr int kMaxParts = 1024;

}  // namespace

// A transfer of a cache line between the cores costs ~0.25 us on the 2-vCPU
// EPYC machine, so lines written by one side and read by the other each job
// are kept apart: the job and its epoch (caller), each part's claim flag,
// the finished count, each thread's failure slot (its owner).
struct ThreadTeam::Shared {
  // the job, written by the caller before it bumps the epoch; atomics since a
  // late helper may read them while the caller writes the next job (its
  // claims then fail: every part of a finished job is claimed)
  alignas(64) std::atomic<void (*)(void*, int)> call{nullptr};
  std::atomic<void*> context{nullptr};
  std::atomic<bool> stop{false};
  std::atomic<std::uint64_t> job{0};      // (epoch << 32) | parts
  std::atomic<std::uint32_t> epoch{0};    // the job's epoch alone, to wait on

  struct alignas(64) PartFlag {
    std::atomic<std::uint32_t> claimed{0};  // epoch of the part's last claim
  };
  std::unique_ptr<PartFlag[]> flags = std::make_unique<PartFlag[]>(kMaxParts);
  alignas(64) std::atomic<int> finished{0};  // parts of this job done
  alignas(64) std::atomic<int> sleepers{0};         // helpers blocked (or about to block) on epoch
  std::atomic<std::int64_t> spin_limit_ns{2'000'000};  // a step of a large model, with margin
  int size = 1;

  // per thread: the exception of the lowest part it ran that threw, with the part and
  // the job's epoch (a slot of an older epoch is stale)
  struct alignas(64) Failure {
    std::uint32_t epoch = 0;
    int part = -1;
    std::exception_ptr error;
  };
  std::unique_ptr<Failure[]> failures;
  std::vector<std::thread> helpers;

  // Claims part i of job e; false if it was claimed for e already, or for a
  // later job (a thread still finishing its loop over an old job must not
  // take a part of the next; epochs compare modulo 2^32).
  bool claim(int i, std::uint32_t e) {
    std::uint32_t v = flags[i].claimed.load(std::memory_order_relaxed);
    while (static_cast<std::int32_t>(e - v) > 0) {
      if (flags[i].claimed.compare_exchange_weak(v, e, std::memory_order_acq_rel, std::memory_order_relaxed)) return true;
    }
    return false;
  }

  // Runs part i of job e; the job is read after the claim: the caller writes
  // the next job only once every part of this one has finished.
  void run_part(int i, std::uint32_t e, int thread) {
    try {
      call.load(std::memory_order_relaxed)(context.load(std::memory_order_relaxed), i);
    } catch (...) {
      Failure& slot = failures[static_cast<std::size_t>(thread)];
      if (slot.epoch != e || i < slot.part) slot = Failure{e, i, std::current_exception()};
    }
    finished.fetch_add(1, std::memory_order_acq_rel);
  }

  // The parts of the job in `word` this thread can claim: its own first.
  void run_parts_of(std::uint64_t word, int thread) {
    const auto e = static_cast<std::uint32_t>(word >> 32);
    const int n = static_cast<int>(word & 0xffffffffu);
    for (int i = thread; i < n; i += size)
      if (claim(i, e)) run_part(i, e, thread);
    for (int i = 0; i < n; ++i)
      if (i % size != thread && claim(i, e)) run_part(i, e, thread);
  }

  std::uint32_t wait_for_job(std::uint32_t seen) {
    // Spin with pause (a job is usually a few microseconds away), then spin
    // yielding the core to anything else runnable (a TBB worker), then sleep.
    auto start = Clock::now();
    const std::int64_t limit = spin_limit_ns.load(std::memory_order_relaxed);
    for (unsigned n = 1;; ++n) {
      const std::uint32_t e = epoch.load(std::memory_order_acquire);
      if (e != seen) return e;
      cpu_relax();
      if (n % 256 != 0) continue;
      const std::int64_t waited =
          std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - start).count();
      if (waited < limit / 4) continue;
      if (waited < limit) {
        std::this_thread::yield();
        continue;
      }
      sleepers.fetch_add(1);
      if (epoch.load() == seen) epoch.wait(seen);
      sleepers.fetch_sub(1);
      start = Clock::now();
    }
  }

  void helper_loop(int index) {
    std::uint32_t seen = 0;
    for (;;) {
      seen = wait_for_job(seen);
      if (stop.load(std::memory_order_acquire)) return;
      run_parts_of(job.load(std::memory_order_acquire), index);
    }
  }
};

ThreadTeam::ThreadTeam(int threads) : shared_(std::make_unique<Shared>()) {
  if (threads < 1 || threads > 256)
    throw std::invalid_argument("ThreadTeam: " + std::to_string(threads) + " threads; expected 1 to 256");
  Shared& s = *shared_;
  s.size = threads;
  s.failures = std::make_unique<Shared::Failure[]>(static_cast<std::size_t>(threads));
  s.helpers.reserve(static_cast<std::size_t>(threads - 1));
  for (int i = 1; i < threads; ++i) s.helpers.emplace_back([&s, i] { s.helper_loop(i); });
}

ThreadTeam::~ThreadTeam() {
  Shared& s = *shared_;
  if (s.helpers.empty()) return;
  s.stop.store(true, std::memory_order_release);
  s.epoch.fetch_add(1);
  s.epoch.notify_all();
  for (std::thread& t : s.helpers) t.join();
}

int ThreadTeam::size() const { return shared_->size; }

void ThreadTeam::set_spin_limit_us(double microseconds) {
  shared_->spin_limit_ns.store(static_cast<std::int64_t>(microseconds * 1e3), std::memory_order_relaxed);
}

void ThreadTeam::run_parts(int parts, void (*call)(void*, int), void* context) {
  Shared& s = *shared_;
  if (parts <= 0) return;
  if (parts > kMaxParts)
    throw std::invalid_argument("ThreadTeam::run: " + std::to_string(parts) + " parts; at most " +
                                std::to_string(kMaxParts));
  // the caller's epoch counter: the next job's number (0 is never a job)
  const std::uint32_t e = s.epoch.load(std::memory_order_relaxed) + 1;
  s.call.store(call, std::memory_order_relaxed);
  s.context.store(context, std::memory_order_relaxed);
  s.finished.store(0, std::memory_order_relaxed);
  const std::uint64_t word = (static_cast<std::uint64_t>(e) << 32) | static_cast<std::uint32_t>(parts);
  s.job.store(word, std::memory_order_release);
  if (s.size > 1 && parts > 1) {
    s.epoch.store(e);  // seq_cst: publishes the job, orders the sleepers check
    if (s.sleepers.load() > 0) s.epoch.notify_all();
  } else {
    s.epoch.store(e, std::memory_order_relaxed);
  }
  s.run_parts_of(word, 0);
  while (s.finished.load(std::memory_order_acquire) != parts) cpu_relax();
  const Shared::Failure* first = nullptr;
  for (int t = 0; t < s.size; ++t) {
    const auto& f = s.failures[static_cast<std::size_t>(t)];
    if (f.epoch == e && (!first || f.part < first->part)) first = &f;
  }
  if (first) std::rethrow_exception(first->error);
}

}  // namespace motive
