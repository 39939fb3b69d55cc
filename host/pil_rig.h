// `tactus explore --rig qemu`: the processor in the loop. The core's Controller runs on the
// Cortex-M7 in QEMU (firmware/pil/, image pil_explore_m7.elf), the rig is simulated here,
// and each 1 kHz step crosses the emulated UART0 both ways with the host link
// (common/host_link.h, common/pil_messages.h). QEMU is started with UART0 on its stdin and
// stdout; the step waits for the firmware's answer, so the run is lock-stepped, not real
// time. docs/host_link.md.
#pragma once

#include <cstdint>
#include <string>

#include "common/host_link.h"
#include "common/pil_messages.h"
#include "host/explore_run.h"

namespace tactus::host {

class QemuPilBackend final : public ControllerBackend {
 public:
  QemuPilBackend() = default;
  QemuPilBackend(const QemuPilBackend&) = delete;
  QemuPilBackend& operator=(const QemuPilBackend&) = delete;
  ~QemuPilBackend() override;

  // Starts QEMU with the image; empty, or why not (no qemu-system-arm, no image).
  std::string Start(const std::string& image, const ControllerConfig& config);

  ControllerOutputs Step(sim::Rig& rig, bool start, bool want_pose, Status& arm_status) override;
  std::string Finish(ExploreResult& result) override;

  // Link figures for the summary: frames each way, bytes each way, frames dropped.
  std::uint64_t frames_sent() const { return frames_sent_; }
  std::uint64_t bytes_sent() const { return bytes_sent_; }
  std::uint64_t bytes_received() const { return bytes_received_; }
  const std::string& error() const { return error_; }

 private:
  bool Send(link::FrameType type, const std::uint8_t* payload, std::size_t length);
  bool Receive(link::Frame& frame);

  int pid_ = -1;
  int to_qemu_ = -1;
  int from_qemu_ = -1;
  std::uint8_t sequence_ = 0;
  link::FrameDecoder decoder_;
  Mat3 tool_orientation_ = Mat3::Identity();
  link::PilInputs last_inputs_;
  // The last pose the firmware sent (it sends one only when asked, or with an event).
  Vec3 tip_ = Vec3::Zero();
  Iso3 world_from_sensor_ = Iso3::Identity();
  Wrench wrench_;
  std::uint64_t frames_sent_ = 0, bytes_sent_ = 0, bytes_received_ = 0;
  std::string error_;
};

}  // namespace tactus::host
