#include "hal/linux/rt_loop.h"

#include <sched.h>
#include <sys/mman.h>
#include <time.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace tactus::hal {
namespace {

// Touches `bytes` of stack so its pages are mapped (and, with mlockall, locked) up front.
__attribute__((noinline)) void PrefaultStack(std::size_t bytes) {
  unsigned char page[4096];
  std::memset(page, 0, sizeof page);
  asm volatile("" : : "r"(page) : "memory");  // the writes stay
  if (bytes > sizeof page) PrefaultStack(bytes - sizeof page);
}

}  // namespace

std::uint64_t RtLoop::Now() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1'000'000'000ULL +
         static_cast<std::uint64_t>(ts.tv_nsec);
}

std::string RtLoop::Setup(const RtLoopConfig& config) {
  config_ = config;
  std::string warnings;
  if (config.period_ns == 0) config_.period_ns = 1'000'000;
  if (config.lock_memory) {
    if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
      locked_ = true;
    } else {
      warnings += "mlockall refused (";
      warnings += std::strerror(errno);
      warnings +=
          "): page faults may land in a cycle; raise 'ulimit -l' or run with CAP_IPC_LOCK\n";
    }
  }
  PrefaultStack(config.prefault_stack_bytes);
  sched_param p{};
  p.sched_priority = config.priority;
  if (config.priority < 1 || config.priority > 99) {
    warnings += "real-time priority must be 1..99: running with normal scheduling\n";
  } else if (sched_setscheduler(0, SCHED_FIFO, &p) == 0) {
    realtime_ = true;
  } else {
    warnings += "SCHED_FIFO refused (";
    warnings += std::strerror(errno);
    warnings +=
        "): running with normal scheduling, expect jitter; run as root, or grant "
        "CAP_SYS_NICE or an rtprio limit (/etc/security/limits.conf)\n";
  }
  return warnings;
}

void RtLoop::Restore() {
  if (realtime_) {
    sched_param p{};
    p.sched_priority = 0;
    sched_setscheduler(0, SCHED_OTHER, &p);
    realtime_ = false;
  }
  if (locked_) {
    munlockall();
    locked_ = false;
  }
}

void RtLoop::Begin() {
  stats_ = RtLoopStats{};
  late_sum_ns_ = 0.0;
  deadline_ns_ = Now() + config_.period_ns;
}

void RtLoop::WaitForDeadline() {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(deadline_ns_ / 1'000'000'000ULL);
  ts.tv_nsec = static_cast<long>(deadline_ns_ % 1'000'000'000ULL);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
  const std::uint64_t now = Now();
  const std::uint64_t late = now > deadline_ns_ ? now - deadline_ns_ : 0;
  if (late > stats_.max_late_ns) stats_.max_late_ns = late;
  late_sum_ns_ += double(late);
}

void RtLoop::EndCycle(std::uint64_t start_ns) {
  const std::uint64_t end = Now();
  const std::uint64_t work = end - start_ns;
  if (work > stats_.max_work_ns) stats_.max_work_ns = work;
  ++stats_.cycles;
  stats_.mean_late_ns = late_sum_ns_ / double(stats_.cycles);
  deadline_ns_ += config_.period_ns;
  if (end >= deadline_ns_) {
    ++stats_.overruns;
    // Skip to the next boundary after now.
    const std::uint64_t behind = (end - deadline_ns_) / config_.period_ns + 1;
    deadline_ns_ += behind * config_.period_ns;
  }
}

std::string RtLoop::Summary() const {
  char line[200];
  std::snprintf(line, sizeof line,
                "%llu cycles at %.3f ms, %llu overruns, late max %.0f us mean %.0f us, work max "
                "%.0f us, %s",
                static_cast<unsigned long long>(stats_.cycles), double(config_.period_ns) * 1e-6,
                static_cast<unsigned long long>(stats_.overruns), double(stats_.max_late_ns) * 1e-3,
                stats_.mean_late_ns * 1e-3, double(stats_.max_work_ns) * 1e-3,
                realtime_ ? "SCHED_FIFO" : "normal scheduling");
  return line;
}

}  // namespace tactus::hal
