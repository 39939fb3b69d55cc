// tactus-fw: the control core as its own Linux process, with real devices or the simulated
// peers (docs/hardware.md, docs/host_link.md). The FwNode (firmware/node/fw_node.h) runs in
// a 1 kHz real-time loop (hal/linux/rt_loop.h) with
//   the F/T sensor:  the ATI Net CAN OEM driver on SocketCAN (--can IFACE) or on CAN frames
//                    in UDP datagrams (--can-udp HOST:PORT: a gateway, or `tactus peer`);
//   the arm:         the MELFA MXT driver over UDP (--mxt HOST:PORT);
//   (the device ports bind to --device-bind, loopback unless told otherwise)
//   the host link:   UDP, bound to --link-bind:--link-port (loopback by default), telemetry
//                    to --host HOST:PORT, commands only from that host; or a Unix-domain
//                    datagram socket on this machine (--link-unix PATH bound here,
//                    --host-unix PATH the host's; hal/linux/unix_port.h); or a serial line
//                    (--link-serial DEVICE[@BAUD], hal/linux/serial_port.h).
// It prints "tactus-fw: link ADDRESS:PORT" once its sockets are open (the port it bound;
// "link unix PATH" or "link DEVICE at BAUD baud" for the others),
// runs until SIGINT, SIGTERM, a quit command or --duration, then prints its figures.
//
// The controller is configured from --config FILE and --set KEY=VALUE (the same TOML file
// tactus reads, firmware/config/parameters.h: the arm model and joint limits, the tool, the
// calibration, the workspace, the core's tuning, the devices; the defaults are the lab's
// nominal RV-7FL, Mini45 and probe) with the object expected at --at; --dump-config prints
// what it would run and exits. The device options override the file's [devices]. Exit: 0
// stopped cleanly; 1 a device never came up; 2 bad usage, a bad configuration or a socket
// that would not open.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "firmware/config/parameters.h"
#include "firmware/config/robot.h"
#include "firmware/linux/config_file.h"
#include "firmware/node/fw_node.h"
#include "hal/drivers/ati_netcan.h"
#include "hal/drivers/datagram_can_bus.h"
#include "hal/drivers/mxt_arm.h"
#include "hal/linux/monotonic_clock.h"
#include "hal/linux/rt_loop.h"
#include "hal/linux/serial_port.h"
#include "hal/linux/socketcan_bus.h"
#include "hal/linux/udp_port.h"
#include "hal/linux/unix_port.h"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void OnSignal(int) { g_stop = 1; }

int Fail(const std::string& message) {
  std::fprintf(stderr, "tactus-fw: %s\n", message.c_str());
  return 2;
}

// "HOST:PORT" (IPv4 dotted quad, port 1..65535).
bool ParseEndpoint(const std::string& text, std::string& host, std::uint16_t& port) {
  const std::size_t colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0) return false;
  char* end = nullptr;
  const long p = std::strtol(text.c_str() + colon + 1, &end, 10);
  if (end == text.c_str() + colon + 1 || *end != '\0' || p < 1 || p > 65535) return false;
  host = text.substr(0, colon);
  port = static_cast<std::uint16_t>(p);
  return true;
}

