// The simulated rig as the devices' far ends, for tactus-fw and the loopback rig: the
// physical world (arm, contact, F/T sensor: hal/sim/rig.h) behind a MELFA controller that
// speaks MXT on one datagram port (hal/sim/mxt_controller_sim.h, reporting the simulated
// arm's measured joints) and the ATI Net CAN OEM board answering on CAN frames carried in
// datagrams on another (common/can_datagram.h, hal/sim/ati_netcan_sim.h).
//
// Step() advances the world by one sensor period; Service() answers every datagram
// waiting on both ports at once, as the devices do. Each MXT MOVE is one arm cycle of the
// simulated arm (its command pipeline moves on per packet). Fault knobs cover the loopback
// rig's lost and late packets. Heap-free.
#pragma once

#include <array>
#include <cstdint>

#include "hal/datagram_port.h"
#include "hal/sim/ati_netcan_sim.h"
#include "hal/sim/mxt_controller_sim.h"
#include "hal/sim/rig.h"

namespace tactus::sim {

struct RigPeerFaults {
  bool lose_mxt_replies = false;  // the MELFA controller's replies are lost
  bool late_mxt_replies = false;  // each reply goes out only after the next packet came
  bool lose_can_replies = false;  // the ATI board's replies are lost
  // Status bits the ATI board sets on every sample besides the rig's own (its status word:
  // e.g. 0x0001, reset by its watchdog; 0x0100, an invalid configuration).
  std::uint16_t board_status = 0;
};

// Ground truth over the run, for reports and tests (tactus-fw never sees it).
struct RigPeerTruth {
  double max_force_n = 0.0;        // largest true contact force on the probe
  double max_penetration_m = 0.0;  // deepest true penetration of tip, shaft or table
  std::uint32_t mxt_packets = 0;
  std::uint32_t moves = 0;         // MOVE commands the controller accepted
  double largest_step_rad = 0.0;   // largest joint change between two MOVEs
  bool arm_stopped = false;        // the controller stopped on a jump (never, if all is well)
  std::uint32_t arm_refused = 0;   // targets the simulated arm refused (limits, speed)
  std::uint32_t can_requests = 0;  // frames the board handled
  std::uint32_t malformed = 0;     // datagrams on either port that did not decode
};

class RigPeer {
 public:
  RigPeer(Rig& rig, hal::DatagramPort& mxt, hal::DatagramPort& can,
          const AtiNetCanConfig& board = {});

  void Step();
  void Service();

  RigPeerFaults faults;
  const RigPeerTruth& truth() const { return truth_; }
  const Rig& rig() const { return rig_; }

 private:
  void ServiceMxt();
  void ServiceCan();

  Rig& rig_;
  hal::DatagramPort& mxt_;
  hal::DatagramPort& can_;
  MxtControllerSim controller_;
  AtiNetCanSim board_;
  RigPeerTruth truth_;
  std::array<std::uint8_t, hal::mxt::kPacketBytes> held_{};
  bool has_held_ = false;
};

}  // namespace tactus::sim
