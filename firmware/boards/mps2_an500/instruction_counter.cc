#include "firmware/boards/mps2_an500/instruction_counter.h"

namespace tactus::board {
namespace {

struct SysTickRegisters {
  volatile std::uint32_t csr;
  volatile std::uint32_t rvr;
  volatile std::uint32_t cvr;
  volatile std::uint32_t calib;
};

SysTickRegisters& SysTick() { return *reinterpret_cast<SysTickRegisters*>(0xE000E010u); }

constexpr std::uint32_t kReload = 0x00FFFFFFu;  // 24-bit down-counter
constexpr std::uint32_t kCsrEnable = 1u << 0;
constexpr std::uint32_t kCsrTickInterrupt = 1u << 1;
constexpr std::uint32_t kCsrCoreClock = 1u << 2;

volatile std::uint32_t g_wraps = 0;

}  // namespace

void InstructionCounterStart() {
  SysTick().csr = 0;
  g_wraps = 0;
  SysTick().rvr = kReload;
  SysTick().cvr = 0;  // any write clears the count and COUNTFLAG
  SysTick().csr = kCsrEnable | kCsrTickInterrupt | kCsrCoreClock;
  // The counter reads 0 until the first tick loads the reload value.
  while (SysTick().cvr == 0) {
  }
}

std::uint64_t InstructionCount() {
  // Read wraps, counter, wraps again: a wrap between the reads is caught and retried.
  for (;;) {
    const std::uint32_t wraps_before = g_wraps;
    const std::uint32_t value = SysTick().cvr;
    if (g_wraps == wraps_before) {
      // The wrap interrupt fires on the 1 -> 0 step; the reload follows one tick later,
      // so a 0 read after the interrupt is the last tick of the wrapped period.
      const std::uint64_t period_start = static_cast<std::uint64_t>(wraps_before) * (kReload + 1u);
      const std::uint64_t ticks = value == 0 ? period_start - 1u : period_start + (kReload - value);
      return ticks * kInstructionsPerTick;
    }
  }
}

}  // namespace tactus::board

extern "C" void tactus_systick_handler() { tactus::board::g_wraps = tactus::board::g_wraps + 1; }
