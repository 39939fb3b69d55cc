// Processor-in-the-loop image for mps2-an500 (QEMU): the core's Controller alone on the
// M7; its devices (the arm and the F/T sensor) are simulated on the host, which sends each
// 1 kHz step's inputs over UART0 with the host link (common/host_link.h,
// common/pil_messages.h) and applies the outputs this image sends back. Run by
// `tactus explore --rig qemu` (host/pil_rig.h), which starts QEMU with UART0 on its pipes.
//
// The configuration is the default run's (hal/sim/rig_loop.h: the rig's nominal arm, tool
// and rates, the object expected at x = 450 mm), built here from the same function the
// host uses; no simulation runs on the target.
//
// Exit status: 0 after a summary was asked for and sent; 3 the link failed (too many
// corrupt frames in a row).
#include <cstdint>

#include "common/host_link.h"
#include "common/pil_messages.h"
#include "firmware/boards/mps2_an500/uart.h"
#include "firmware/config/robot.h"
#include "firmware/core/controller.h"
#include "firmware/node/fw_node.h"

namespace {

using tactus::Controller;
using tactus::ControllerInputs;
using tactus::ControllerOutputs;
namespace link = tactus::link;

Controller g_controller;  // static: its ~28 KB stay off the stack

void Send(link::FrameType type, const std::uint8_t* payload, std::size_t length,
          std::uint8_t& sequence) {
  std::uint8_t frame[link::kMaxFrameBytes];
  const std::size_t n = link::EncodeFrame(type, sequence++, payload, length, frame);
  tactus::board::UartWrite(frame, n);
}

ControllerInputs ToCore(const link::PilInputs& m) {
  ControllerInputs in;
  in.now_ns = m.now_ns;
  in.ft_new = m.ft_new;
  in.ft_raw.force = tactus::Vec3(m.ft_raw[0], m.ft_raw[1], m.ft_raw[2]);
  in.ft_raw.torque = tactus::Vec3(m.ft_raw[3], m.ft_raw[4], m.ft_raw[5]);
  in.ft_device_status = m.ft_device_status;
  in.joints_new = m.joints_new;
  for (int i = 0; i < 6; ++i) in.joints(i) = m.joints[static_cast<std::size_t>(i)];
  in.arm_cycle = m.arm_cycle;
  in.arm_status = static_cast<tactus::Status>(m.arm_status);
  in.link_alive = m.link_alive;
  in.command = static_cast<tactus::Command>(m.command);
  return in;
}

}  // namespace

int main(int, char**) {
  tactus::board::UartInit();
  // The default robot's controller (firmware/config/robot.h), the object expected where the
  // host's rig places it.
  if (g_controller.Configure(tactus::config::ControllerConfigFor(
          tactus::config::Robot(), tactus::Vec3(0.45, 0.0, 0.0))) != tactus::Status::kOk) {
    return 2;
  }
  link::FrameDecoder decoder;
  std::uint8_t sequence = 0;
  std::uint8_t payload[link::kMaxPayload];
  int corrupt_in_a_row = 0;
  for (;;) {
    const tactus::Status s = decoder.Push(tactus::board::UartReadByte());
    if (s == tactus::Status::kBusy) continue;
    link::PilInputs m;
    if (s != tactus::Status::kOk || decoder.frame().type != link::FrameType::kPilInputs ||
        link::Decode(decoder.frame().payload.data(), decoder.frame().length, m) !=
            tactus::Status::kOk) {
      if (++corrupt_in_a_row > 16) return 3;
      continue;
    }
    corrupt_in_a_row = 0;
    const ControllerOutputs out = g_controller.Step(ToCore(m));
    std::size_t n = link::Encode(
        tactus::fw::ToWire(out, m.want_pose || out.transitioned || out.contact_recorded), payload);
    Send(link::FrameType::kPilOutputs, payload, n, sequence);
    if (m.want_summary) {
      const link::PilSummary summary = tactus::fw::SummaryOf(g_controller);
      n = link::Encode(summary, payload);
      Send(link::FrameType::kPilSummary, payload, n, sequence);
      return 0;
    }
  }
}
