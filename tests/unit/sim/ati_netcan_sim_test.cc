// The simulated F/T sensor's ATI Net CAN OEM face, read frame by frame as a driver would.
#include "hal/sim/ati_netcan_sim.h"

#include <gtest/gtest.h>

#include <vector>

namespace tactus::sim {
namespace {

std::vector<CanFrame> Ask(AtiNetCanSim& board, std::uint32_t id,
                          std::vector<std::uint8_t> data = {}) {
  CanFrame request;
  request.id = id;
  request.len = static_cast<std::uint8_t>(data.size());
  for (std::size_t i = 0; i < data.size(); ++i) request.data[i] = data[i];
  board.Handle(request);
  std::vector<CanFrame> replies;
  CanFrame f;
  while (board.PopReply(f)) replies.push_back(f);
  return replies;
}

TEST(AtiNetCanSim, ADriverReadsTheMatrixThenTheWrench) {
  AtiNetCanSim board;
  // Counts per unit and unit codes.
  const auto cpu = Ask(board, 0x207);
  ASSERT_EQ(cpu.size(), 1u);
  EXPECT_EQ(cpu[0].id, 0x207u);
  EXPECT_EQ(GetU32(cpu[0].data.data()), 1'000'000u);
  EXPECT_EQ(GetU32(cpu[0].data.data() + 4), 1'000'000u);
  const auto units = Ask(board, 0x208);
  ASSERT_EQ(units.size(), 1u);
  EXPECT_EQ(units[0].data[0], 2);  // N
  EXPECT_EQ(units[0].data[1], 3);  // N*m
  // The calibration matrix, row by row: three frames of two floats each.
  Mat6 m;
  for (std::uint8_t row = 0; row < 6; ++row) {
    const auto frames = Ask(board, 0x202, {row});
    ASSERT_EQ(frames.size(), 3u);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(frames[static_cast<std::size_t>(k)].id, 0x202u + static_cast<std::uint32_t>(k));
      m(row, 2 * k) = static_cast<double>(GetF32(frames[static_cast<std::size_t>(k)].data.data()));
      m(row, 2 * k + 1) =
          static_cast<double>(GetF32(frames[static_cast<std::size_t>(k)].data.data() + 4));
    }
  }
  EXPECT_LT((m - board.matrix()).norm(), 1e-9 * board.matrix().norm());
  EXPECT_GT(std::abs(m(0, 1)), 0.0);  // not diagonal: a driver must apply it
  // Gauges, then the wrench = M * sg / counts per unit.
  const Wrench truth{Vec3(1.2, -0.7, 3.4), Vec3(0.05, -0.02, 0.011)};
  board.SetWrench(truth);
  const auto sg = Ask(board, 0x200);
  ASSERT_EQ(sg.size(), 2u);
  EXPECT_EQ(sg[0].id, 0x200u);
  EXPECT_EQ(sg[1].id, 0x201u);
  EXPECT_EQ(GetU16(sg[0].data.data()), 0u);  // status
  Vec6 g;
  g << static_cast<std::int16_t>(GetU16(sg[0].data.data() + 2)),
      static_cast<std::int16_t>(GetU16(sg[1].data.data())),
      static_cast<std::int16_t>(GetU16(sg[0].data.data() + 4)),
      static_cast<std::int16_t>(GetU16(sg[1].data.data() + 2)),
      static_cast<std::int16_t>(GetU16(sg[0].data.data() + 6)),
      static_cast<std::int16_t>(GetU16(sg[1].data.data() + 4));
  const Vec6 w = m * g / 1e6;
  // Within the gauges' resolution (range / 32000 per count, times the cross-talk).
  for (int i = 0; i < 6; ++i) {
    const double step = (i < 3 ? (i == 2 ? 290.0 : 145.0) : 5.0) / 32000.0;
    EXPECT_NEAR(w(i), truth.AsVector()(i), 1.2 * step) << i;
  }
}

TEST(AtiNetCanSim, SaturationAndStatusAreReported) {
  AtiNetCanSim board;
  board.SetWrench({Vec3(0, 0, 400.0), Vec3::Zero()});  // beyond the 290 N range
  auto sg = Ask(board, 0x200);
  ASSERT_EQ(sg.size(), 2u);
  EXPECT_EQ(GetU16(sg[0].data.data()) & 0x8002u, 0x8002u);
  board.SetWrench({}, 0x0010);  // a device fault passed through
  sg = Ask(board, 0x200);
  EXPECT_EQ(GetU16(sg[0].data.data()), 0x8010u);
}

TEST(AtiNetCanSim, IdentityAndConfigurationFrames) {
  AtiNetCanSim board;
  const auto serial = Ask(board, 0x205);
  ASSERT_EQ(serial.size(), 1u);
  EXPECT_EQ(std::string(serial[0].data.begin(), serial[0].data.end()), "FT-SIM01");
  const auto cal = Ask(board, 0x206, {3});
  ASSERT_EQ(cal.size(), 1u);
  EXPECT_EQ(cal[0].data[0], 3);
  EXPECT_EQ(board.active_calibration(), 3);
  const auto fw = Ask(board, 0x20F);
  ASSERT_EQ(fw.size(), 1u);
  EXPECT_EQ(fw[0].data[0], 3);
  EXPECT_EQ(fw[0].data[1], 7);
  EXPECT_EQ(GetU16(fw[0].data.data() + 2), 7u);
  EXPECT_EQ(Ask(board, 0x207).size(), 1u);  // counts per unit: from firmware 3.7 on
  EXPECT_EQ(Ask(board, 0x208).size(), 1u);  // units
  AtiNetCanConfig old_firmware;
  old_firmware.firmware_minor = 6;
  AtiNetCanSim old_board(old_firmware);
  EXPECT_TRUE(Ask(old_board, 0x207).empty());  // before 3.7: neither (the manual)
  EXPECT_TRUE(Ask(old_board, 0x208).empty());
  EXPECT_EQ(Ask(old_board, 0x20F).size(), 1u);
  EXPECT_TRUE(Ask(board, 0x20C).empty());  // reset: no reply
  EXPECT_EQ(board.active_calibration(), 0);
  // Ignored: another board's ID, an unknown opcode, a bad length or axis.
  EXPECT_TRUE(Ask(board, 0x300).empty());
  EXPECT_TRUE(Ask(board, 0x20A).empty());
  EXPECT_TRUE(Ask(board, 0x200, {1}).empty());
  EXPECT_TRUE(Ask(board, 0x202, {6}).empty());
}

TEST(CanFrame, BigEndianHelpers) {
  std::uint8_t b[4];
  PutU32(b, 0x01020304u);
  EXPECT_EQ(b[0], 0x01);
  EXPECT_EQ(b[3], 0x04);
  EXPECT_EQ(GetU32(b), 0x01020304u);
  PutF32(b, 1.0F);  // IEEE-754 0x3F800000
  EXPECT_EQ(b[0], 0x3F);
  EXPECT_EQ(b[1], 0x80);
  EXPECT_EQ(GetF32(b), 1.0F);
}

}  // namespace
}  // namespace tactus::sim
