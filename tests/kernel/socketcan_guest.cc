// Runs inside a Debian kernel booted in qemu-system-x86_64 (tests/kernel/run-guest), where
// vcan0 exists: the SocketCAN backend against a real kernel's CAN stack. Prints one line
// per check and "GUEST-RESULT: <failures>" last; run-guest turns that into the exit code.
// Static (no libraries in the initramfs).
#include <linux/can.h>
#include <linux/can/error.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdio>

#include "hal/drivers/ati_netcan.h"
#include "hal/linux/can_link.h"
#include "hal/linux/socketcan_bus.h"
#include "hal/sim/ati_netcan_sim.h"

namespace {

int failures = 0;

void Check(bool ok, const char* what) {
  std::printf("%s %s\n", ok ? "ok  " : "FAIL", what);
  if (!ok) ++failures;
}

using tactus::CanFrame;
using tactus::Status;
using tactus::hal::CanBusState;
using tactus::hal::SocketCanBus;
using tactus::hal::SocketCanConfig;

bool ReceiveSoon(SocketCanBus& bus, CanFrame& f) {
  for (int i = 0; i < 100; ++i) {
    if (bus.Receive(f) == Status::kOk) return true;
    usleep(1000);
  }
  return false;
}

// A raw socket that writes an error frame onto vcan0, as a controller driver would.
void InjectError(std::uint32_t error_class) {
  SocketCanBus raw;
  SocketCanConfig c;
  c.interface = "vcan0";
  c.error_frames = false;
  if (!raw.Open(c).empty()) return;
  CanFrame f;
  f.id = CAN_ERR_FLAG | error_class;
  f.len = 8;
  (void)raw.Send(f);
}

}  // namespace

int main() {
  SocketCanConfig all;
  all.interface = "vcan0";
  SocketCanConfig ati = all;
  ati.filters[0] = {0x200, 0x7F0};  // the ATI board's IDs only
  ati.filter_count = 1;
  SocketCanBus a, b;
  const std::string ea = a.Open(all), eb = b.Open(ati);
  Check(ea.empty() && eb.empty(), "open two raw sockets on vcan0");
  if (!ea.empty() || !eb.empty()) {
    std::printf("%s %s\nGUEST-RESULT: 1\n", ea.c_str(), eb.c_str());
    return 1;
  }
  // The kernel's word on vcan0 over rtnetlink: a virtual CAN interface, up, without a bit rate;
  // a bus asked for the board's 250 kbit/s opens on it (a virtual bus has no rate to differ).
  tactus::hal::CanLinkInfo link;
  const std::string read = tactus::hal::ReadCanLink("vcan0", link);
  Check(read.empty() && link.kind == "vcan" && link.up && !link.has_bitrate,
        "rtnetlink: vcan0 is a virtual CAN interface, up, no bit rate");
  SocketCanBus rated;
  SocketCanConfig at_rate = all;
  at_rate.bitrate = 250000;
  Check(rated.Open(at_rate).empty(), "a bus at 250 kbit/s opens on vcan0");
  SocketCanBus missing;
  SocketCanConfig none = all;
  none.interface = "can7";
  Check(missing.Open(none) == "no CAN interface 'can7' (ip link show)",
        "a missing interface is a message");

  // Frames cross the kernel; the ID filter keeps another device's frames out.
  CanFrame f, g;
  f.id = 0x205;
  f.len = 3;
  f.data[0] = 0xAB;
  Check(a.Send(f) == Status::kOk, "send 0x205");
  Check(ReceiveSoon(b, g) && g.id == 0x205 && g.len == 3 && g.data[0] == 0xAB,
        "the filtered socket receives 0x205");
  f.id = 0x310;
  Check(a.Send(f) == Status::kOk, "send 0x310");
  Check(!ReceiveSoon(b, g), "the filter drops 0x310");
  f.id = 0x1234567 | CAN_EFF_FLAG;
  Check(a.Send(f) == Status::kOk, "send an extended ID");
  SocketCanBus c;
  Check(c.Open(all).empty(), "open a third socket");
  f.id = 0x1234567 | CAN_EFF_FLAG;
  (void)a.Send(f);
  Check(ReceiveSoon(c, g) && g.id == (0x1234567U | CAN_EFF_FLAG), "an extended ID keeps its flag");

  // Error frames written onto the bus reach sockets that asked for them.
  InjectError(CAN_ERR_BUSOFF);
  (void)ReceiveSoon(b, g);  // consumes the error frame
  Check(b.State() == CanBusState::kBusOff && b.Counters().bus_off == 1,
        "bus-off from an error frame");
  Check(b.Send(f) == Status::kOffline, "nothing is sent while bus-off");
  InjectError(CAN_ERR_RESTARTED);
  (void)ReceiveSoon(b, g);
  Check(b.State() == CanBusState::kActive && b.Counters().restarts == 1, "restarted");

  // The ATI driver through the kernel, the simulated board answering on its own socket.
  SocketCanBus driver_side, board_side;
  SocketCanConfig board_filter = all;
  board_filter.filters[0] = {0x200, 0x7F0};
  board_filter.filter_count = 1;
  Check(driver_side.Open(ati).empty() && board_side.Open(board_filter).empty(),
        "open the driver's and the board's sockets");
  tactus::sim::AtiNetCanSim board;
  const tactus::Wrench truth{tactus::Vec3(2.0, -1.0, 9.5), tactus::Vec3(0.1, 0.0, -0.05)};
  board.SetWrench(truth);
  tactus::hal::AtiNetCan ft(driver_side, tactus::hal::AtiNetCanConfig{});
  std::uint64_t now = 0;
  (void)ft.Start(now);
  tactus::hal::FtSample sample;
  int samples = 0;
  for (int i = 0; i < 400 && samples < 20; ++i) {
    now += 1'000'000;
    // The board: every request it sees (its own replies come back to it too: ignored by ID).
    CanFrame req;
    while (board_side.Receive(req) == Status::kOk) {
      if (board.Handle(req) == 0) continue;
      CanFrame reply;
      while (board.PopReply(reply)) (void)board_side.Send(reply);
    }
    usleep(200);
    if (ft.Read(now, sample) == Status::kOk) ++samples;
  }
  Check(ft.ready() && samples == 20, "the ATI driver starts up and reads 20 samples");
  Check(ft.info().counts_per_force == 1'000'000 && ft.info().serial[0] == 'F',
        "the board's info came through");
  const double err = (sample.raw.force - truth.force).norm();
  std::printf("     force error %.4f N\n", err);
  Check(err < 0.02, "the wrench is right to the gauge resolution");

  std::printf("GUEST-RESULT: %d\n", failures);
  return failures == 0 ? 0 : 1;
}
