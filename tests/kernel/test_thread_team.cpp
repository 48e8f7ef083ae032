// ThreadTeam: every part runs once, on whichever thread is free, exceptions
// come back from the lowest failing part, and helpers that went to sleep
// wake for new jobs.
#include "motive/kernel/thread_team.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

namespace motive {
namespace {

TEST(ThreadTeam, RunsEveryPartOnce) {
  for (int threads : {1, 2, 3}) {
    ThreadTeam team(threads);
    EXPECT_EQ(team.size(), threads);
    for (int parts : {0, 1, 2, 5, 64, 1024}) {
      std::vector<std::atomic<int>> runs(static_cast<std::size_t>(parts));
      team.run(parts, [&](int i) { runs[i].fetch_add(1); });
      for (int i = 0; i < parts; ++i) EXPECT_EQ(runs[i].load(), 1) << threads << " threads, part " << i;
    }
  }
}

// Part 0 waits for part 2: with parts claimed as threads come free, the
// thread not held by part 0 runs 1 and 2 (a fixed assignment of part i to
// thread i % 2 would give the caller parts 0 and 2, and hang).
TEST(ThreadTeam, PartsGoToWhicheverThreadIsFree) {
  ThreadTeam team(2);
  for (int job = 0; job < 200; ++job) {
    std::atomic<bool> part2_done{false};
    team.run(3, [&](int i) {
      if (i == 0)
        while (!part2_done.load()) std::this_thread::yield();
      if (i == 2) part2_done.store(true);
    });
    ASSERT_TRUE(part2_done.load());
  }
}

TEST(ThreadTeam, ManyShortJobsSumExactly) {
  ThreadTeam team(2);
  long sums[2] = {0, 0};
  for (int job = 0; job < 20000; ++job) team.run(2, [&](int i) { sums[i] += job; });
  const long expected = 20000L * 19999L / 2;
  EXPECT_EQ(sums[0], expected);
  EXPECT_EQ(sums[1], expected);
}

TEST(ThreadTeam, RethrowsTheLowestFailingPartAfterAllParts) {
  ThreadTeam team(2);
  std::atomic<int> finished{0};
  try {
    team.run(4, [&](int i) {
      if (i == 1 || i == 2) throw std::runtime_error("part " + std::to_string(i));
      finished.fetch_add(1);
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "part 1");
  }
  EXPECT_EQ(finished.load(), 2);
  // the team is usable afterwards
  std::atomic<int> runs{0};
  team.run(2, [&](int) { runs.fetch_add(1); });
  EXPECT_EQ(runs.load(), 2);
}

TEST(ThreadTeam, SleepingHelpersWakeForTheNextJob) {
  ThreadTeam team(2);
  team.set_spin_limit_us(0);  // helpers sleep as soon as they are idle
  for (int job = 0; job < 50; ++job) {
    std::this_thread::sleep_for(std::chrono::microseconds(200));
    std::atomic<int> runs{0};
    team.run(2, [&](int) { runs.fetch_add(1); });
    ASSERT_EQ(runs.load(), 2) << "job " << job;
  }
}

TEST(ThreadTeam, RefusesAnUnreasonableSize) {
  EXPECT_THROW(ThreadTeam(0), std::invalid_argument);
  EXPECT_THROW(ThreadTeam(1000), std::invalid_argument);
  ThreadTeam team(2);
  EXPECT_THROW(team.run(2000, [](int) {}), std::invalid_argument);
}

}  // namespace
}  // namespace motive
