// `tactus explore --rig loopback`: the whole system as separate processes in real time on
// this machine. `tactus peer` is the world (the simulated MELFA controller on MXT and the
// simulated ATI board on CAN-over-UDP), `tactus-fw` is the control core with the real
// drivers, and this process is the host: it commands tactus-fw over the host link (UDP,
// common/fw_messages.h) and builds the run folder from its telemetry. Nothing is lock-
// stepped: packets can be late or lost, as on a lab's network (docs/hardware.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "host/explore_run.h"

namespace tactus::host {

struct LoopbackOptions {
  std::string self;                    // this program (started as `tactus peer`)
  std::string fw;                      // tactus-fw
  std::vector<std::string> peer_args;  // after `tactus peer`: object, place, seed, faults
  std::vector<std::string> fw_args;    // after tactus-fw's ports: --at
  double tip_radius_m = 0.004;         // for the contacts' tip points
  double force_limit_n = 0.0;          // sent over the link when > 0
  // After a trip, wait this long (wall seconds), then send a reset and start again, once (an
  // operator at the console; < 0: the run ends at its trip).
  double operator_reset_s = -1.0;
  // The host link on Unix-domain datagram sockets in this folder (host.sock, fw.sock);
  // "": UDP on loopback.
  std::string unix_link_dir;
  bool quiet = false;
};

// What the processes said, besides the result.
struct LoopbackFigures {
  std::uint32_t telemetry = 0;       // frames received
  std::uint32_t telemetry_lost = 0;  // by the sequence numbers
  std::uint32_t commands = 0;        // frames sent
  std::uint32_t rejected = 0;        // commands tactus-fw rejected (its count)
  std::string fw_report;             // tactus-fw's closing lines
  std::string peer_truth;            // the peer's truth line
  double largest_step_rad = 0.0;     // from the truth
  bool arm_stopped = false;          // the simulated controller stopped on a jump
};

// Runs the exploration; "" or why it could not run (a process would not start).
std::string RunLoopback(const LoopbackOptions& loopback, const sim::Scene& scene,
                        const ExploreOptions& options, const ProgressFn& progress,
                        ExploreResult& result, LoopbackFigures& figures);

}  // namespace tactus::host
