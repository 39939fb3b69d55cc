#include "hal/sim/ati_can_bus.h"

namespace tactus::sim {

void AtiCanBus::SetBusOff(bool off) {
  if (off && state_ != hal::CanBusState::kBusOff) ++counters_.bus_off;
  if (!off && state_ == hal::CanBusState::kBusOff) ++counters_.restarts;
  state_ = off ? hal::CanBusState::kBusOff : hal::CanBusState::kActive;
  if (off) size_ = 0;
}

Status AtiCanBus::DoSend(const CanFrame& frame) {
  if (frame.len > 8) return Status::kInvalidArgument;
  if (state_ == hal::CanBusState::kBusOff) return Status::kOffline;
  if (tx_full) {
    ++counters_.tx_busy;
    return Status::kBusy;
  }
  ++counters_.sent;
  if (bitrate != 0 && bitrate != board_.bitrate()) return Status::kOk;  // nobody hears it
  board_.Handle(frame);
  CanFrame reply;
  while (board_.PopReply(reply)) {
    if (drop_replies || size_ == kQueue) continue;
    if (garble_length && reply.len > 0) --reply.len;
    rx_[(head_ + size_) % kQueue] = reply;
    ++size_;
  }
  return Status::kOk;
}

Status AtiCanBus::DoReceive(CanFrame& frame) {
  if (size_ == 0) return Status::kBusy;
  frame = rx_[head_];
  head_ = (head_ + 1) % kQueue;
  --size_;
  ++counters_.received;
  return Status::kOk;
}

}  // namespace tactus::sim
