#include "hal/drivers/datagram_can_bus.h"

#include "common/can_datagram.h"

namespace tactus::hal {

Status DatagramCanBus::DoSend(const CanFrame& frame) {
  std::uint8_t bytes[kCanDatagramBytes];
  if (!EncodeCanDatagram(frame, bytes)) return Status::kInvalidArgument;
  const Status s = port_.Send(bytes, sizeof bytes);
  if (s == Status::kBusy) {
    ++counters_.tx_busy;
    return s;
  }
  if (s != Status::kOk) return s;
  ++counters_.sent;
  return Status::kOk;
}

Status DatagramCanBus::DoReceive(CanFrame& frame) {
  std::uint8_t bytes[kCanDatagramBytes + 1];  // one spare: a longer datagram is malformed
  for (;;) {
    std::size_t n = 0;
    const Status s = port_.Receive(bytes, sizeof bytes, n);
    if (s != Status::kOk) return Status::kBusy;
    if (DecodeCanDatagram(bytes, n, frame) != Status::kOk) {
      ++malformed_;
      continue;
    }
    if ((frame.id & kCanErrorFlag) != 0) {
      ++counters_.error_frames;
      continue;
    }
    ++counters_.received;
    return Status::kOk;
  }
}

}  // namespace tactus::hal
