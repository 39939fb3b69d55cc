// tactus ati: the ATI Net CAN OEM board's identity, and its bit rate and base ID
// (host/ati_board.h), over SocketCAN (--can IFACE) or CAN frames in UDP datagrams
// (--can-udp HOST:PORT: a gateway, or `tactus peer`). Exit: 0 done; 1 the board did not
// answer, or not on its new base; 2 bad usage or a bus that would not open.
#include <CLI/CLI.hpp>
#include <chrono>
#include <iostream>
#include <memory>
#include <string>
#include <thread>

#include "hal/drivers/datagram_can_bus.h"
#include "hal/linux/monotonic_clock.h"
#include "hal/linux/socketcan_bus.h"
#include "hal/linux/udp_port.h"
#include "host/ati_board.h"
#include "host/cli_args.h"
#include "host/commands.h"

namespace tactus::host {
namespace {

int Fail(const std::string& message) { return cli::Fail("ati", message); }

constexpr const char* kHelp =
    "Reads the ATI Net CAN OEM board's identity (serial, firmware, units, counts per unit, the "
    "calibration matrix's diagonal, the status word); with --set-bitrate or --set-base sets "
    "them on the board (opcodes 0xE, 0xD) and resets it (0xC). A board as it ships runs at "
    "250000 bit/s on base 0x20; tactus-fw polls it every millisecond, which needs 1000000 "
    "(docs/hardware.md). Exit: 0 done, 1 the board did not answer (or not on its new base), "
    "2 bad usage or a bus that would not open.";

// An integer in decimal or 0x hexadecimal, lo..hi.
bool ParseId(const std::string& text, long lo, long hi, long& value) {
  if (text.rfind("0x", 0) == 0 || text.rfind("0X", 0) == 0) {
    char* end = nullptr;
    value = std::strtol(text.c_str() + 2, &end, 16);
    return end != text.c_str() + 2 && *end == '\0' && value >= lo && value <= hi;
  }
  return cli::ParseLong(text, lo, hi, value);
}

}  // namespace

int AtiCommand(int argc, char** argv, const HostConfig& config) {
  const config::Devices& devices = config.settings.devices;
  std::string can = devices.can, can_udp = devices.can_udp, bind = devices.bind;
  std::string base_text = std::to_string(devices.ati_base), new_base_text;
  long calibration = devices.ati_calibration;
  std::uint32_t bitrate = 0;
  CLI::App app{kHelp, "tactus ati"};
  app.add_option("--can", can, "the board's SocketCAN interface (devices.can)");
  app.add_option("--can-udp", can_udp,
                 "or: its CAN frames in UDP datagrams at HOST:PORT (devices.can_udp)");
  app.add_option("--bind", bind, "the local address for --can-udp (devices.bind)")
      ->capture_default_str();
  app.add_option("--base", base_text,
                 "the base ID the board answers on now, 0..127 or 0x00..0x7F (devices.ati_base; "
                 "as shipped 0x20)")
      ->capture_default_str();
  app.add_option("--calibration", calibration, "the calibration to read, 0..15")
      ->capture_default_str();
  app.add_option("--set-bitrate", bitrate,
                 "set the board's bit rate: 2000000, 1000000, 500000 or 250000 (then bring the "
                 "interface to it: the command prints how)");
  app.add_option("--set-base", new_base_text, "set the board's base ID, 0..127 or 0x00..0x7F");
  if (const int rc = cli::Parse(app, argc, argv, "ati"); rc >= 0) return rc;
  if (app.count("--can") > 0 && app.count("--can-udp") > 0)
    return Fail("give one bus: --can IFACE or --can-udp HOST:PORT");
  if (app.count("--can-udp") > 0) can.clear();
  if (app.count("--can") > 0) can_udp.clear();
  if (can.empty() == can_udp.empty())
    return Fail(
        "give the board's bus: --can IFACE or --can-udp HOST:PORT (or devices.can, "
        "devices.can_udp in --config)");
  AtiBoardPlan plan;
  long base = 0, new_base = -1;
  if (!ParseId(base_text, 0, 127, base)) return Fail("--base wants 0..127 or 0x00..0x7F");
  if (!new_base_text.empty() && !ParseId(new_base_text, 0, 127, new_base))
    return Fail("--set-base wants 0..127 or 0x00..0x7F");
  if (calibration < 0 || calibration > 15) return Fail("--calibration wants 0..15");
  plan.base = static_cast<std::uint8_t>(base);
  plan.calibration = static_cast<std::uint8_t>(calibration);
  plan.set_bitrate = bitrate;
  plan.set_base = static_cast<int>(new_base);
  plan.interface = can.empty() ? "can0" : can;

  std::unique_ptr<hal::SocketCanBus> socketcan;
  hal::UdpPort udp;
  std::unique_ptr<hal::DatagramCanBus> tunnel;
  hal::CanBus* bus = nullptr;
  if (!can.empty()) {
    socketcan = std::make_unique<hal::SocketCanBus>();
    hal::SocketCanConfig sc;
    sc.interface = can;
    const std::string error = socketcan->Open(sc);
    if (!error.empty()) return Fail("the CAN bus: " + error);
    bus = socketcan.get();
  } else {
    const std::size_t colon = can_udp.rfind(':');
    long port = 0;
    if (colon == std::string::npos || colon == 0 ||
        !cli::ParseLong(can_udp.substr(colon + 1), 1, 65535, port))
      return Fail("--can-udp wants HOST:PORT, not '" + can_udp + "'");
    hal::UdpConfig uc;
    uc.bind_address = bind;
    uc.peer_address = can_udp.substr(0, colon);
    uc.peer_port = static_cast<std::uint16_t>(port);
    const std::string error = udp.Open(uc);
    if (!error.empty()) return Fail("the CAN-over-UDP port: " + error);
    tunnel = std::make_unique<hal::DatagramCanBus>(udp);
    bus = tunnel.get();
  }
  hal::MonotonicClock clock;
  const AtiTick tick = [&clock] {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return clock.NowNs();
  };
  AtiBoardOutcome outcome;
  const std::string problem = RunAtiBoard(*bus, plan, tick, outcome);
  std::cout << outcome.report;
  if (!problem.empty()) {
    std::cerr << "tactus ati: " << problem << "\n";
    return outcome.refused ? 2 : 1;
  }
  return 0;
}

}  // namespace tactus::host
