// An instruction counter built on SysTick. Under `qemu-system-arm -icount shift=0`
// QEMU's virtual clock advances exactly 1 ns per executed instruction, and SysTick
// counts that clock at the board's core frequency, so ticks convert to instructions
// exactly and repeatably. On silicon the same counter measures core cycles instead.
// It is a proxy for cost, not WCET: QEMU models no caches and no flash wait states.
#pragma once

#include <cstdint>

namespace tactus::board {

// The clock QEMU 7.2 feeds mps2-an500's SysTick: 25 MHz, checked against loops of a known
// instruction count by tests/target/instruction_counter_test.cc (ctest m7.instruction_counter).
inline constexpr std::uint32_t kCoreClockHz = 25'000'000;
// Instructions per SysTick tick under -icount shift=0 (1 instruction per ns).
inline constexpr std::uint32_t kInstructionsPerTick = 1'000'000'000 / kCoreClockHz;

void InstructionCounterStart();
// Instructions (under QEMU -icount shift=0) since InstructionCounterStart, with a
// resolution of kInstructionsPerTick.
std::uint64_t InstructionCount();

}  // namespace tactus::board
