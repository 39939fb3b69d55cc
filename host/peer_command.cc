// tactus peer: the simulated rig as real devices on the network, in real time (the loopback
// rig's far end; docs/hardware.md). The world of `tactus explore` (arm, object, contact,
// F/T sensor with noise, bias and drift) steps at 1 kHz of wall time; a simulated MELFA
// controller answers MXT on one UDP port and the simulated ATI board answers CAN frames in
// UDP datagrams on another (hal/sim/rig_peer.h). tactus-fw drives both.
//
// Prints "tactus peer: mxt ADDRESS:PORT can ADDRESS:PORT" once listening, and at the end
// (SIGINT, SIGTERM or --duration) one line of ground truth:
// "tactus peer: truth max_force_n=... max_penetration_m=... moves=... largest_step_rad=...
// arm_stopped=0|1 arm_refused=... mxt_packets=... can_requests=... malformed=... late_steps=...".
#include <poll.h>
#include <time.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "hal/drivers/ati_netcan.h"
#include "hal/harness/exploration_scene.h"
#include "hal/harness/rig_loop.h"
#include "hal/linux/rt_loop.h"
#include "hal/linux/udp_port.h"
#include "hal/sim/rig_peer.h"
#include "host/cli_args.h"
#include "host/commands.h"
#include "host/object_files.h"
#include "host/run_folder.h"

namespace tactus::host {

const char* const kPeerHelp =
    "Runs the simulated rig in real time as networked devices: a MELFA controller speaking "
    "MXT and an ATI Net CAN board (CAN frames in UDP datagrams), for tactus-fw (the loopback "
    "rig, `tactus explore --rig loopback`, starts it). Faults for tests: --lose-mxt-after, "
    "--late-mxt-after, --lose-can-after, --ft-watchdog-after (seconds after the first MOVE). Exit: "
    "0 stopped, 2 bad "
    "usage.";

namespace {

volatile std::sig_atomic_t g_stop = 0;
void OnSignal(int) { g_stop = 1; }

int Fail(const std::string& message) { return cli::Fail("peer", message); }

std::uint64_t NowNs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1'000'000'000ULL +
         static_cast<std::uint64_t>(ts.tv_nsec);
}

}  // namespace

