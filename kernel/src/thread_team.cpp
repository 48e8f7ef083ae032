// Fork-join over a fixed team.  A job is published under a new epoch; the
// parts are claimed from one word holding (epoch, next part) by
// compare-and-swap, so a claim made for an old epoch fails, and the caller
// claims parts too: if no helper is running (asleep, or its core taken by
// another process) the caller simply does every part, instead of spinning
// for a helper the scheduler may not run for milliseconds.  The caller
// returns when as many parts have finished as there are.  The sleep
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

// The claim word: epoch (32 bits), the job's part count (16), next part (16).
constexpr std::uint64_t claim_word(std::uint32_t epoch, std::uint32_t parts, std::uint32_t next) {
  return (static_cast<std::uint64_t>(epoch) << 32) | (static_cast<std::uint64_t>(parts) << 16) | next;
}

}  // namespace

// A transfer of a cache line between the cores costs ~0.25 us on the 2-vCPU
// EPYC machine, so lines written by one side and read by the other each job
// are kept apart: the job and its epoch (caller), the claim word and the
// finished count (both sides), each thread's failure slot (its owner).
struct ThreadTeam::Shared {
  // the job, written by the caller before it bumps the epoch; atomics since a
  // late helper may read them while the caller writes the next job (its
  // claim then fails on the epoch and it discards what it read)
  alignas(64) std::atomic<void (*)(void*, int)> call{nullptr};
  std::atomic<void*> context{nullptr};
  std::atomic<bool> stop{false};
  std::atomic<std::uint32_t> epoch{0};

  alignas(64) std::atomic<std::uint64_t> claim{0};  // (epoch, next part)
  alignas(64) std::atomic<int> finished{0};         // parts of this job done
  alignas(64) std::atomic<int> sleepers{0};         // helpers blocked (or about to block) on epoch
  std::atomic<std::int64_t> spin_limit_ns{2'000'000};  // a step of a large model, with margin
  int size = 1;

  // per thread: the first exception it caught in a job, with the part and
  // the job's epoch (a slot of an older epoch is stale)
  struct alignas(64) Failure {
    std::uint32_t epoch = 0;
    int part = -1;
    std::exception_ptr error;
  };
  std::unique_ptr<Failure[]> failures;
  std::vector<std::thread> helpers;

  // Claims and runs parts of job `e` until none is left or the job is over.
  // The job is read after a claim succeeds: the caller writes the next job
  // only once this part has finished, so what is read is job e.
  void run_parts_of(std::uint32_t e, int thread) {
    std::uint64_t word = claim.load(std::memory_order_acquire);
    for (;;) {
      if (static_cast<std::uint32_t>(word >> 32) != e) return;
      const std::uint32_t part = word & 0xffffu, count = (word >> 16) & 0xffffu;
      if (part >= count) return;
      if (!claim.compare_exchange_weak(word, word + 1, std::memory_order_acq_rel, std::memory_order_acquire)) continue;
      try {
        call.load(std::memory_order_relaxed)(context.load(std::memory_order_relaxed), static_cast<int>(part));
      } catch (...) {
        Failure& slot = failures[static_cast<std::size_t>(thread)];
        if (slot.epoch != e) slot = Failure{e, static_cast<int>(part), std::current_exception()};
      }
      finished.fetch_add(1, std::memory_order_acq_rel);
      word = claim.load(std::memory_order_acquire);
    }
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
      run_parts_of(seen, index);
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
  if (parts > 0xffff) throw std::invalid_argument("ThreadTeam::run: " + std::to_string(parts) + " parts; at most 65535");
  // the caller's epoch counter: the next job's number (0 is never a job)
  const std::uint32_t e = s.epoch.load(std::memory_order_relaxed) + 1;
  s.call.store(call, std::memory_order_relaxed);
  s.context.store(context, std::memory_order_relaxed);
  s.finished.store(0, std::memory_order_relaxed);
  s.claim.store(claim_word(e, static_cast<std::uint32_t>(parts), 0), std::memory_order_release);
  if (s.size > 1 && parts > 1) {
    s.epoch.store(e);  // seq_cst: publishes the job, orders the sleepers check
    if (s.sleepers.load() > 0) s.epoch.notify_all();
  } else {
    s.epoch.store(e, std::memory_order_relaxed);
  }
  s.run_parts_of(e, 0);
  while (s.finished.load(std::memory_order_acquire) != parts) cpu_relax();
  const Shared::Failure* first = nullptr;
  for (int t = 0; t < s.size; ++t) {
    const auto& f = s.failures[static_cast<std::size_t>(t)];
    if (f.epoch == e && (!first || f.part < first->part)) first = &f;
  }
  if (first) std::rethrow_exception(first->error);
}

}  // namespace motive
