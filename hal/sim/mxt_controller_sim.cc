#include "hal/sim/mxt_controller_sim.h"

#include <cmath>

namespace tactus::sim {

namespace mxt = hal::mxt;

bool MxtControllerSim::Handle(const std::uint8_t* in, std::size_t length, std::uint8_t* out) {
  if (stopped_) return false;
  mxt::Packet p;
  if (mxt::Decode(in, length, p) != Status::kOk) return false;
  if (p.command == mxt::Command::kEnd) return false;
  if (p.command == mxt::Command::kMove && p.send_type == mxt::DataType::kJoint) {
    Vec6 target;
    for (int j = 0; j < 6; ++j) target(j) = double(p.dat.f[static_cast<std::size_t>(j)]);
    const double step = (target - joints_).cwiseAbs().maxCoeff();
    largest_step_ = std::fmax(largest_step_, step);
    if (step > max_step_rad_) {
      stopped_ = true;  // the real controller's excessive-command error
      return false;
    }
    joints_ = target;
    ++moves_;
  }
  mxt::Packet reply;
  reply.command = p.command;
  reply.recv_type = mxt::DataType::kJoint;
  const Vec6& position = report_measured_ ? reported_ : joints_;
  for (int j = 0; j < 6; ++j)
    reply.dat.f[static_cast<std::size_t>(j)] = static_cast<float>(position(j));
  reply.recv_extra = p.recv_extra;
  for (std::size_t k = 0; k < 3; ++k) {
    if (p.recv_extra[k] == mxt::DataType::kJointEncoder ||
        p.recv_extra[k] == mxt::DataType::kJointFiltered) {
      reply.dat_extra[k] = reply.dat;
    }
  }
  reply.c_count = p.c_count;
  mxt::Encode(reply, out);
  return true;
}

Status MxtSimLink::DoSend(const std::uint8_t* data, std::size_t length) {
  if (length > mxt::kPacketBytes) return Status::kInvalidArgument;
  ++counters_.sent;
  std::array<std::uint8_t, mxt::kPacketBytes> reply{};
  if (!controller_.Handle(data, length, reply.data()) || drop_replies) return Status::kOk;
  if (late_replies) {
    if (has_held_) {
      ready_ = held_;
      has_ready_ = true;
    }
    held_ = reply;
    has_held_ = true;
  } else {
    ready_ = reply;
    has_ready_ = true;
  }
  return Status::kOk;
}

Status MxtSimLink::DoReceive(std::uint8_t* data, std::size_t capacity, std::size_t& length) {
  if (!has_ready_) return Status::kBusy;
  has_ready_ = false;
  if (capacity < mxt::kPacketBytes) {
    ++counters_.truncated;
    return Status::kBusy;
  }
  for (std::size_t i = 0; i < mxt::kPacketBytes; ++i) data[i] = ready_[i];
  length = mxt::kPacketBytes;
  ++counters_.received;
  return Status::kOk;
}

}  // namespace tactus::sim
