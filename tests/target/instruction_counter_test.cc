// The SysTick instruction counter against loops of a known instruction count: under
// -icount shift=0 it must read 2 instructions per iteration of `subs; bne`, which holds
// only if kCoreClockHz is the clock QEMU really gives SysTick (25 MHz on mps2-an500;
// assuming 50 MHz reads exactly half).
#include "firmware/boards/mps2_an500/instruction_counter.h"

#include "tests/support/test.h"

namespace tactus::board {
namespace {

std::uint64_t CountLoop(std::uint32_t iterations) {
  const std::uint64_t start = InstructionCount();
  asm volatile(
      "mov r0, %0\n"
      "1: subs r0, #1\n"
      "bne 1b\n" ::"r"(iterations)
      : "r0", "cc");
  return InstructionCount() - start;
}

TEST(InstructionCounter, CountsLoopsOfKnownLength) {
  InstructionCounterStart();
  // 2^20 and 2^26 iterations: the second crosses 24-bit SysTick wraps (16.7M ticks).
  const std::uint32_t lengths[] = {1u << 20, 1u << 26};
  for (std::uint32_t iterations : lengths) {
    const std::uint64_t expected = 2ull * iterations;
    const std::uint64_t measured = CountLoop(iterations);
    // Set-up instructions and the 40-instruction tick: within two ticks.
    EXPECT_GE(measured + 80u, expected);
    EXPECT_LE(measured, expected + 80u);
  }
}

}  // namespace
}  // namespace tactus::board
