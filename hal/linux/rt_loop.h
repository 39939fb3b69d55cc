// A periodic real-time loop on Linux: SCHED_FIFO, memory locked (mlockall) and the stack
// prefaulted so no page fault lands in a cycle, absolute-deadline sleeps (clock_nanosleep
// on CLOCK_MONOTONIC), and figures for every run: cycles, overruns, wake-up lateness and
// work time. Where the kernel refuses real-time scheduling (no root, no CAP_SYS_NICE, no
// rtprio limit) it runs anyway with normal scheduling and says so.
#pragma once

#include <cstdint>
#include <string>

namespace tactus::hal {

struct RtLoopConfig {
  std::uint64_t period_ns = 1'000'000;  // 1 kHz
  int priority = 80;                    // SCHED_FIFO 1..99
  bool lock_memory = true;              // mlockall(MCL_CURRENT | MCL_FUTURE)
  std::size_t prefault_stack_bytes = 256 * 1024;
};

struct RtLoopStats {
  std::uint64_t cycles = 0;
  std::uint64_t overruns = 0;     // cycles whose work ran past the next deadline
  std::uint64_t max_late_ns = 0;  // wake-up after the deadline, worst
  double mean_late_ns = 0.0;
  std::uint64_t max_work_ns = 0;  // the step itself, worst
};

class RtLoop {
 public:
  // Applies what it can; returns the warnings, one per line, "" when everything applied.
  std::string Setup(const RtLoopConfig& config);
  bool realtime() const { return realtime_; }
  // Back to normal scheduling (and memory unlocked) for the calling thread.
  void Restore();

  // Calls step(cycle) once per period until it returns false or max_cycles have run. After
  // an overrun the next deadline is the next period boundary after now (missed cycles are
  // not run late in a burst).
  template <typename Step>
  void Run(Step&& step, std::uint64_t max_cycles) {
    Begin();
    for (std::uint64_t i = 0; i < max_cycles; ++i) {
      WaitForDeadline();
      const std::uint64_t start = Now();
      const bool more = step(i);
      EndCycle(start);
      if (!more) break;
    }
  }
  const RtLoopStats& stats() const { return stats_; }
  // One line for logs: "1000 cycles at 1.000 ms, 0 overruns, late max 55 us mean 12 us, ..."
  std::string Summary() const;

 private:
  static std::uint64_t Now();
  void Begin();
  void WaitForDeadline();
  void EndCycle(std::uint64_t start_ns);

  RtLoopConfig config_;
  bool realtime_ = false;
  bool locked_ = false;
  std::uint64_t deadline_ns_ = 0;
  double late_sum_ns_ = 0.0;
  RtLoopStats stats_;
};

}  // namespace tactus::hal