int Run(int argc, char** argv) {
  std::string mxt_text = "192.168.0.20:10000", can_iface, can_udp_text, host_text;
  std::string link_bind = "127.0.0.1";
  int link_port = 10100;
  std::vector<double> at_mm = {450.0, 0.0, 0.0};
  double duration_s = 0.0;
  int priority = 80;
  bool no_rt = false, quiet = false;
  double silence_ms = 0.0;
  CLI::App app{
      "The control core as a Linux process: the ATI F/T sensor on CAN, the MELFA arm on "
      "MXT, the host link on UDP (docs/hardware.md).",
      "tactus-fw"};
  app.add_option("--mxt", mxt_text, "the MELFA controller's MXT address HOST:PORT")
      ->capture_default_str();
  app.add_option("--can", can_iface, "the F/T sensor's SocketCAN interface (e.g. can0)");
  app.add_option("--can-udp", can_udp_text,
                 "or: the F/T sensor's CAN frames in UDP datagrams at HOST:PORT");
  app.add_option("--link-bind", link_bind, "the host link's local address")->capture_default_str();
  std::string device_bind = "127.0.0.1";
  app.add_option("--device-bind", device_bind,
                 "the local address of the MXT and CAN-over-UDP ports: this PC's address on the "
                 "robot's network for real devices")
      ->capture_default_str();
  app.add_option("--link-port", link_port, "the host link's local port (0: any free one)")
      ->capture_default_str();
  std::string serial_text;
  app.add_option("--host", host_text,
                 "the host's HOST:PORT (telemetry goes there; commands are taken from it alone)");
  app.add_option("--link-serial", serial_text,
                 "or: the host link on a serial line DEVICE[@BAUD] (default 921600 baud)");
  std::string link_unix, host_unix;
  app.add_option("--link-unix", link_unix,
                 "or: the host link on a Unix datagram socket bound at PATH (with --host-unix)");
  app.add_option("--host-unix", host_unix,
                 "the host's Unix socket PATH (telemetry goes there; commands from it alone)");
  app.add_option("--at", at_mm, "X,Y,Z: where the object is expected, mm (base frame)")
      ->delimiter(',')
      ->expected(3);
  app.add_option("--duration", duration_s, "stop after this many seconds (0: run until stopped)");
  app.add_option("--rt-priority", priority, "SCHED_FIFO priority, 1..99")->capture_default_str();
  app.add_flag("--no-rt", no_rt, "normal scheduling, no memory locking");
  app.add_option("--tolerate-silence", silence_ms,
                 "ms a device may go silent before the supervisor holds (1..100; default: 5 ms "
                 "for the F/T sensor, 30 ms and 3 missed MXT cycles for the arm); for a host "
                 "without real-time guarantees, such as a virtual machine");
  app.add_flag("--quiet", quiet, "only warnings and errors");
  std::string config_path;
  std::vector<std::string> assignments;
  bool dump_config = false;
  app.add_option("--config", config_path,
                 "the configuration file (TOML; `tactus config --dump` lists its keys)");
  app.add_option("--set", assignments,
                 "KEY=VALUE over the file's (repeatable), e.g. "
                 "tool.tip_radius_mm=8");
  app.add_flag("--dump-config", dump_config, "print the configuration it would run, and exit");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  tactus::config::Settings settings;
  if (!config_path.empty()) {
    const std::string problem = tactus::config::LoadSettingsFile(config_path, settings);
    if (!problem.empty()) return Fail(problem);
  }
  for (const std::string& a : assignments) {
    const std::string problem = tactus::config::SetSetting(a, settings);
    if (!problem.empty()) return Fail(problem);
  }
  // The command line's devices over the file's, as keys: what --dump-config prints is what
  // runs.
  std::vector<std::string> overrides;
  if (app.count("--mxt") > 0) overrides.push_back("devices.mxt=" + mxt_text);
  if (app.count("--can") > 0) {
    overrides.push_back("devices.can=" + can_iface);
    overrides.emplace_back("devices.can_udp=");
  }
  if (app.count("--can-udp") > 0) {
    overrides.push_back("devices.can_udp=" + can_udp_text);
    overrides.emplace_back("devices.can=");
  }
  if (app.count("--device-bind") > 0) overrides.push_back("devices.bind=" + device_bind);
  if (app.count("--rt-priority") > 0)
    overrides.push_back("devices.rt_priority=" + std::to_string(priority));
  for (const std::string& a : overrides) {
    const std::string problem = tactus::config::SetSetting(a, settings);
    if (!problem.empty()) return Fail(problem);
  }
  if (silence_ms != 0.0 && !(silence_ms >= 1.0 && silence_ms <= 100.0))
    return Fail("--tolerate-silence wants 1 to 100 ms");
  if (silence_ms > 0.0) {  // both watchdogs (the MXT driver's missed cycles below)
    const auto ns = static_cast<std::uint64_t>(std::llround(silence_ms * 1e6));
    settings.controller.limits.ft_timeout_ns = ns;
    settings.controller.limits.arm_timeout_ns = ns;
  }
  if (dump_config) {
    std::printf("# tactus-fw's configuration (tactus-fw --dump-config)\n%s",
                tactus::config::DumpSettings(settings).c_str());
    return 0;
  }
  const tactus::config::Devices& devices = settings.devices;
  mxt_text = devices.mxt;
  can_iface = devices.can;
  can_udp_text = devices.can_udp;
  device_bind = devices.bind;
  priority = static_cast<int>(devices.rt_priority);
  std::string mxt_host, host_host, can_host;
  std::uint16_t mxt_port = 0, host_port = 0, can_port = 0;
  if (!ParseEndpoint(mxt_text, mxt_host, mxt_port)) return Fail("--mxt wants HOST:PORT");
  if (link_unix.empty() != host_unix.empty())
    return Fail("a Unix host link wants both --link-unix PATH and --host-unix PATH");
  if (int{!host_text.empty()} + int{!serial_text.empty()} + int{!link_unix.empty()} != 1)
    return Fail(
        "give the host link, one of: --host HOST:PORT, --link-unix PATH --host-unix PATH, or "
        "--link-serial DEVICE[@BAUD]");
  if (!host_text.empty() && !ParseEndpoint(host_text, host_host, host_port))
    return Fail("--host wants HOST:PORT");
  tactus::hal::SerialConfig serial_config;
  if (!serial_text.empty()) {
    const std::size_t at = serial_text.rfind('@');
    serial_config.device = serial_text.substr(0, at);
    if (at != std::string::npos) {
      char* end = nullptr;
      const unsigned long baud = std::strtoul(serial_text.c_str() + at + 1, &end, 10);
      if (end == serial_text.c_str() + at + 1 || *end != '\0' || baud > 4'000'000)
        return Fail("--link-serial wants DEVICE[@BAUD]");
      serial_config.baud = static_cast<std::uint32_t>(baud);
    }
  }
  if (can_iface.empty() == can_udp_text.empty())
    return Fail(
        "give the F/T sensor's bus, one of: --can IFACE or --can-udp HOST:PORT (or "
        "devices.can, devices.can_udp in --config)");
  if (!can_udp_text.empty() && !ParseEndpoint(can_udp_text, can_host, can_port))
    return Fail("--can-udp wants HOST:PORT");
  if (link_port < 0 || link_port > 65535) return Fail("--link-port wants 0..65535");
  if (priority < 1 || priority > 99) return Fail("--rt-priority wants 1..99");
  if (duration_s < 0.0) return Fail("--duration wants a positive number of seconds");

  // The controller: the configuration's robot and tuning, the object expected at --at.
  tactus::ControllerConfig config = tactus::config::ControllerConfigFor(
      settings, tactus::Vec3(at_mm[0] * 1e-3, at_mm[1] * 1e-3, at_mm[2] * 1e-3));
  config.limits.link_timeout_ns = tactus::safety::kMaxWatchdogNs;  // the host must be heard
  tactus::hal::MxtArmConfig arm_config;
  if (silence_ms > 0.0) {
    arm_config.hold_after_missed = static_cast<std::uint32_t>(
        std::max(3.0, std::floor(silence_ms * 1e-3 / config.arm_cycle_s)));
  }
  static tactus::Controller controller;  // static: its ~28 KB stay off the stack
  if (controller.Configure(config) != tactus::Status::kOk)
    return Fail("the controller's configuration is invalid");

  // The ports.
  tactus::hal::UdpPort mxt_port_udp, can_port_udp, link;
  tactus::hal::UdpConfig mc;
  const auto loopback = [](const std::string& a) { return a.rfind("127.", 0) == 0; };
  if (loopback(device_bind) && !loopback(mxt_host)) {
    return Fail("the arm at " + mxt_host + " cannot be reached from --device-bind " + device_bind +
                ": give --device-bind with this PC's address on the robot's network");
  }
  if (loopback(device_bind) && !can_host.empty() && !loopback(can_host)) {
    return Fail("the CAN gateway at " + can_host + " cannot be reached from --device-bind " +
                device_bind + ": give --device-bind with this PC's address on its network");
  }
  mc.bind_address = device_bind;
  mc.peer_address = mxt_host;
  mc.peer_port = mxt_port;
  std::string error = mxt_port_udp.Open(mc);
  if (!error.empty()) return Fail("the MXT port: " + error);
  std::unique_ptr<tactus::hal::SocketCanBus> socketcan;
  std::unique_ptr<tactus::hal::DatagramCanBus> tunnel;
  tactus::hal::CanBus* bus = nullptr;
  if (!can_iface.empty()) {
    socketcan = std::make_unique<tactus::hal::SocketCanBus>();
    tactus::hal::SocketCanConfig sc;
    sc.interface = can_iface;
    sc.bitrate = devices.can_bitrate;
    error = socketcan->Open(sc);
    if (!error.empty()) return Fail("the CAN bus: " + error);
    bus = socketcan.get();
  } else {
    tactus::hal::UdpConfig cc;
    cc.bind_address = device_bind;
    cc.peer_address = can_host;
    cc.peer_port = can_port;
    error = can_port_udp.Open(cc);
    if (!error.empty()) return Fail("the CAN-over-UDP port: " + error);
    tunnel = std::make_unique<tactus::hal::DatagramCanBus>(can_port_udp);
    bus = tunnel.get();
  }
  tactus::hal::SerialPort serial;
  tactus::hal::UnixPort unix_link;
  tactus::hal::DatagramPort* host_link = &link;
  if (!link_unix.empty()) {
    error = unix_link.Open({link_unix, host_unix});
    if (!error.empty()) return Fail("the host link: " + error);
    host_link = &unix_link;
    std::printf("tactus-fw: link unix %s\n", link_unix.c_str());
  } else if (serial_text.empty()) {
    tactus::hal::UdpConfig lc;
    lc.bind_address = link_bind;
    lc.bind_port = static_cast<std::uint16_t>(link_port);
    lc.peer_address = host_host;
    lc.peer_port = host_port;
    error = link.Open(lc);
    if (!error.empty()) return Fail("the host link: " + error);
    std::printf("tactus-fw: link %s:%u\n", link_bind.c_str(), unsigned{link.local_port()});
  } else {
    error = serial.Open(serial_config);
    if (!error.empty()) return Fail("the host link: " + error);
    host_link = &serial;
    std::printf("tactus-fw: link %s at %u baud\n", serial_config.device.c_str(),
                unsigned{serial_config.baud});
  }
  if (!quiet) {
    const tactus::config::Robot& r = settings.robot;
    const tactus::Vec3 tip = r.tool.tip_centre * 1e3;
    std::printf(
        "tactus-fw: %s, tip radius %.2f mm at [%.1f, %.1f, %.1f] mm, tool %.3f kg%s, "
        "force limit %.1f N\n",
        r.arm.name, r.tool.tip_radius * 1e3, tip.x(), tip.y(), tip.z(),
        settings.calibration.valid ? settings.calibration.tool_mass_kg : r.tool_mass_kg,
        settings.calibration.valid ? " (calibrated)" : "", config.limits.force_limit_n);
  }
  std::fflush(stdout);

  // The devices and the node.
  tactus::hal::AtiNetCanConfig ati_config;
  ati_config.base = static_cast<std::uint8_t>(devices.ati_base);
  ati_config.calibration = static_cast<std::uint8_t>(devices.ati_calibration);
  tactus::hal::AtiNetCan sensor(*bus, ati_config);
  tactus::hal::MxtArm arm(mxt_port_udp, arm_config);
  tactus::hal::RtLoop loop;
  tactus::hal::RtLoopConfig rc;
  rc.priority = priority;
  rc.lock_memory = !no_rt;
  const std::string warnings = no_rt ? std::string() : loop.Setup(rc);
  if (!warnings.empty()) std::fprintf(stderr, "tactus-fw: %s", warnings.c_str());
  tactus::fw::FwNodeConfig nc;
  nc.arm_cycle_ns = static_cast<std::uint64_t>(std::llround(config.arm_cycle_s * 1e9));
  nc.realtime = loop.realtime();
  tactus::fw::FwNode node(controller, sensor, arm, *host_link, nc);
  tactus::hal::MonotonicClock clock;
  const std::uint64_t t0 = clock.NowNs();
  if (sensor.Start(0) != tactus::Status::kOk || node.Start(0) != tactus::Status::kOk)
    return Fail("the drivers' configuration is invalid");

  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  const std::uint64_t max_cycles =
      duration_s > 0.0 ? static_cast<std::uint64_t>(duration_s * 1000.0) : UINT64_MAX;
  loop.Run(
      [&](std::uint64_t) {
        node.Tick(clock.NowNs() - t0);
        return g_stop == 0 && !node.quit_requested();
      },
      max_cycles);
  const std::string timing = loop.Summary();  // before Restore: it names the scheduling
  loop.Restore();

  const tactus::fw::FwNodeCounters& n = node.counters();
  const tactus::hal::MxtArmCounters& a = arm.counters();
  const tactus::hal::AtiNetCanCounters& s = sensor.counters();
  if (!quiet) {
    std::printf("tactus-fw: %s\n", timing.c_str());
    std::printf(
        "tactus-fw: %u ticks, %u samples, %u arm cycles (%u replies, %u missed, %u late, "
        "%u refused, %u links lost, %u handshakes again), %u commands (%u "
        "rejected), %u telemetry (%u dropped), sensor %u missed polls, %u malformed\n",
        n.ticks, n.samples, n.arm_cycles, n.arm_replies, a.missed, a.late, a.refused_jumps,
        a.links_lost, a.rehandshakes, n.commands, n.rejected, n.telemetry, n.telemetry_busy,
        s.missed_polls, s.malformed);
    const tactus::hal::AtiNetCanInfo& board = sensor.info();
    std::printf(
        "tactus-fw: F/T board %s firmware %u.%u build %u%s; %u resets on CAN errors, %u samples "
        "after a watchdog reset (status bit 0: the manual says replace the board), %u with an "
        "invalid configuration (bit 8)%s%s\n",
        board.serial[0] != '\0' ? board.serial.data() : "(no identity)",
        unsigned{board.firmware_major}, unsigned{board.firmware_minor},
        unsigned{board.firmware_build},
        board.legacy ? " (before 3.7: 1,000,000 counts per unit, the configured units)" : "",
        s.resets, s.watchdog, s.invalid_config, sensor.offline() ? "; offline: " : "",
        sensor.offline() ? tactus::hal::AtiOfflineReasonName(sensor.offline_reason()) : "");
    std::fflush(stdout);
  }
  return sensor.ready() && arm.ready() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Run(argc, argv);
  } catch (const std::exception& e) {  // std::bad_alloc, or a CLI11 failure beyond parsing
    std::fprintf(stderr, "tactus-fw: %s\n", e.what());
    return 2;
  }
}
