// A simulated MELFA robot controller's MXT side (REFERENCE.md section 4): it answers each
// packet with its joint position and the packet's counter, and follows MOVE joint commands.
// Like the real controller it stops (and answers no more) when a command jumps further in
// one cycle than its limit. MxtSimLink is the in-memory DatagramPort to it, with the
// fault knobs of the fault matrix (lost replies, late replies). Heap-free.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "common/math.h"
#include "hal/datagram_port.h"
#include "hal/drivers/mxt_packet.h"

namespace tactus::sim {

class MxtControllerSim {
 public:
  explicit MxtControllerSim(const Vec6& joints = Vec6::Zero(), double max_step_rad = 0.05)
      : joints_(joints), max_step_rad_(max_step_rad) {}

  // One packet in; true with a 196-byte reply in `out`. Malformed packets are ignored.
  bool Handle(const std::uint8_t* in, std::size_t length, std::uint8_t* out);

  // What the replies report from now on: the measured joints of an arm simulated elsewhere
  // (the loopback rig's peer). Until called, replies report the last accepted command.
  void Report(const Vec6& measured) {
    reported_ = measured;
    report_measured_ = true;
  }

  const Vec6& joints() const { return joints_; }  // the last accepted command
  bool stopped() const { return stopped_; }       // a jump stopped it
  std::uint32_t moves() const { return moves_; }
  double largest_step_rad() const { return largest_step_; }

 private:
  Vec6 joints_;
  Vec6 reported_ = Vec6::Zero();
  bool report_measured_ = false;
  double max_step_rad_;
  bool stopped_ = false;
  std::uint32_t moves_ = 0;
  double largest_step_ = 0.0;
};

class MxtSimLink final : public hal::DatagramPort {
 public:
  explicit MxtSimLink(MxtControllerSim& controller) : controller_(controller) {}

  bool drop_replies = false;  // every reply is lost
  bool late_replies = false;  // each reply arrives one cycle late

 private:
  Status DoSend(const std::uint8_t* data, std::size_t length) override;
  Status DoReceive(std::uint8_t* data, std::size_t capacity, std::size_t& length) override;
  const hal::DatagramCounters& DoCounters() const override { return counters_; }

  MxtControllerSim& controller_;
  hal::DatagramCounters counters_;
  std::array<std::uint8_t, hal::mxt::kPacketBytes> ready_{}, held_{};
  bool has_ready_ = false, has_held_ = false;
};

}  // namespace tactus::sim
