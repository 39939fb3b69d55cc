#include "hal/sim/fault_injection.h"

#include <cmath>
#include <limits>

namespace tactus::sim {

Status FaultyFtSensor::DoRead(std::uint64_t now_ns, hal::FtSample& out) {
  const Status s = inner_.Read(now_ns, out);
  if (s != Status::kOk) return s;
  if (fault_ != FtFault::kStuck) held_ = out;
  ++count_;
  switch (fault_) {
    case FtFault::kNone:
      break;
    case FtFault::kOff:
      return Status::kBusy;
    case FtFault::kStuck:
      out = held_;
      out.timestamp_ns = now_ns;
      break;
    case FtFault::kNaN:
      out.raw.force.x() = std::numeric_limits<double>::quiet_NaN();
      break;
    case FtFault::kInf:
      out.raw.torque.z() = std::numeric_limits<double>::infinity();
      break;
    case FtFault::kBiasJump:
      out.raw.force.z() += 3.0;
      break;
    case FtFault::kScaleError:
      out.raw.force *= 1.5;
      out.raw.torque *= 1.5;
      break;
    case FtFault::kSpike:
      if (count_ == 1) out.raw.force.z() += 40.0;
      break;
    case FtFault::kSaturation:
      out.device_status |= 0x0002;
      break;
    case FtFault::kIntermittent:
      if (count_ % 4 != 0) return Status::kBusy;
      break;
  }
  return Status::kOk;
}

Status FaultyPort::DoReceive(std::uint8_t* data, std::size_t capacity, std::size_t& length) {
  for (;;) {
    const Status s = inner_.Receive(data, capacity, length);
    if (s != Status::kOk) return s;
    ++count_;
    switch (fault_) {
      case PortFault::kNone:
        return Status::kOk;
      case PortFault::kLoss:
        continue;
      case PortFault::kIntermittent:
        if (count_ % 2 == 0) continue;
        return Status::kOk;
      case PortFault::kGarbage:
        for (std::size_t i = 0; i < length; ++i)
          data[i] = static_cast<std::uint8_t>(random_.Uniform(0.0, 256.0));
        return Status::kOk;
      case PortFault::kDelay: {
        std::array<std::uint8_t, 256> now{};
        const std::size_t n = length < now.size() ? length : now.size();
        for (std::size_t i = 0; i < n; ++i) now[i] = data[i];
        const bool had = has_held_;
        const std::size_t had_length = held_length_;
        for (std::size_t i = 0; i < had_length; ++i) data[i] = held_[i];
        held_ = now;
        held_length_ = n;
        has_held_ = true;
        if (!had) continue;
        length = had_length;
        return Status::kOk;
      }
    }
  }
}

Status FaultyCanBus::DoSend(const CanFrame& frame) {
  if (fault_ == CanFault::kBusOff) return Status::kOffline;
  if (fault_ == CanFault::kTxFull) return Status::kBusy;
  return inner_.Send(frame);
}

Status FaultyCanBus::DoReceive(CanFrame& frame) {
  if (fault_ == CanFault::kBusOff) {
    while (inner_.Receive(frame) == Status::kOk) {
    }
    return Status::kBusy;
  }
  return inner_.Receive(frame);
}

const char* FtFaultName(FtFault f) {
  switch (f) {
    case FtFault::kNone:
      return "none";
    case FtFault::kOff:
      return "off";
    case FtFault::kStuck:
      return "stuck";
    case FtFault::kNaN:
      return "NaN";
    case FtFault::kInf:
      return "Inf";
    case FtFault::kBiasJump:
      return "bias jump +3 N";
    case FtFault::kScaleError:
      return "scale error x1.5";
    case FtFault::kSpike:
      return "spike +40 N";
    case FtFault::kSaturation:
      return "saturation";
    case FtFault::kIntermittent:
      return "intermittent (3 in 4 lost)";
  }
  return "?";
}

const char* PortFaultName(PortFault f) {
  switch (f) {
    case PortFault::kNone:
      return "none";
    case PortFault::kLoss:
      return "packet loss";
    case PortFault::kDelay:
      return "delayed (one late)";
    case PortFault::kGarbage:
      return "garbage bytes";
    case PortFault::kIntermittent:
      return "intermittent (1 in 2 lost)";
  }
  return "?";
}

const char* CanFaultName(CanFault f) {
  switch (f) {
    case CanFault::kNone:
      return "none";
    case CanFault::kBusOff:
      return "bus-off";
    case CanFault::kTxFull:
      return "transmit queue full";
  }
  return "?";
}

}  // namespace tactus::sim
