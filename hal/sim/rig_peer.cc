#include "hal/sim/rig_peer.h"

#include <cmath>

#include "common/can_datagram.h"

namespace tactus::sim {

RigPeer::RigPeer(Rig& rig, hal::DatagramPort& mxt, hal::DatagramPort& can,
                 const AtiNetCanConfig& board)
    : rig_(rig), mxt_(mxt), can_(can), controller_(rig.arm().position()), board_(board) {
  board_.SetWrench(rig_.sample().raw,
                   static_cast<std::uint16_t>(rig_.sample().device_status | faults.board_status));
}

void RigPeer::Step() {
  static_cast<void>(rig_.Step());
  board_.SetWrench(rig_.sample().raw,
                   static_cast<std::uint16_t>(rig_.sample().device_status | faults.board_status));
  const ContactState& c = rig_.contact();
  const Vec3 total = c.tip.force + c.shaft.force + c.table.force;
  truth_.max_force_n = std::fmax(truth_.max_force_n, total.norm());
  truth_.max_penetration_m =
      std::fmax(truth_.max_penetration_m,
                std::fmax(c.tip.penetration, std::fmax(c.shaft.penetration, c.table.penetration)));
}

void RigPeer::Service() {
  ServiceMxt();
  ServiceCan();
}

void RigPeer::ServiceMxt() {
  std::uint8_t in[hal::mxt::kPacketBytes + 1];
  std::array<std::uint8_t, hal::mxt::kPacketBytes> reply{};
  for (;;) {
    std::size_t n = 0;
    if (mxt_.Receive(in, sizeof in, n) != Status::kOk) return;
    ++truth_.mxt_packets;
    controller_.Report(rig_.JointFeedback());
    const std::uint32_t moves = controller_.moves();
    if (!controller_.Handle(in, n, reply.data())) {
      if (controller_.stopped()) {
        truth_.arm_stopped = true;
      } else {
        ++truth_.malformed;
      }
      continue;
    }
    if (controller_.moves() != moves) {
      ++truth_.moves;
      if (rig_.CommandJoints(controller_.joints()) != Status::kOk) ++truth_.arm_refused;
    }
    truth_.largest_step_rad = controller_.largest_step_rad();
    if (faults.lose_mxt_replies) continue;
    if (faults.late_mxt_replies) {
      if (has_held_) static_cast<void>(mxt_.Send(held_.data(), held_.size()));
      held_ = reply;
      has_held_ = true;
      continue;
    }
    has_held_ = false;
    static_cast<void>(mxt_.Send(reply.data(), reply.size()));
  }
}

void RigPeer::ServiceCan() {
  std::uint8_t bytes[kCanDatagramBytes + 1];
  for (;;) {
    std::size_t n = 0;
    if (can_.Receive(bytes, sizeof bytes, n) != Status::kOk) return;
    CanFrame request;
    if (DecodeCanDatagram(bytes, n, request) != Status::kOk) {
      ++truth_.malformed;
      continue;
    }
    ++truth_.can_requests;
    board_.Handle(request);
    CanFrame reply;
    while (board_.PopReply(reply)) {
      std::uint8_t out[kCanDatagramBytes];
      if (faults.lose_can_replies || !EncodeCanDatagram(reply, out)) continue;
      static_cast<void>(can_.Send(out, sizeof out));
    }
  }
}

}  // namespace tactus::sim
