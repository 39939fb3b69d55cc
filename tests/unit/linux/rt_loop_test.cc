// The real-time loop's bookkeeping: it runs the cycles asked for, counts an overrun when a
// step outlasts its period, and says what it could not apply. Nothing here asserts how
// fast this machine is: only counts and consistency.
#include "hal/linux/rt_loop.h"

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <string>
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

// kB of this process's locked memory (VmLck in /proc/self/status); -1 if not found.
[[maybe_unused]] long LockedKb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmLck:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;
}

// The loop's memory locking: locked after Setup where the kernel allows it (root, or
// CAP_IPC_LOCK, or a large enough 'ulimit -l'), with the stack prefaulted into it, and
// unlocked by Restore; refused, a warning that names the fix.
TEST(RtLoop, LocksItsMemoryWhereAllowedAndUnlocksItOnRestore) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  GTEST_SKIP() << "the sanitizers' shadow memory cannot be locked";
#else
  ASSERT_EQ(LockedKb(), 0);
  RtLoop loop;
  RtLoopConfig c;
  c.priority = 0;  // normal scheduling: only the memory is under test
  c.prefault_stack_bytes = 128 * 1024;
  const std::string warnings = loop.Setup(c);
  if (warnings.find("mlockall refused") != std::string::npos) {
    EXPECT_NE(warnings.find("ulimit -l"), std::string::npos);
    EXPECT_EQ(LockedKb(), 0);
  } else {
    EXPECT_GE(LockedKb(), 128);  // at least the prefaulted stack
  }
  loop.Restore();
  EXPECT_EQ(LockedKb(), 0);
#endif
}

}  // namespace
}  // namespace tactus::hal
