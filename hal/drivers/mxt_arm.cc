#include "hal/drivers/mxt_arm.h"

#include <cmath>

namespace tactus::hal {

Status MxtArmConfig::Validate() const {
  if (static_cast<std::uint16_t>(extra_feedback) > mxt::kMaxDataType || hold_after_missed == 0 ||
      !(max_step_rad > 0.0) || !std::isfinite(max_step_rad)) {
    return Status::kInvalidArgument;
  }
  return Status::kOk;
}

Status MxtArm::Start() {
  if (config_.Validate() != Status::kOk) return Status::kInvalidArgument;
  started_ = true;
  handshake_done_ = false;
  lost_ = false;
  missed_in_row_ = 0;
  return Status::kOk;
}

bool MxtArm::TakeReplies() {
  bool fresh = false;
  std::size_t length = 0;
  while (port_.Receive(buffer_.data(), buffer_.size(), length) == Status::kOk) {
    mxt::Packet p;
    if (mxt::Decode(buffer_.data(), length, p) != Status::kOk ||
        p.recv_type != mxt::DataType::kJoint) {
      ++counters_.malformed;
      continue;
    }
    if (p.c_count != c_count_) {
      ++counters_.late;
      continue;
    }
    ++counters_.replies;
    for (int j = 0; j < 6; ++j) joints_(j) = double(p.dat.f[static_cast<std::size_t>(j)]);
    extra_ = p.dat_extra[0];
    fresh = true;
  }
  return fresh;
}

void MxtArm::Send() {
  mxt::Packet p;
  p.recv_type = mxt::DataType::kJoint;
  p.recv_extra[0] = config_.extra_feedback;
  if (handshake_done_) {
    p.command = mxt::Command::kMove;
    p.send_type = mxt::DataType::kJoint;
    for (int j = 0; j < 6; ++j)
      p.dat.f[static_cast<std::size_t>(j)] = static_cast<float>(command_(j));
  }
  p.c_count = ++c_count_;
  mxt::Encode(p, buffer_.data());
  if (port_.Send(buffer_.data(), buffer_.size()) == Status::kOk) {
    ++counters_.sent;
  } else {
    ++counters_.send_busy;
  }
}

Status MxtArm::Cycle(const Vec6* command) {
  if (!started_) return Status::kBusy;
  const bool fresh = c_count_ != 0 && TakeReplies();
  if (fresh && !handshake_done_) {
    handshake_done_ = true;
    command_ = joints_;  // command = reported position: no jump
    if (lost_) ++counters_.rehandshakes;
    lost_ = false;
  }
  if (c_count_ != 0) {
    if (fresh) {
      missed_in_row_ = 0;
    } else {
      ++counters_.missed;
      ++missed_in_row_;
    }
  }
  if (handshake_done_ && missed_in_row_ >= config_.hold_after_missed) {
    // The link is lost: NULL packets from now on, and the handshake again once the controller
    // answers (it may have been restarted, the arm moved by hand).
    handshake_done_ = false;
    lost_ = true;
    ++counters_.links_lost;
  }
  Status result = fresh ? Status::kOk : Status::kBusy;
  if (command != nullptr && handshake_done_) {
    const bool finite = command->allFinite();
    if (!finite || (*command - command_).cwiseAbs().maxCoeff() > config_.max_step_rad) {
      ++counters_.refused_jumps;
      result = Status::kInvalidArgument;
    } else {
      command_ = *command;
    }
  }
  Send();
  if (lost_) return Status::kOffline;
  return result;
}

}  // namespace tactus::hal
