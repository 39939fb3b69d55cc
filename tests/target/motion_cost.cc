// Instructions per trajectory-generator update on the Cortex-M7 (QEMU -icount shift=0): a
// report, not a test (docs/motion.md). Run: tests/target/qemu-m7 build/m7/tests/motion_cost_m7.elf
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "common/random.h"
#include "firmware/boards/mps2_an500/instruction_counter.h"
#include "firmware/core/motion/trajectory_generator.h"
#include "tests/support/minitest.h"

namespace {

using tactus::motion::Limits;
using Gen = tactus::motion::TrajectoryGenerator<3>;

constexpr int kMoves = 8, kUpdates = 400;
std::array<std::uint64_t, kMoves * kUpdates> used_by_update;  // static: no stack, no heap

void Report(const char* what, std::uint64_t total, std::uint64_t worst, int updates) {
  const std::size_t n = static_cast<std::size_t>(updates);
  const std::size_t at = n * 99 / 100;
  std::nth_element(used_by_update.begin(), used_by_update.begin() + static_cast<long>(at),
                   used_by_update.begin() + static_cast<long>(n));
  minitest::Write(what);
  minitest::Write(": mean ");
  minitest::WriteUnsigned(total / static_cast<std::uint64_t>(updates));
  minitest::Write(", p99 ");
  minitest::WriteUnsigned(used_by_update[at]);
  minitest::Write(", max ");
  minitest::WriteUnsigned(worst);
  minitest::Write(" instructions per 3-DoF update\n");
}

void Measure(const char* what, bool moving_start, bool replan) {
  Gen gen;
  static_cast<void>(
      gen.SetLimits({Limits{0.10, 0.5, 5.0}, Limits{0.08, 0.4, 4.0}, Limits{0.05, 0.3, 3.0}}));
  tactus::Random random(5);
  std::uint64_t total = 0, worst = 0;
  int updates = 0;
  for (int move = 0; move < kMoves; ++move) {
    Gen::State s;
    if (moving_start) s.velocity = Gen::Vec(0.02, -0.015, 0.01 * (move % 3 - 1));
    const Gen::Vec target(random.Uniform(-0.1, 0.1), random.Uniform(-0.1, 0.1),
                          random.Uniform(0, 0.1));
    for (int k = 0; k < kUpdates; ++k) {
      const std::uint64_t start = tactus::board::InstructionCount();
      const Gen::Step step = gen.ToPosition(s, target, 0.001);
      const std::uint64_t used = tactus::board::InstructionCount() - start;
      used_by_update[static_cast<std::size_t>(updates)] = used;
      total += used;
      worst = used > worst ? used : worst;
      ++updates;
      s = step.next;
      // A measured state (here: one ulp off the plan) is planned afresh every update.
      if (replan) s.position(0) = std::nextafter(s.position(0), 1.0);
    }
  }
  Report(what, total, worst, updates);
}

}  // namespace

int main(int, char**) {
  tactus::board::InstructionCounterStart();
  Measure("straight line from rest (phase synchronised), plan kept", false, false);
  Measure("from a moving start (time synchronised), plan kept", true, false);
  Measure("straight line from rest, re-planned every update", false, true);
  Measure("from a moving start, re-planned every update", true, true);
  return 0;
}
