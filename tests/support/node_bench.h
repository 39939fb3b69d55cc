// The firmware node with the real drivers and the simulated devices in lock-step over
// in-memory datagram pipes, with a fault injector at every seam (all transparent until
// set): the F/T sensor, the CAN bus and its link, the MXT link and the host link. Shared by
// the node's tests (tests/unit/node/) and the fault matrix (tests/faults/). Heap-free: the
// node's tests run it on the M7 too.
//
//   sensor:  FwNode <- FaultyFtSensor <- AtiNetCan <- FaultyCanBus <- DatagramCanBus
//            <- FaultyPort <- pipe -> RigPeer (the simulated ATI board)
//   arm:     MxtArm <- FaultyPort <- pipe -> RigPeer (the simulated MELFA controller)
//   link:    FwNode <- FaultyPort <- pipe -> the bench as the host (heartbeat every 20 ms)
#pragma once

#include <cmath>
#include <optional>

#include "firmware/node/fw_node.h"
#include "hal/drivers/ati_netcan.h"
#include "hal/drivers/datagram_can_bus.h"
#include "hal/harness/rig_loop.h"
#include "hal/sim/datagram_pipe.h"
#include "hal/sim/fault_injection.h"
#include "hal/sim/objects.h"
#include "hal/sim/rig_peer.h"

namespace tactus::fw {

struct NodeBench {
  sim::BuiltinObjects objects;
  sim::Scene scene;
  sim::RigConfig rig_config = harness::DefaultRigConfig(3);
  Controller controller;
  sim::DatagramPipe mxt_pipe, can_pipe, link_pipe;
  sim::FaultyPort can_link{can_pipe.a, 11};
  hal::DatagramCanBus tunnel{can_link};
  sim::FaultyCanBus bus{tunnel};
  hal::AtiNetCan ati{bus, hal::AtiNetCanConfig{}};
  sim::FaultyFtSensor sensor{ati};
  sim::FaultyPort mxt_link{mxt_pipe.a, 13};
  hal::MxtArm arm{mxt_link, hal::MxtArmConfig{}};
  sim::FaultyPort host_link{link_pipe.a, 17};
  std::optional<sim::Rig> rig;
  std::optional<sim::RigPeer> peer;
  std::optional<FwNode> node;
  std::uint64_t now_ns = 0;
  std::uint8_t sequence = 0;
  link::FrameDecoder decoder;
  link::Telemetry last;
  std::uint32_t telemetry = 0, summaries = 0, planes = 0, contacts = 0;
  // The largest distance of a recorded contact from the true surface since the last reset.
  double worst_contact_error_m = 0.0;
  link::PilSummary summary;
  link::PlaneMessage plane;  // the last kPlane frame
  std::uint32_t plane_messages = 0;
  bool start = true;  // the heartbeat asks to start until the exploration runs
  Command start_command = Command::kStart;  // or kStartSkills: the host's mission

  // The cylinder at 450, 0 mm; the devices' start-up and the exploration's start. False
  // when something did not come up.
  bool Begin(const char* object = "cylinder") {
    scene.SetObject(objects.Find(object), Iso3(Eigen::Translation3d(0.45, 0.0, 0.0)));
    ControllerConfig c = harness::DefaultControllerConfig(rig_config, scene);
    c.limits.link_timeout_ns = safety::kMaxWatchdogNs;
    if (controller.Configure(c) != Status::kOk) return false;
    const Result<JointVector> q0 = harness::StartJoints(controller);
    if (!q0.ok()) return false;
    rig.emplace(rig_config, scene, q0.value());
    peer.emplace(*rig, mxt_pipe.b, can_pipe.b);
    node.emplace(controller, sensor, arm, host_link, FwNodeConfig{});
    if (ati.Start(0) != Status::kOk || node->Start(0) != Status::kOk) return false;
    for (int i = 0; i < 3000 && last.outputs.state == 0; ++i) Tick();
    start = false;
    return ati.ready() && arm.ready() && last.outputs.state != 0;
  }

  void SendCommand(const link::LinkCommand& c) {
    std::uint8_t payload[link::kMaxPayload], frame[link::kMaxFrameBytes];
    const std::size_t n = link::EncodeFrame(link::FrameType::kCommand, sequence++, payload,
                                            link::Encode(c, payload), frame);
    static_cast<void>(link_pipe.b.Send(frame, n));
  }

  void SendSkill(const link::SkillMessage& m) {
    std::uint8_t payload[link::kMaxPayload], frame[link::kMaxFrameBytes];
    const std::size_t n = link::EncodeFrame(link::FrameType::kSkill, sequence++, payload,
                                            link::Encode(m, payload), frame);
    static_cast<void>(link_pipe.b.Send(frame, n));
  }

  void TakeTelemetry() {
    std::uint8_t bytes[link::kMaxFrameBytes];
    std::size_t n = 0;
    while (link_pipe.b.Receive(bytes, sizeof bytes, n) == Status::kOk) {
      for (std::size_t i = 0; i < n; ++i) {
        if (decoder.Push(bytes[i]) != Status::kOk) continue;
        const link::Frame& f = decoder.frame();
        if (f.type == link::FrameType::kTelemetry &&
            link::Decode(f.payload.data(), f.length, last) == Status::kOk) {
          ++telemetry;
          if (last.outputs.contact_recorded) {
            ++contacts;
            const link::PilContact& k = last.outputs.contact;
            const Vec3 p(static_cast<double>(k.point[0]), static_cast<double>(k.point[1]),
                         static_cast<double>(k.point[2]));
            worst_contact_error_m =
                std::fmax(worst_contact_error_m, std::fabs(scene.QueryObject(p).distance));
          }
          if (last.outputs.transitioned &&
              last.outputs.reason == static_cast<std::uint8_t>(explore::Reason::kPlaneClosed))
            ++planes;
        }
        if (f.type == link::FrameType::kPilSummary &&
            link::Decode(f.payload.data(), f.length, summary) == Status::kOk)
          ++summaries;
        if (f.type == link::FrameType::kPlane &&
            link::Decode(f.payload.data(), f.length, plane) == Status::kOk)
          ++plane_messages;
      }
    }
  }

  // One millisecond: the devices answer, the node ticks, the world steps, the host reads
  // the telemetry and every 20 ms sends its heartbeat.
  void Tick() {
    peer->Service();
    node->Tick(now_ns);
    peer->Service();
    peer->Step();
    TakeTelemetry();
    if (now_ns % 20'000'000 == 0) {
      link::LinkCommand c;
      if (start) c.command = static_cast<std::uint8_t>(start_command);
      SendCommand(c);
    }
    now_ns += 1'000'000;
  }
};

}  // namespace tactus::fw