int PeerCommand(int argc, char** argv, const HostConfig& config) {
  std::string object = config.explore.object, at_text, bind = "127.0.0.1";
  std::uint64_t seed = config.explore.seed;
  int mxt_port = 10000, can_port = 10001;
  double duration_s = 0.0, lose_mxt_s = -1.0, mxt_back_s = -1.0, late_mxt_s = -1.0,
         lose_can_s = -1.0, ft_watchdog_s = -1.0;
  bool no_rt = false;
  CLI::App app{kPeerHelp, "tactus peer"};
  app.add_option("--object", object, "as tactus explore --object")->capture_default_str();
  app.add_option("--at", at_text, "X,Y[,YAW]: the object's place, mm and degrees (450,0,0)");
  app.add_option("--seed", seed, "seeds every noise source")->capture_default_str();
  app.add_option("--bind", bind, "the address both ports listen on")->capture_default_str();
  app.add_option("--mxt-port", mxt_port, "the MXT port (0: any free one)")->capture_default_str();
  app.add_option("--can-port", can_port, "the CAN-over-UDP port (0: any free one)")
      ->capture_default_str();
  app.add_option("--duration", duration_s, "stop after this many seconds (0: until stopped)");
  app.add_option("--lose-mxt-after", lose_mxt_s, "lose every MXT reply from S s on");
  app.add_option("--mxt-back-after", mxt_back_s,
                 "answer MXT again from S s on (the controller back after --lose-mxt-after)");
  app.add_option("--late-mxt-after", late_mxt_s,
                 "send every MXT reply one packet late from S s on");
  app.add_option("--lose-can-after", lose_can_s, "lose every ATI reply from S s on");
  app.add_option("--ft-watchdog-after", ft_watchdog_s,
                 "the ATI board reports a watchdog reset (status bit 0) from S s on");
  app.add_flag("--no-rt", no_rt, "normal scheduling");
  if (const int rc = cli::Parse(app, argc, argv, "peer"); rc >= 0) return rc;
  RunInfo info{object, seed, 450.0, 0.0, 0.0};
  if (!at_text.empty()) {
    std::vector<double> v;
    if (!cli::ParseDoubles(at_text, v) || (v.size() != 2 && v.size() != 3))
      return Fail("--at wants X,Y in millimetres, optionally ,YAW in degrees");
    info.at_x_mm = v[0];
    info.at_y_mm = v[1];
    info.yaw_deg = v.size() == 3 ? v[2] : 0.0;
  }
  if (mxt_port < 0 || mxt_port > 65535 || can_port < 0 || can_port > 65535)
    return Fail("--mxt-port and --can-port want 0..65535");
  static ObjectStore objects;
  const sim::Shape* shape = nullptr;
  const std::string unknown = ResolveObject(object, objects, shape);
  if (!unknown.empty()) return Fail(unknown);
  sim::Scene scene;
  scene.SetObject(shape, WorldFromObject(info));
  sim::RigConfig rig_config = harness::RigConfigFor(config.settings.robot, seed);
  rig_config.material.kinetic_friction = config.rig.kinetic_friction;
  rig_config.material.static_friction = config.rig.static_friction;
  rig_config.material.stiffness_n_per_m = config.rig.stiffness_n_per_m;
  if (rig_config.Validate() != Status::kOk) return Fail("the rig configuration is invalid");
  // The arm starts where the explorer wants it (as in tactus explore).
  static Controller planner;
  if (planner.Configure(harness::DefaultControllerConfig(rig_config, scene, config.settings)) !=
      Status::kOk)
    return Fail("the controller configuration is invalid");
  const Result<JointVector> q0 = harness::StartJoints(planner);
  if (!q0.ok()) return Fail("the start position is out of the arm's reach");
  const auto rig = std::make_unique<sim::Rig>(rig_config, scene, q0.value());
  const std::string refused = sim::CheckScene(scene, harness::ExplorationLimits(planner, *rig));
  if (!refused.empty()) return Fail("the rig refuses the scene: " + refused);

  hal::UdpPort mxt, can;
  hal::UdpConfig uc;
  uc.bind_address = bind;
  uc.peer_address = bind;  // replies go to the last sender from that address
  uc.bind_port = static_cast<std::uint16_t>(mxt_port);
  std::string error = mxt.Open(uc);
  if (!error.empty()) return Fail("the MXT port: " + error);
  uc.bind_port = static_cast<std::uint16_t>(can_port);
  error = can.Open(uc);
  if (!error.empty()) return Fail("the CAN port: " + error);
  sim::RigPeer peer(*rig, mxt, can);
  hal::RtLoop rt;
  hal::RtLoopConfig rc;
  rc.priority = 70;  // below tactus-fw's 80
  const std::string warnings = no_rt ? std::string() : rt.Setup(rc);
  if (!warnings.empty()) std::fprintf(stderr, "tactus peer: %s", warnings.c_str());
  std::printf("tactus peer: mxt %s:%u can %s:%u\n", bind.c_str(), unsigned{mxt.local_port()},
              bind.c_str(), unsigned{can.local_port()});
  std::fflush(stdout);

  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  const std::uint64_t period = rig->config().sensor.rate_hz > 0.0
                                   ? static_cast<std::uint64_t>(1e9 / rig->config().sensor.rate_hz)
                                   : 1'000'000;
  const std::uint64_t start = NowNs();
  std::uint64_t next = start + period, first_move = 0, late_steps = 0;
  pollfd fds[2] = {{mxt.fd(), POLLIN, 0}, {can.fd(), POLLIN, 0}};
  auto after = [&](double s, std::uint64_t now) {
    return s >= 0.0 && first_move != 0 && now >= first_move + static_cast<std::uint64_t>(s * 1e9);
  };
  while (g_stop == 0) {
    std::uint64_t now = NowNs();
    if (duration_s > 0.0 && now - start > static_cast<std::uint64_t>(duration_s * 1e9)) break;
    if (now < next) {
      const std::uint64_t wait = next - now;
      timespec ts{static_cast<time_t>(wait / 1'000'000'000ULL),
                  static_cast<long>(wait % 1'000'000'000ULL)};
      ppoll(fds, 2, &ts, nullptr);
    }
    if (first_move == 0 && peer.truth().moves > 0) first_move = NowNs();
    now = NowNs();
    peer.faults.lose_mxt_replies = after(lose_mxt_s, now) && !after(mxt_back_s, now);
    peer.faults.late_mxt_replies = after(late_mxt_s, now);
    peer.faults.lose_can_replies = after(lose_can_s, now);
    peer.faults.board_status = after(ft_watchdog_s, now) ? hal::kAtiWatchdogBit : 0;
    peer.Service();
    while (NowNs() >= next) {
      peer.Step();
      next += period;
      if (NowNs() > next + 50 * period) {  // far behind (stopped, swapped): skip, count
        next = NowNs() + period;
        ++late_steps;
      }
    }
  }
  rt.Restore();
  const sim::RigPeerTruth& t = peer.truth();
  std::printf(
      "tactus peer: truth max_force_n=%.6f max_penetration_m=%.9f moves=%u "
      "largest_step_rad=%.6f arm_stopped=%d arm_refused=%u mxt_packets=%u "
      "can_requests=%u malformed=%u late_steps=%llu\n",
      t.max_force_n, t.max_penetration_m, t.moves, t.largest_step_rad, t.arm_stopped ? 1 : 0,
      t.arm_refused, t.mxt_packets, t.can_requests, t.malformed,
      static_cast<unsigned long long>(late_steps));
  std::fflush(stdout);
  return 0;
}

}  // namespace tactus::host
