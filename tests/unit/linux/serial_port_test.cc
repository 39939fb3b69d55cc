// The host link over a serial line (hal/linux/serial_port.h), on a pseudo-terminal pair:
// whole frames across, noise and a corrupt frame dropped and counted, clear errors for a
// missing device, a bad rate and a file that is not a serial line.
#include "hal/linux/serial_port.h"

#include <gtest/gtest.h>
#include <pty.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <thread>

namespace tactus::hal {
namespace {

// Receives one datagram within a second (the pty hands bytes over at once; the wait only
// absorbs scheduling).
bool ReceiveWithin(SerialPort& port, std::uint8_t* data, std::size_t capacity, std::size_t& n) {
  for (int i = 0; i < 1000; ++i) {
    if (port.Receive(data, capacity, n) == Status::kOk) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

TEST(SerialPort, FramesCrossAPtyAndNoiseIsDropped) {
  int master = -1, slave = -1;
  char name[256];
  ASSERT_EQ(openpty(&master, &slave, name, nullptr, nullptr), 0);
  SerialPort a, b;
  SerialConfig config;
  config.device = name;
  config.baud = 115200;
  ASSERT_EQ(a.Open(config), "");
  ::close(slave);  // a holds its own descriptor of the slave end
  b.Adopt(master);

  std::uint8_t payload[6] = {1, 2, 0x40, 0xA0, 0, 0};
  std::uint8_t frame[link::kMaxFrameBytes];
  const std::size_t n = link::EncodeFrame(link::FrameType::kCommand, 4, payload, 6, frame);
  // Noise, a frame with a broken checksum, then the good frame.
  const std::uint8_t noise[] = {0x00, 0x13, 0x37};
  ASSERT_EQ(a.Send(noise, sizeof noise), Status::kOk);
  std::uint8_t broken[link::kMaxFrameBytes];
  for (std::size_t i = 0; i < n; ++i) broken[i] = frame[i];
  broken[n - 1] ^= 0xFF;
  ASSERT_EQ(a.Send(broken, n), Status::kOk);
  ASSERT_EQ(a.Send(frame, n), Status::kOk);

  std::uint8_t got[link::kMaxFrameBytes];
  std::size_t m = 0;
  ASSERT_TRUE(ReceiveWithin(b, got, sizeof got, m));
  ASSERT_EQ(m, n);
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(got[i], frame[i]);
  EXPECT_EQ(b.Counters().received, 1U);
  EXPECT_GE(b.Counters().rejected, 4U);  // the three noise bytes and the broken frame
  EXPECT_EQ(b.Receive(got, sizeof got, m), Status::kBusy);

  // And back the other way.
  ASSERT_EQ(b.Send(frame, n), Status::kOk);
  ASSERT_TRUE(ReceiveWithin(a, got, sizeof got, m));
  EXPECT_EQ(m, n);
  // A frame longer than the caller's buffer is dropped and counted.
  ASSERT_EQ(b.Send(frame, n), Status::kOk);
  EXPECT_FALSE(ReceiveWithin(a, got, 4, m));
  EXPECT_EQ(a.Counters().truncated, 1U);
}

TEST(SerialPort, ClearErrors) {
  SerialPort p;
  SerialConfig c;
  c.device = "/dev/no-such-tty";
  EXPECT_NE(p.Open(c).find("cannot open /dev/no-such-tty"), std::string::npos);
  c.baud = 12345;
  EXPECT_NE(p.Open(c).find("not a standard baud rate: 12345"), std::string::npos);
  c.device = "/dev/null";
  c.baud = 115200;
  EXPECT_NE(p.Open(c).find("is not a serial line"), std::string::npos);
  std::uint8_t byte = 0;
  EXPECT_EQ(p.Send(&byte, 1), Status::kOffline);
}

}  // namespace
}  // namespace tactus::hal
