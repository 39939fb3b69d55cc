// The real-time loop's bookkeeping: it runs the cycles asked for, counts an overrun when a
// step outlasts its period, and says what it could not apply. Nothing here asserts how
// fast this machine is: only counts and consistency.
#include "hal/linux/rt_loop.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

namespace tactus::hal {
namespace {

TEST(RtLoop, RunsItsCyclesAndCountsAnOverrun) {
  RtLoop loop;
  RtLoopConfig c;
  c.priority = 1;
  c.lock_memory = false;  // the sanitizers' shadow memory cannot be locked
  const std::string warnings = loop.Setup(c);
  EXPECT_EQ(loop.realtime(), warnings.find("SCHED_FIFO refused") == std::string::npos);
  int calls = 0;
  loop.Run(
      [&](std::uint64_t cycle) {
        ++calls;
        if (cycle == 20) std::this_thread::sleep_for(std::chrono::milliseconds(5));
        return true;
      },
      50);
  loop.Restore();
  EXPECT_EQ(calls, 50);
  EXPECT_EQ(loop.stats().cycles, 50u);
  EXPECT_GE(loop.stats().overruns, 1u);  // the 5 ms step in a 1 ms period
  EXPECT_GE(loop.stats().max_work_ns, 5'000'000u);
  EXPECT_LE(double(loop.stats().mean_late_ns), double(loop.stats().max_late_ns));
  EXPECT_NE(loop.Summary().find("50 cycles at 1.000 ms"), std::string::npos);
  EXPECT_FALSE(loop.realtime());
}

TEST(RtLoop, StopsWhenTheStepSaysSoAndRefusesABadPriority) {
  RtLoop loop;
  RtLoopConfig c;
  c.priority = 0;
  c.lock_memory = false;
  EXPECT_NE(loop.Setup(c).find("priority must be 1..99"), std::string::npos);
  EXPECT_FALSE(loop.realtime());
  int calls = 0;
  loop.Run([&](std::uint64_t) { return ++calls < 3; }, 100);
  EXPECT_EQ(calls, 3);
  EXPECT_EQ(loop.stats().cycles, 3u);
}

}  // namespace
}  // namespace tactus::hal
