// `tactus ati` (host/ati_board.h) against the simulated board, which is written from the
// manual's tables (hal/sim/ati_netcan_sim.h: its own codes for 0xD and 0xE, not the
// driver's encoder), on an in-memory bus that models the bit rate: a board at another rate
// hears nothing.
#include "host/ati_board.h"

#include <gtest/gtest.h>

#include "hal/sim/ati_can_bus.h"
#include "hal/sim/ati_netcan_sim.h"

namespace tactus::host {
namespace {

struct Bench {
  sim::AtiNetCanSim board;  // as shipped: 250 kbit/s, base 0x20
  sim::AtiCanBus bus{board};
  std::uint64_t now_ns = 0;
  AtiTick tick = [this] { return now_ns += 1'000'000; };
};

TEST(AtiBoard, AFactoryBoardIsIdentifiedAtItsRateAndSilentAtAnother) {
  Bench b;
  b.bus.bitrate = 250'000;
  AtiBoardOutcome out;
  ASSERT_EQ(RunAtiBoard(b.bus, AtiBoardPlan{}, b.tick, out), "");
  EXPECT_TRUE(out.answered);
  EXPECT_FALSE(out.changed);
  EXPECT_NE(out.report.find("serial FT-SIM01, firmware 3.7 build 7"), std::string::npos);
  EXPECT_NE(out.report.find("status word 0x0000 (no error)"), std::string::npos);

  b.bus.bitrate = 1'000'000;  // the interface at 1 Mbit/s: the factory board hears nothing
  const std::string silent = RunAtiBoard(b.bus, AtiBoardPlan{}, b.tick, out);
  EXPECT_EQ(silent.rfind("no ATI board answered at base 0x20 (IDs 0x200..0x20F) (no_answer)", 0),
            0u)
      << silent;
  EXPECT_NE(silent.find("bitrate 250000"), std::string::npos);
  EXPECT_FALSE(out.answered);
}

TEST(AtiBoard, ANewBitRateIsSentThenTheResetAndTheBoardRunsAtIt) {
  Bench b;
  b.bus.bitrate = 250'000;
  AtiBoardPlan plan;
  plan.set_bitrate = 1'000'000;
  AtiBoardOutcome out;
  ASSERT_EQ(RunAtiBoard(b.bus, plan, b.tick, out), "");
  EXPECT_TRUE(out.changed);
  EXPECT_EQ(b.board.bitrate(), 1'000'000u);  // the board's own table: code 1 is 1 Mbit/s
  EXPECT_EQ(b.board.resets(), 1);
  EXPECT_NE(out.report.find("ip link set can0 type can bitrate 1000000 restart-ms 100"),
            std::string::npos);
  // At the old rate it is gone; at the new one it answers.
  EXPECT_NE(RunAtiBoard(b.bus, AtiBoardPlan{}, b.tick, out), "");
  b.bus.bitrate = 1'000'000;
  EXPECT_EQ(RunAtiBoard(b.bus, AtiBoardPlan{}, b.tick, out), "");
  EXPECT_TRUE(out.answered);
}

TEST(AtiBoard, ANewBaseIsVerifiedOnItAfterTheReset) {
  Bench b;
  AtiBoardPlan plan;
  plan.set_base = 0x21;
  AtiBoardOutcome out;
  ASSERT_EQ(RunAtiBoard(b.bus, plan, b.tick, out), "");
  EXPECT_TRUE(out.verified);
  EXPECT_EQ(b.board.base(), 0x21);
  EXPECT_NE(out.report.find("Set devices.ati_base = 33"), std::string::npos);
  EXPECT_NE(RunAtiBoard(b.bus, AtiBoardPlan{}, b.tick, out), "");  // not on 0x20 any more
  plan = AtiBoardPlan();
  plan.base = 0x21;
  EXPECT_EQ(RunAtiBoard(b.bus, plan, b.tick, out), "");
}

TEST(AtiBoard, APlanTheBoardCannotTakeIsRefusedBeforeAnythingIsSent) {
  Bench b;
  AtiBoardPlan plan;
  plan.set_bitrate = 800'000;
  AtiBoardOutcome out;
  EXPECT_EQ(RunAtiBoard(b.bus, plan, b.tick, out),
            "the board runs at 2000000, 1000000, 500000 or 250000 bit/s, not 800000");
  plan.set_bitrate = 0;
  plan.set_base = 0x80;
  EXPECT_EQ(RunAtiBoard(b.bus, plan, b.tick, out), "a base ID is 0 to 127 (0x7F), not 128");
  EXPECT_TRUE(out.refused);
  EXPECT_EQ(b.bus.Counters().sent, 0u);
  EXPECT_EQ(b.board.resets(), 0);
}

// A bus on which the reset (0xC) is lost: the board keeps its old base.
class LosesTheReset final : public hal::CanBus {
 public:
  explicit LosesTheReset(hal::CanBus& inner) : inner_(inner) {}

 private:
  Status DoSend(const CanFrame& f) override {
    return (f.id & 0xF) == 0xC ? Status::kOk : inner_.Send(f);
  }
  Status DoReceive(CanFrame& f) override { return inner_.Receive(f); }
  hal::CanBusState DoState() const override { return inner_.State(); }
  const hal::CanBusCounters& DoCounters() const override { return inner_.Counters(); }
  hal::CanBus& inner_;
};

TEST(AtiBoard, ABoardThatDoesNotAnswerOnItsNewBaseIsReported) {
  Bench b;
  LosesTheReset bus(b.bus);
  AtiBoardPlan plan;
  plan.set_base = 0x22;
  AtiBoardOutcome out;
  const std::string problem = RunAtiBoard(bus, plan, b.tick, out);
  EXPECT_EQ(problem.rfind("the board was told base 0x22 and reset, but does not answer on it", 0),
            0u)
      << problem;
  EXPECT_NE(problem.find("try its old base 0x20"), std::string::npos);
  EXPECT_TRUE(out.changed);
  EXPECT_FALSE(out.verified);
  EXPECT_EQ(b.board.base(), 0x20);
}

}  // namespace
}  // namespace tactus::host
