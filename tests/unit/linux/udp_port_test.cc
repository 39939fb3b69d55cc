// The Linux UDP backend on loopback: defaults closed to the outside, the allow-list, and
// the MXT driver talking to the simulated MELFA controller through real sockets.
#include "hal/linux/udp_port.h"

#include <gtest/gtest.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <thread>

#include "hal/drivers/mxt_arm.h"
#include "hal/linux/socketcan_bus.h"
#include "hal/sim/mxt_controller_sim.h"

namespace tactus::hal {
namespace {

// Waits a little for a datagram to arrive (loopback delivery is immediate but not atomic).
Status ReceiveSoon(UdpPort& port, std::uint8_t* data, std::size_t capacity, std::size_t& n) {
  for (int i = 0; i < 200; ++i) {
    if (port.Receive(data, capacity, n) == Status::kOk) return Status::kOk;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return Status::kBusy;
}

TEST(UdpPort, TalksOnLoopbackAndDropsStrangers) {
  UdpPort server, client, stranger;
  UdpConfig s;  // defaults: bound to 127.0.0.1, replies to whoever is allowed
  s.peer_address = "127.0.0.1";
  ASSERT_EQ(server.Open(s), "");
  UdpConfig c;
  c.peer_port = server.local_port();
  ASSERT_EQ(client.Open(c), "");
  const std::uint8_t hello[3] = {1, 2, 3};
  ASSERT_EQ(client.Send(hello, 3), Status::kOk);
  std::array<std::uint8_t, 16> buf{};
  std::size_t n = 0;
  ASSERT_EQ(ReceiveSoon(server, buf.data(), buf.size(), n), Status::kOk);
  EXPECT_EQ(n, 3u);
  EXPECT_EQ(buf[2], 3);
  ASSERT_EQ(server.Send(hello, 2), Status::kOk);  // back to the client
  ASSERT_EQ(ReceiveSoon(client, buf.data(), buf.size(), n), Status::kOk);
  EXPECT_EQ(n, 2u);
  // The client takes datagrams only from its peer's port: another socket on the same
  // address is a stranger.
  UdpConfig st;
  st.peer_port = client.local_port();
  ASSERT_EQ(stranger.Open(st), "");
  ASSERT_EQ(stranger.Send(hello, 3), Status::kOk);
  EXPECT_EQ(ReceiveSoon(client, buf.data(), buf.size(), n), Status::kBusy);
  EXPECT_EQ(client.Counters().rejected, 1u);
  // Too long for the caller's buffer: dropped and counted, never cut short.
  const std::array<std::uint8_t, 64> big{};
  ASSERT_EQ(client.Send(big.data(), big.size()), Status::kOk);
  EXPECT_EQ(ReceiveSoon(server, buf.data(), buf.size(), n), Status::kBusy);
  EXPECT_EQ(server.Counters().truncated, 1u);
}

TEST(UdpPort, AnAddressNotAllowedIsDropped) {
  UdpPort server, client;
  UdpConfig s;
  s.peer_address = "127.0.0.2";  // only this host may talk to the server
  ASSERT_EQ(server.Open(s), "");
  UdpConfig c;
  c.peer_port = server.local_port();
  ASSERT_EQ(client.Open(c), "");  // from 127.0.0.1
  const std::uint8_t x[1] = {9};
  ASSERT_EQ(client.Send(x, 1), Status::kOk);
  std::array<std::uint8_t, 8> buf{};
  std::size_t n = 0;
  EXPECT_EQ(ReceiveSoon(server, buf.data(), buf.size(), n), Status::kBusy);
  EXPECT_EQ(server.Counters().rejected, 1u);
  // Allowed explicitly, it gets through.
  UdpPort open_server;
  s.allow[0] = "127.0.0.1";
  ASSERT_EQ(open_server.Open(s), "");
  c.peer_port = open_server.local_port();
  ASSERT_EQ(client.Open(c), "");
  ASSERT_EQ(client.Send(x, 1), Status::kOk);
  EXPECT_EQ(ReceiveSoon(open_server, buf.data(), buf.size(), n), Status::kOk);
}

TEST(UdpPort, BadConfigurationIsAMessage) {
  UdpPort p;
  UdpConfig c;
  c.bind_address = "localhost";
  EXPECT_EQ(p.Open(c), "not an IPv4 address: 'localhost'");
  c = UdpConfig{};
  c.allow[1] = "10.0.0.300";
  EXPECT_EQ(p.Open(c), "not an IPv4 address in the allow-list: '10.0.0.300'");
  UdpPort a, b;
  ASSERT_EQ(a.Open(UdpConfig{}), "");
  c = UdpConfig{};
  c.bind_port = a.local_port();
  EXPECT_NE(b.Open(c).find("cannot bind 127.0.0.1:"), std::string::npos);
  EXPECT_FALSE(b.is_open());
  std::uint8_t x[1] = {0};
  EXPECT_EQ(b.Send(x, 1), Status::kOffline);
}

TEST(UdpPort, TheMxtDriverRunsTheSimulatedControllerOverRealSockets) {
  const Vec6 start = (Vec6() << 0.0, 0.3, 1.2, 0.0, 0.5, 0.0).finished();
  sim::MxtControllerSim robot(start);
  UdpPort controller, pc;
  ASSERT_EQ(controller.Open(UdpConfig{}), "");
  UdpConfig c;
  c.peer_port = controller.local_port();
  ASSERT_EQ(pc.Open(c), "");
  MxtArm arm(pc, MxtArmConfig{});
  ASSERT_EQ(arm.Start(), Status::kOk);
  std::array<std::uint8_t, 256> in{}, out{};
  auto serve = [&] {  // the controller side of one cycle
    std::size_t n = 0;
    if (ReceiveSoon(controller, in.data(), in.size(), n) != Status::kOk) return;
    if (robot.Handle(in.data(), n, out.data()))
      (void)controller.Send(out.data(), mxt::kPacketBytes);
  };
  Vec6 q = start;
  int fresh = 0;
  for (int i = 0; i < 40; ++i) {
    const Status st = arm.Cycle(arm.ready() ? &q : nullptr);
    if (st == Status::kOk) ++fresh;
    if (arm.ready()) q(1) += 0.005;
    serve();
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_GE(fresh, 35);
  EXPECT_TRUE(arm.ready());
  EXPECT_FALSE(robot.stopped());
  EXPECT_NEAR(arm.joints()(0), 0.0, 1e-6);
  EXPECT_GT(robot.joints()(1), start(1) + 0.15);
  EXPECT_LE(robot.largest_step_rad(), 0.0051);
}

TEST(SocketCan, ErrorFramesSetTheBusState) {
  CanBusCounters counters;
  const std::uint8_t none[8] = {};
  std::uint8_t crtl[8] = {};
  crtl[1] = CAN_ERR_CRTL_TX_WARNING;
  CanBusState s =
      ApplyCanErrorFrame(CanBusState::kActive, CAN_ERR_FLAG | CAN_ERR_CRTL, crtl, counters);
  EXPECT_EQ(s, CanBusState::kWarning);
  crtl[1] = CAN_ERR_CRTL_RX_PASSIVE;
  s = ApplyCanErrorFrame(s, CAN_ERR_FLAG | CAN_ERR_CRTL, crtl, counters);
  EXPECT_EQ(s, CanBusState::kPassive);
  s = ApplyCanErrorFrame(s, CAN_ERR_FLAG | CAN_ERR_BUSOFF, none, counters);
  EXPECT_EQ(s, CanBusState::kBusOff);
  s = ApplyCanErrorFrame(s, CAN_ERR_FLAG | CAN_ERR_BUSOFF, none, counters);
  s = ApplyCanErrorFrame(s, CAN_ERR_FLAG | CAN_ERR_RESTARTED, none, counters);
  EXPECT_EQ(s, CanBusState::kActive);
  s = ApplyCanErrorFrame(s, CAN_ERR_FLAG | CAN_ERR_PROT, none, counters);
  EXPECT_EQ(s, CanBusState::kActive);
  EXPECT_EQ(counters.bus_off, 1u);
  EXPECT_EQ(counters.restarts, 1u);
  EXPECT_EQ(counters.error_frames, 6u);
}

TEST(SocketCan, AMissingInterfaceOrKernelSupportIsAMessage) {
  // This build machine's kernel has no AF_CAN; a Debian kernel has it but no such
  // interface. Either way: a message, no crash (the bus itself is tested in a guest
  // kernel: ctest kernel.socketcan).
  SocketCanBus bus;
  SocketCanConfig c;
  c.interface = "tactus-none0";
  const std::string e = bus.Open(c);
  EXPECT_TRUE(e.find("AF_CAN") != std::string::npos ||
              e.find("no CAN interface 'tactus-none0'") != std::string::npos)
      << e;
  CanFrame f;
  EXPECT_EQ(bus.Send(f), Status::kOffline);
  EXPECT_EQ(bus.Receive(f), Status::kOffline);
}

// The transmit queue full (the kernel's ENOBUFS: txqueuelen 10, a bus without an
// acknowledging node) is kBusy, counted, never a block or an offline bus; a link that went
// down (ENETDOWN) is offline. The write is the kernel's stand-in (UseForTest): ENOBUFS
// cannot be provoked on vcan or without a CAN card.
int g_write_errno = 0;
ssize_t FakeWrite(int, const void*, std::size_t length) {
  if (g_write_errno == 0) return static_cast<ssize_t>(length);
  errno = g_write_errno;
  return -1;
}

TEST(SocketCan, AFullTransmitQueueIsBusyAndADownLinkOffline) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  SocketCanBus bus;
  bus.UseForTest(fds[1], FakeWrite);
  CanFrame f;
  f.id = 0x200;
  g_write_errno = ENOBUFS;
  EXPECT_EQ(bus.Send(f), Status::kBusy);
  EXPECT_EQ(bus.Send(f), Status::kBusy);
  EXPECT_EQ(bus.Counters().tx_busy, 2u);
  EXPECT_EQ(bus.Counters().sent, 0u);
  EXPECT_EQ(bus.State(), CanBusState::kActive);  // a full queue is not a bus fault
  g_write_errno = 0;                             // the queue drained
  EXPECT_EQ(bus.Send(f), Status::kOk);
  EXPECT_EQ(bus.Counters().sent, 1u);
  g_write_errno = EAGAIN;
  EXPECT_EQ(bus.Send(f), Status::kBusy);
  g_write_errno = ENETDOWN;
  EXPECT_EQ(bus.Send(f), Status::kOffline);
  g_write_errno = 0;
  bus.Close();
  ::close(fds[0]);
}

}  // namespace
}  // namespace tactus::hal
