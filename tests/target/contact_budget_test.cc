// Instruction budgets of the contact solvers on the Cortex-M7 (QEMU -icount shift=0,
// where the SysTick counter converts exactly to instructions). The counts are
// deterministic, so the budget is a regression test, not a timing test.
#include "firmware/boards/mps2_an500/instruction_counter.h"
#include "firmware/core/contact/fusion_solver.h"
#include "firmware/core/contact/paper_rule.h"
#include "firmware/core/contact/wrench_solver.h"
#include "tests/support/contact_fixtures.h"
#include "tests/support/test.h"

namespace tactus::contact {
namespace {

constexpr int kCases = 64;

struct Cases {
  Wrench wrench[kCases];
  Vec3 slide[kCases];
};

Cases MakeCases(const SolverConfig& config) {
  Cases cases;
  Random random(42);
  for (int i = 0; i < kCases; ++i) {
    const Vec3 n = testing::RandomNormalInCap(random, config.tool.Axis(), -0.3);
    cases.slide[i] = testing::RandomTangent(random, n);
    cases.wrench[i] = testing::AddNoise(
        random, testing::TipContactWrench(config.tool, n, cases.slide[i], 2.0, 0.3), config.noise);
  }
  return cases;
}

// Mean instructions per call of solve(i) over the cases, loop overhead included.
template <typename Solve>
std::uint64_t InstructionsPerSolve(Solve solve) {
  double sink = 0.0;
  const std::uint64_t start = board::InstructionCount();
  for (int i = 0; i < kCases; ++i) sink += solve(i).point.x();
  const std::uint64_t used = board::InstructionCount() - start;
  EXPECT_TRUE(std::isfinite(sink));
  return used / kCases;
}

void Report(const char* name, std::uint64_t instructions) {
  minitest::Write("    ");
  minitest::Write(name);
  minitest::Write(": ");
  minitest::WriteUnsigned(instructions);
  minitest::Write(" instructions per solve\n");
}

TEST(ContactBudget, SolversFitTheirInstructionBudgets) {
  const SolverConfig config;
  static Cases cases = MakeCases(config);
  FusionOptions told;
  told.friction = FrictionModel::kSlidingDirection;

  const std::uint64_t paper =
      InstructionsPerSolve([&](int i) { return SolvePaperRule(config, cases.wrench[i]); });
  const std::uint64_t wrench =
      InstructionsPerSolve([&](int i) { return SolveFullWrench(config, cases.wrench[i]); });
  const std::uint64_t fusion =
      InstructionsPerSolve([&](int i) { return SolveFusion(config, cases.wrench[i]); });
  const std::uint64_t fusion_slide = InstructionsPerSolve([&](int i) {
    told.tip_velocity = cases.slide[i];
    return SolveFusion(config, cases.wrench[i], told);
  });
  Report("paper", paper);
  Report("wrench", wrench);
  Report("fusion", fusion);
  Report("fusion_slide", fusion_slide);

  // The cost of other iteration caps, for docs/contact.md (only the default is a budget).
  for (int iterations = 1; iterations <= 3; ++iterations) {
    SolverConfig capped = config;
    capped.max_iterations = iterations;
    const std::uint64_t cost = InstructionsPerSolve([&](int i) {
      told.tip_velocity = cases.slide[i];
      return SolveFusion(capped, cases.wrench[i], told);
    });
    minitest::Write("    fusion_slide, max_iterations ");
    minitest::WriteInteger(iterations);
    minitest::Write(": ");
    minitest::WriteUnsigned(cost);
    minitest::Write(" instructions per solve\n");
  }

  EXPECT_LE(fusion, 3000u);
  EXPECT_LE(fusion_slide, 3000u);
  // Regression guards at the measured cost plus about 15 % (docs/contact.md).
  EXPECT_LE(wrench, 1050u);
  EXPECT_LE(paper, 620u);
}

}  // namespace
}  // namespace tactus::contact
