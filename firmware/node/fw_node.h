// The firmware node: the core's Controller with its real devices, one Tick per sensor
// period (1 kHz). The same object runs in tactus-fw on Linux (firmware/linux/, its ports
// UDP, SocketCAN or serial) and builds for the co-processor; tests run it in lock-step with
// the simulated peers (hal/sim/rig_peer.h). Heap-free, no OS.
//
// Each Tick(now):
//   1. the F/T sensor's Read (the ATI driver collects the last poll's replies, sends the
//      next poll): a sample, or none this tick;
//   2. every arm cycle (3.5 ms), the MXT driver's Cycle with the command the controller
//      computed on the previous arm cycle: the reply's joints, the driver's status (a
//      refused command, or the link lost after its missed replies) go to the controller;
//   3. the host link's waiting frames: commands (start, stop, reset, the host's mission), the
//      host mission's skills (common/fw_messages.h's kSkill), the force limit
//      (bounds-checked by the supervisor: lowered or raised up to its compiled maximum,
//      never beyond), summary and quit requests; any valid command feeds the link
//      watchdog;
//   4. Controller::Step;
//   5. telemetry to the host with every event (transition, contact, trip, done) and every
//      `pose_every` ticks with the pose (the log's rows), and the summary when asked.
// common/fw_messages.h has the messages, docs/host_link.md the protocol.
#pragma once

#include <cstdint>

#include "common/fw_messages.h"
#include "common/host_link.h"
#include "firmware/core/controller.h"
#include "hal/datagram_port.h"
#include "hal/drivers/mxt_arm.h"
#include "hal/ft_sensor.h"

namespace tactus::fw {

// A step's outputs as the link carries them (kPilOutputs; tactus-fw's telemetry and the
// processor-in-the-loop image's answer); `pose` attaches the tip, sensor origin and wrench.
link::PilOutputs ToWire(const ControllerOutputs& o, bool pose);

// The exploration's counters as the link's summary (kPilSummary).
link::PilSummary SummaryOf(const Controller& controller);

struct FwNodeConfig {
  std::uint64_t arm_cycle_ns = 3'500'000;  // MXT cycle (CR800); 7'110'000 on a CR750
  std::uint32_t pose_every = 10;           // ticks between telemetry with the pose
  bool realtime = false;                   // reported in the telemetry's health
};

struct FwNodeCounters {
  std::uint32_t ticks = 0;
  std::uint32_t samples = 0;         // F/T samples read
  std::uint32_t arm_cycles = 0;      // MXT cycles run
  std::uint32_t arm_replies = 0;     // cycles with fresh joints
  std::uint32_t commands = 0;        // valid host commands
  std::uint32_t rejected = 0;        // host commands rejected (layout or limit)
  std::uint32_t skills = 0;          // host skill frames whose layout was good
  std::uint32_t link_corrupt = 0;    // frames that failed the framing checks
  std::uint32_t telemetry = 0;       // telemetry frames sent
  std::uint32_t telemetry_busy = 0;  // telemetry the port refused (dropped)
};

class FwNode {
 public:
  FwNode(Controller& controller, hal::FtSensor& sensor, hal::MxtArm& arm, hal::DatagramPort& link,
         const FwNodeConfig& config)
      : controller_(controller), sensor_(sensor), arm_(arm), link_(link), config_(config) {}

  // Starts the MXT handshake (the sensor's start-up is its driver's: AtiNetCan::Start).
  // kInvalidArgument for a bad configuration.
  Status Start(std::uint64_t now_ns);
  void Tick(std::uint64_t now_ns);

  bool quit_requested() const { return quit_; }
  const FwNodeCounters& counters() const { return counters_; }
  const ControllerOutputs& last() const { return last_; }

 private:
  void TakeLink(ControllerInputs& in);
  void Handle(const link::Frame& frame, ControllerInputs& in);
  void HandleSkill(const link::Frame& frame, ControllerInputs& in);
  void SendTelemetry(const ControllerOutputs& out, bool pose);
  void SendSummary();
  // The planes that closed since the last call, one kPlane frame each.
  void SendPlanes();
  void Send(link::FrameType type, const std::uint8_t* payload, std::size_t length);

  Controller& controller_;
  hal::FtSensor& sensor_;
  hal::MxtArm& arm_;
  hal::DatagramPort& link_;
  FwNodeConfig config_;
  FwNodeCounters counters_;
  link::FrameDecoder decoder_;
  ControllerOutputs last_;
  std::uint64_t now_ns_ = 0;
  std::uint64_t next_arm_ns_ = 0;
  JointVector command_ = JointVector::Zero();
  bool have_command_ = false;
  bool sensor_running_ = false;
  bool last_rejected_ = false;
  std::uint16_t ft_notices_ = 0;  // hal::kFtNotice* seen on any sample since the start
  bool summary_wanted_ = false;
  std::size_t planes_sent_ = 0;
  bool quit_ = false;
  std::uint32_t since_pose_ = 0;
  std::uint8_t sequence_ = 0;
};

}  // namespace tactus::fw
