// The ATI Net CAN OEM driver: gauge frames decoded from bytes written out by hand from
// the manual's layout (not by our encoder), the start-up against the simulated board, and
// the board's failures: critical status, CAN-error reset, silence, garbled frames.
#include "hal/drivers/ati_netcan.h"

#include <cstring>

#include "hal/sim/ati_can_bus.h"
#include "tests/support/test.h"

namespace tactus::hal {
namespace {

CanFrame Frame(std::uint32_t id, std::uint8_t len, const std::uint8_t (&bytes)[8]) {
  CanFrame f;
  f.id = id;
  f.len = len;
  for (int i = 0; i < 8; ++i) f.data[static_cast<std::size_t>(i)] = bytes[i];
  return f;
}

AtiNetCanInfo GoldenInfo() {
  AtiNetCanInfo info;
  info.force_unit = 2;   // N
  info.torque_unit = 3;  // N*m
  info.counts_per_force = 10;
  info.counts_per_torque = 1000;
  info.matrix = Mat6::Identity() * 2.0;
  info.matrix(0, 1) = 1.0;  // Fx also reads gauge 1
  return info;
}

TEST(AtiNetCanDecode, GaugeFramesFromTheManualsLayout) {
  // ID 0x200: status 0x0000, sg0 = 100 (0x0064), sg2 = -200 (0xFF38), sg4 = 300 (0x012C).
  // ID 0x201: sg1 = 50 (0x0032), sg3 = -50 (0xFFCE), sg5 = -1 (0xFFFF).
  const CanFrame a = Frame(0x200, 8, {0x00, 0x00, 0x00, 0x64, 0xFF, 0x38, 0x01, 0x2C});
  const CanFrame b = Frame(0x201, 6, {0x00, 0x32, 0xFF, 0xCE, 0xFF, 0xFF, 0x00, 0x00});
  Wrench w;
  std::uint16_t status = 0xFFFF;
  ASSERT_EQ(AtiDecodeGauges(GoldenInfo(), 0x20, a, b, w, status), Status::kOk);
  EXPECT_EQ(status, 0u);
  EXPECT_NEAR(w.force.x(), (2.0 * 100 + 50) / 10.0, 1e-12);
  EXPECT_NEAR(w.force.y(), 2.0 * 50 / 10.0, 1e-12);
  EXPECT_NEAR(w.force.z(), 2.0 * -200 / 10.0, 1e-12);
  EXPECT_NEAR(w.torque.x(), 2.0 * -50 / 1000.0, 1e-12);
  EXPECT_NEAR(w.torque.y(), 2.0 * 300 / 1000.0, 1e-12);
  EXPECT_NEAR(w.torque.z(), 2.0 * -1 / 1000.0, 1e-12);
}

TEST(AtiNetCanDecode, UnitsOtherThanNewtonAreConverted) {
  AtiNetCanInfo info = GoldenInfo();
  info.force_unit = 1;   // lbf
  info.torque_unit = 1;  // lbf-in
  const CanFrame a = Frame(0x200, 8, {0x80, 0x02, 0x00, 0x0A, 0x00, 0x00, 0x00, 0x00});
  const CanFrame b = Frame(0x201, 6, {0x00, 0x00, 0x00, 0x00, 0x03, 0xE8, 0x00, 0x00});
  Wrench w;
  std::uint16_t status = 0;
  ASSERT_EQ(AtiDecodeGauges(info, 0x20, a, b, w, status), Status::kOk);
  EXPECT_EQ(status, 0x8002u);  // any error + ADC range: passed through as it came
  EXPECT_NEAR(w.force.x(), 2.0 * 10 / 10.0 * 4.4482216152605, 1e-9);
  EXPECT_NEAR(w.torque.z(), 2.0 * 1000 / 1000.0 * 0.1129848290276167, 1e-12);
}

TEST(AtiNetCanDecode, RejectsWrongIdsLengthsAndUnusableCalibration) {
  const CanFrame a = Frame(0x200, 8, {0, 0, 0, 1, 0, 2, 0, 3});
  const CanFrame b = Frame(0x201, 6, {0, 4, 0, 5, 0, 6, 0, 0});
  Wrench w;
  std::uint16_t status = 0;
  CanFrame shorter = a;
  shorter.len = 7;
  EXPECT_EQ(AtiDecodeGauges(GoldenInfo(), 0x20, shorter, b, w, status), Status::kCorrupt);
  EXPECT_EQ(AtiDecodeGauges(GoldenInfo(), 0x20, b, a, w, status), Status::kCorrupt);
  EXPECT_EQ(AtiDecodeGauges(GoldenInfo(), 0x21, a, b, w, status), Status::kCorrupt);
  AtiNetCanInfo zero = GoldenInfo();
  zero.counts_per_torque = 0;
  EXPECT_EQ(AtiDecodeGauges(zero, 0x20, a, b, w, status), Status::kInvalidArgument);
  AtiNetCanInfo unit = GoldenInfo();
  unit.force_unit = 9;
  EXPECT_EQ(AtiDecodeGauges(unit, 0x20, a, b, w, status), Status::kInvalidArgument);
  EXPECT_EQ(AtiForceUnitToNewton(0), 0.0);
  EXPECT_EQ(AtiTorqueUnitToNewtonMetre(7), 0.0);
}

constexpr std::uint64_t kMs = 1'000'000;

// Reads every millisecond until a sample arrives or `limit_ms` pass.
Status ReadUntilSample(AtiNetCan& ft, std::uint64_t& now, FtSample& s, int limit_ms = 200) {
  Status st = Status::kBusy;
  for (int i = 0; i < limit_ms && st == Status::kBusy; ++i) {
    now += kMs;
    st = ft.Read(now, s);
  }
  return st;
}

// The board on its bus and the driver, started and past its first sample.
struct Started {
  sim::AtiNetCanSim board;
  sim::AtiCanBus bus{board};
  AtiNetCan ft{bus, AtiNetCanConfig{}};
  std::uint64_t now = 0;
  FtSample s;
  bool Start() {
    return ft.Start(now) == Status::kOk && ReadUntilSample(ft, now, s) == Status::kOk;
  }
};

TEST(AtiNetCan, StartsUpAgainstTheBoardAndReadsItsWrench) {
  sim::AtiNetCanSim board;
  sim::AtiCanBus bus(board);
  AtiNetCan ft(bus, AtiNetCanConfig{});
  std::uint64_t now = 0;
  ASSERT_EQ(ft.Start(now), Status::kOk);
  const Wrench truth{Vec3(1.5, -2.25, 7.0), Vec3(0.05, -0.02, 0.01)};
  board.SetWrench(truth);
  FtSample s;
  ASSERT_EQ(ReadUntilSample(ft, now, s), Status::kOk);
  EXPECT_TRUE(ft.ready());
  EXPECT_EQ(ft.info().serial[0], 'F');
  EXPECT_EQ(ft.info().serial[7], '1');
  EXPECT_EQ(ft.info().firmware_build, 7u);
  EXPECT_EQ(ft.info().counts_per_force, 1'000'000u);
  EXPECT_EQ(ft.info().force_unit, 2u);
  EXPECT_EQ((ft.info().matrix - board.matrix()).lpNorm<Eigen::Infinity>(), 0.0);
  // One gauge count is range / 32000: 4.5 mN on Fx, 9 mN on Fz, 0.16 mN*m on torque.
  EXPECT_NEAR(s.raw.force.x(), truth.force.x(), 0.01);
  EXPECT_NEAR(s.raw.force.y(), truth.force.y(), 0.01);
  EXPECT_NEAR(s.raw.force.z(), truth.force.z(), 0.02);
  EXPECT_NEAR(s.raw.torque.x(), truth.torque.x(), 5e-4);
  EXPECT_NEAR(s.raw.torque.z(), truth.torque.z(), 5e-4);
  EXPECT_EQ(s.device_status, 0u);
  // One poll per read from now on.
  const std::uint32_t before = ft.counters().samples;
  for (int i = 0; i < 10; ++i) {
    now += kMs;
    EXPECT_EQ(ft.Read(now, s), Status::kOk);
  }
  EXPECT_EQ(ft.counters().samples, before + 10);
  EXPECT_EQ(ft.counters().missed_polls, 0u);
}

TEST(AtiNetCan, CriticalStatusReachesTheSupervisorAndCanErrorResets) {
  Started r;
  ASSERT_TRUE(r.Start());
  sim::AtiNetCanSim& board = r.board;
  AtiNetCan& ft = r.ft;
  std::uint64_t& now = r.now;
  FtSample& s = r.s;
  // The board answers a poll when it gets it: the first read after a change still holds
  // the poll sent before it.
  board.SetWrench(Wrench{}, 0x0010);  // supply voltage: critical
  ASSERT_EQ(ReadUntilSample(ft, now, s), Status::kOk);
  EXPECT_EQ(s.device_status, 0u);
  ASSERT_EQ(ReadUntilSample(ft, now, s), Status::kOk);
  EXPECT_EQ(s.device_status, 0x8010u);
  EXPECT_EQ(ft.counters().critical, 1u);
  board.SetWrench(Wrench{}, kAtiCanErrorBit);  // CAN bus error only: reset, no sample
  ASSERT_EQ(ReadUntilSample(ft, now, s), Status::kOk);
  now += kMs;
  EXPECT_EQ(ft.Read(now, s), Status::kBusy);
  EXPECT_EQ(ft.counters().resets, 1u);
  EXPECT_FALSE(ft.ready());
  board.SetWrench(Wrench{}, 0);
  ASSERT_EQ(ReadUntilSample(ft, now, s, 400), Status::kOk);  // after 100 ms settling
  EXPECT_TRUE(ft.ready());
  EXPECT_EQ(s.device_status, 0u);
}

// A bus that stays noisy (bit 14 on every reply): three resets, each waiting twice as long
// as the one before (100, 200, 400 ms), then offline with its own reason, never resetting
// without end; a clean sample between two resets starts the count again (issue 25).
TEST(AtiNetCan, ACanErrorThatStaysIsResetBoundedAndSpacedThenOffline) {
  Started r;
  ASSERT_TRUE(r.Start());
  AtiNetCan& ft = r.ft;
  std::uint64_t& now = r.now;
  FtSample& s = r.s;
  // One reset, then a clean sample: the count in a row starts again.
  r.board.SetWrench(Wrench{}, kAtiCanErrorBit);
  ASSERT_EQ(ReadUntilSample(ft, now, s), Status::kOk);  // the poll already answered
  now += kMs;
  EXPECT_EQ(ft.Read(now, s), Status::kBusy);  // the reset
  EXPECT_EQ(ft.counters().resets, 1u);
  r.board.SetWrench(Wrench{}, 0);
  ASSERT_EQ(ReadUntilSample(ft, now, s, 400), Status::kOk);
  // Now it stays.
  r.board.SetWrench(Wrench{}, kAtiCanErrorBit);
  std::uint64_t reset_at[4] = {0, 0, 0, 0};
  std::uint32_t seen = ft.counters().resets;
  Status st = Status::kOk;
  for (int ms = 0; ms < 5000 && st != Status::kOffline; ++ms) {
    now += kMs;
    st = ft.Read(now, s);
    if (ft.counters().resets != seen) {
      seen = ft.counters().resets;
      if (seen - 1 < 4) reset_at[seen - 1] = now;
    }
  }
  EXPECT_EQ(st, Status::kOffline);
  EXPECT_TRUE(ft.offline());
  EXPECT_EQ(ft.offline_reason(), AtiOfflineReason::kCanErrors);
  EXPECT_EQ(std::strcmp(AtiOfflineReasonName(ft.offline_reason()), "can_errors"), 0);
  EXPECT_EQ(ft.counters().resets, 4u);  // the first (cleared) and three in a row
  // Each reset in a row waits twice as long before the start-up: 100, 200, 400 ms (plus
  // the start-up's few milliseconds each time).
  EXPECT_GE(reset_at[2] - reset_at[1], 100 * kMs);
  EXPECT_LT(reset_at[2] - reset_at[1], 150 * kMs);
  EXPECT_GE(reset_at[3] - reset_at[2], 200 * kMs);
  EXPECT_LT(reset_at[3] - reset_at[2], 250 * kMs);
  EXPECT_GE(now - reset_at[3], 400 * kMs);
  EXPECT_LT(now - reset_at[3], 450 * kMs);
  // Offline stays offline; a start from outside starts afresh.
  now += kMs;
  EXPECT_EQ(ft.Read(now, s), Status::kOffline);
  r.board.SetWrench(Wrench{}, 0);
  ASSERT_EQ(ft.Start(now), Status::kOk);
  EXPECT_EQ(ft.offline_reason(), AtiOfflineReason::kNone);
  EXPECT_EQ(ReadUntilSample(ft, now, s, 400), Status::kOk);
}

// Bits 0 (the board's watchdog reset it) and 8 (an invalid configuration) are not critical:
// the sample comes through, counted, the word kept.
TEST(AtiNetCan, WatchdogAndInvalidConfigurationBitsAreCountedNotCritical) {
  Started r;
  ASSERT_TRUE(r.Start());
  r.board.SetWrench(Wrench{}, kAtiWatchdogBit | kAtiInvalidConfigBit);
  ASSERT_EQ(ReadUntilSample(r.ft, r.now, r.s), Status::kOk);
  ASSERT_EQ(ReadUntilSample(r.ft, r.now, r.s), Status::kOk);
  EXPECT_EQ(r.s.device_status, 0u);
  EXPECT_EQ(r.s.device_notice, kFtNoticeWatchdogReset | kFtNoticeInvalidConfig);
  EXPECT_EQ(r.ft.last_status() & (kAtiWatchdogBit | kAtiInvalidConfigBit),
            kAtiWatchdogBit | kAtiInvalidConfigBit);
  EXPECT_EQ(r.ft.counters().watchdog, 1u);
  EXPECT_EQ(r.ft.counters().invalid_config, 1u);
  EXPECT_EQ(r.ft.counters().critical, 0u);
}

// Each of the other ways offline names its reason.
TEST(AtiNetCan, EachWayOfflineNamesItsReason) {
  sim::AtiNetCanSim board;
  sim::AtiCanBus bus(board);
  bus.drop_replies = true;
  AtiNetCan ft(bus, AtiNetCanConfig{});
  std::uint64_t now = 0;
  ASSERT_EQ(ft.Start(now), Status::kOk);
  FtSample s;
  EXPECT_EQ(ft.offline_reason(), AtiOfflineReason::kNone);
  EXPECT_EQ(ReadUntilSample(ft, now, s), Status::kOffline);
  EXPECT_EQ(ft.offline_reason(), AtiOfflineReason::kNoAnswer);
  Started r;
  ASSERT_TRUE(r.Start());
  r.bus.drop_replies = true;
  ASSERT_EQ(ReadUntilSample(r.ft, r.now, r.s), Status::kOk);
  EXPECT_EQ(ReadUntilSample(r.ft, r.now, r.s, 400), Status::kOffline);
  EXPECT_EQ(r.ft.offline_reason(), AtiOfflineReason::kPollsLost);
}

TEST(AtiNetCan, ASilentBoardGoesOfflineAfterItsRetries) {
  sim::AtiNetCanSim board;
  sim::AtiCanBus bus(board);
  bus.drop_replies = true;
  AtiNetCan ft(bus, AtiNetCanConfig{});
  std::uint64_t now = 0;
  ASSERT_EQ(ft.Start(now), Status::kOk);
  FtSample s;
  // Three attempts of 20 ms at the first request.
  EXPECT_EQ(ReadUntilSample(ft, now, s), Status::kOffline);
  EXPECT_EQ(now, 60 * kMs);
  EXPECT_TRUE(ft.offline());
}

TEST(AtiNetCan, LostPollsAreCountedThenOffline) {
  Started r;
  ASSERT_TRUE(r.Start());
  sim::AtiCanBus& bus = r.bus;
  AtiNetCan& ft = r.ft;
  std::uint64_t& now = r.now;
  FtSample& s = r.s;
  bus.drop_replies = true;
  ASSERT_EQ(ReadUntilSample(ft, now, s), Status::kOk);  // the poll already answered
  EXPECT_EQ(ReadUntilSample(ft, now, s, 400), Status::kOffline);
  EXPECT_EQ(ft.counters().missed_polls, 10u);
}

TEST(AtiNetCan, GarbledFramesAreNeverASample) {
  Started r;
  ASSERT_TRUE(r.Start());
  sim::AtiCanBus& bus = r.bus;
  AtiNetCan& ft = r.ft;
  std::uint64_t& now = r.now;
  FtSample& s = r.s;
  bus.garble_length = true;
  ASSERT_EQ(ReadUntilSample(ft, now, s), Status::kOk);  // the poll already answered
  const std::uint32_t samples = ft.counters().samples;
  for (int i = 0; i < 5; ++i) {
    now += kMs;
    EXPECT_EQ(ft.Read(now, s), Status::kBusy);
  }
  EXPECT_EQ(ft.counters().samples, samples);
  EXPECT_GE(ft.counters().malformed, 4u);
  // A full transmit queue: the poll is refused, counted, and retried after the timeout.
  bus.garble_length = false;
  bus.tx_full = true;
  now += kMs;
  EXPECT_EQ(ft.Read(now, s), Status::kBusy);
  EXPECT_GE(ft.counters().send_busy, 1u);
  bus.tx_full = false;
  EXPECT_EQ(ReadUntilSample(ft, now, s), Status::kOk);
}

TEST(AtiNetCan, RefusesABadConfiguration) {
  sim::AtiNetCanSim board;
  sim::AtiCanBus bus(board);
  AtiNetCanConfig config;
  config.calibration = 16;
  AtiNetCan ft(bus, config);
  EXPECT_EQ(ft.Start(0), Status::kInvalidArgument);
  FtSample s;
  EXPECT_EQ(ft.Read(1, s), Status::kBusy);
  EXPECT_FALSE(ft.ready());
  AtiNetCanConfig unit;
  unit.legacy_torque_unit = 7;  // no such code
  AtiNetCan ft2(bus, unit);
  EXPECT_EQ(ft2.Start(0), Status::kInvalidArgument);
}

// Firmware before 3.7 answers neither 0x7 nor 0x8 (the board ignores them): the driver does
// not wait for them, takes 1,000,000 counts per unit and the configured units, and reads
// the wrench; the units it was told are the ones it uses.
TEST(AtiNetCan, ABoardBeforeFirmware37StartsOnTheManualsCountsAndTheConfiguredUnits) {
  sim::AtiNetCanConfig old_board;
  old_board.firmware_major = 3;
  old_board.firmware_minor = 6;
  const Wrench truth{Vec3(1.5, -2.25, 7.0), Vec3(0.05, -0.02, 0.01)};
  for (const std::uint8_t force_unit : {std::uint8_t{2}, std::uint8_t{1}}) {
    sim::AtiNetCanSim board(old_board);
    sim::AtiCanBus bus(board);
    AtiNetCanConfig config;
    config.legacy_force_unit = force_unit;
    AtiNetCan ft(bus, config);
    std::uint64_t now = 0;
    ASSERT_EQ(ft.Start(now), Status::kOk);
    board.SetWrench(truth);
    FtSample s;
    // Well within one request's timeout per step: nothing waited on the two it cannot answer.
    ASSERT_EQ(ReadUntilSample(ft, now, s, 20), Status::kOk) << int(force_unit);
    EXPECT_TRUE(ft.info().legacy);
    EXPECT_EQ(ft.info().firmware_minor, 6u);
    EXPECT_EQ(ft.info().counts_per_force, kAtiLegacyCounts);
    EXPECT_EQ(ft.info().counts_per_torque, kAtiLegacyCounts);
    EXPECT_EQ(ft.info().force_unit, force_unit);
    EXPECT_EQ(ft.info().torque_unit, 3u);
    EXPECT_EQ(ft.counters().missed_polls, 0u);
    const double scale = AtiForceUnitToNewton(force_unit);
    EXPECT_NEAR(s.raw.force.x(), scale * truth.force.x(), 0.01 * scale);
    EXPECT_NEAR(s.raw.force.z(), scale * truth.force.z(), 0.02 * scale);
    EXPECT_NEAR(s.raw.torque.y(), truth.torque.y(), 5e-4);
  }
  // From 3.7 on the board's own answers count.
  sim::AtiNetCanSim board;
  sim::AtiCanBus bus(board);
  AtiNetCanConfig config;
  config.legacy_force_unit = 1;
  AtiNetCan ft(bus, config);
  std::uint64_t now = 0;
  ASSERT_EQ(ft.Start(now), Status::kOk);
  FtSample s;
  ASSERT_EQ(ReadUntilSample(ft, now, s), Status::kOk);
  EXPECT_FALSE(ft.info().legacy);
  EXPECT_EQ(ft.info().force_unit, 2u);
}

}  // namespace
}  // namespace tactus::hal
