// A small fixed team of threads for parallel work that lasts microseconds.
//
// The kernel's step splits into pieces of 2-10 us (the two halves of the
// factorization, of the triangular solves).  TBB puts idle workers to sleep,
// and waking one was measured at ~7 us on the 2-core machine, longer than
// the piece; so the helpers of a team spin between jobs, for a bounded time
// (spin_limit), and only then sleep on a futex.  The team is for the
// integrator's short fixed splits; long or irregular loops (contact pairs,
// soil nodes) stay with TBB.
//
// Results never depend on the team's size: a job is split into a fixed
// number of parts, each part touches its own data, and with fewer threads
// than parts a thread runs several parts one after the other.
#pragma once

#include <memory>
#include <type_traits>

namespace motive {

class ThreadTeam {
 public:
  // threads >= 1: the calling thread plus threads - 1 helpers.  Throws
  // std::invalid_argument outside 1..256.
  explicit ThreadTeam(int threads);
  ~ThreadTeam();
  ThreadTeam(const ThreadTeam&) = delete;
  ThreadTeam& operator=(const ThreadTeam&) = delete;

  int size() const;

  // Calls part(i) for i = 0 .. parts-1 (at most 1024) and returns when all
  // have returned.  Thread t (0: the caller) takes parts t, t + size(), ...
  // while all threads run, and any thread takes what another has not begun
  // (a caller whose helpers are not running does them all), so a part must
  // not depend on the thread that runs it.  An
  // exception from a part is rethrown here (the lowest part's, if several
  // threw) after all parts end.  Not reentrant: a part must not call run()
  // on the same team.
  template <class F>
  void run(int parts, F&& part) {
    using Part = std::remove_reference_t<F>;
    run_parts(parts, [](void* f, int i) { (*static_cast<Part*>(f))(i); }, const_cast<void*>(static_cast<const void*>(&part)));
  }

  // How long a helper keeps spinning after a job before it sleeps.
  void set_spin_limit_us(double microseconds);

 private:
  void run_parts(int parts, void (*call)(void*, int), void* context);
  struct Shared;
  std::unique_ptr<Shared> shared_;
};

}  // namespace motive
