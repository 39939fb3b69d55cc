#include "hal/drivers/mxt_packet.h"

#include <cmath>
#include <cstring>

#include "common/byte_order.h"

namespace tactus::hal::mxt {
namespace {

bool IsPulse(DataType t) {
  return t == DataType::kPulse || t == DataType::kPulseFiltered || t == DataType::kPulseEncoder;
}

void PutData(std::uint8_t* p, DataType type, const Data& d) {
  for (std::size_t i = 0; i < 8; ++i) {
    std::uint32_t bits = 0;
    if (IsPulse(type)) {
      bits = static_cast<std::uint32_t>(d.pulse[i]);
    } else {
      std::memcpy(&bits, &d.f[i], 4);
    }
    PutLe32(p + 4 * i, bits);
  }
  PutLe32(p + 32, d.sflg1);
  PutLe32(p + 36, d.sflg2);
}

// False when a float is not finite.
bool GetData(const std::uint8_t* p, DataType type, Data& d) {
  bool finite = true;
  for (std::size_t i = 0; i < 8; ++i) {
    const std::uint32_t bits = GetLe32(p + 4 * i);
    if (IsPulse(type)) {
      d.pulse[i] = static_cast<std::int32_t>(bits);
      d.f[i] = 0.0F;
    } else {
      std::memcpy(&d.f[i], &bits, 4);
      d.pulse[i] = 0;
      // Current types are floats too; kNone blocks are not looked at.
      if (type != DataType::kNone && !std::isfinite(d.f[i])) finite = false;
    }
  }
  d.sflg1 = GetLe32(p + 32);
  d.sflg2 = GetLe32(p + 36);
  return finite;
}

bool ValidType(std::uint16_t t) { return t <= kMaxDataType; }

}  // namespace

void Encode(const Packet& p, std::uint8_t* out) {
  std::memset(out, 0, kPacketBytes);
  PutLe16(out + offsetof(MxtWire, command), static_cast<std::uint16_t>(p.command));
  PutLe16(out + offsetof(MxtWire, send_type), static_cast<std::uint16_t>(p.send_type));
  PutLe16(out + offsetof(MxtWire, recv_type), static_cast<std::uint16_t>(p.recv_type));
  // The block holds what is sent (SendType) going out, what is returned (RecvType) coming
  // back: encode it under whichever type is set.
  const DataType dat_type = p.send_type != DataType::kNone ? p.send_type : p.recv_type;
  PutData(out + offsetof(MxtWire, dat), dat_type, p.dat);
  PutLe16(out + offsetof(MxtWire, send_io_type), p.send_io_type);
  PutLe16(out + offsetof(MxtWire, recv_io_type), p.recv_io_type);
  PutLe16(out + offsetof(MxtWire, bit_top), p.bit_top);
  PutLe16(out + offsetof(MxtWire, bit_mask), p.bit_mask);
  PutLe16(out + offsetof(MxtWire, io_data), p.io_data);
  PutLe16(out + offsetof(MxtWire, t_count), p.t_count);
  PutLe32(out + offsetof(MxtWire, c_count), p.c_count);
  const std::size_t type_at[3] = {offsetof(MxtWire, recv_type1), offsetof(MxtWire, recv_type2),
                                  offsetof(MxtWire, recv_type3)};
  const std::size_t dat_at[3] = {offsetof(MxtWire, dat1), offsetof(MxtWire, dat2),
                                 offsetof(MxtWire, dat3)};
  for (std::size_t k = 0; k < 3; ++k) {
    PutLe16(out + type_at[k], static_cast<std::uint16_t>(p.recv_extra[k]));
    PutData(out + dat_at[k], p.recv_extra[k], p.dat_extra[k]);
  }
}

Status Decode(const std::uint8_t* in, std::size_t length, Packet& p) {
  p = Packet{};
  if (in == nullptr || length != kPacketBytes) return Status::kCorrupt;
  const std::uint16_t command = GetLe16(in + offsetof(MxtWire, command));
  if (command != 0 && command != 1 && command != 255) return Status::kCorrupt;
  const std::uint16_t send_type = GetLe16(in + offsetof(MxtWire, send_type));
  const std::uint16_t recv_type = GetLe16(in + offsetof(MxtWire, recv_type));
  const std::size_t type_at[3] = {offsetof(MxtWire, recv_type1), offsetof(MxtWire, recv_type2),
                                  offsetof(MxtWire, recv_type3)};
  const std::size_t dat_at[3] = {offsetof(MxtWire, dat1), offsetof(MxtWire, dat2),
                                 offsetof(MxtWire, dat3)};
  std::uint16_t extra[3];
  for (std::size_t k = 0; k < 3; ++k) extra[k] = GetLe16(in + type_at[k]);
  if (!ValidType(send_type) || !ValidType(recv_type) || !ValidType(extra[0]) ||
      !ValidType(extra[1]) || !ValidType(extra[2])) {
    return Status::kCorrupt;
  }
  p.command = static_cast<Command>(command);
  p.send_type = static_cast<DataType>(send_type);
  p.recv_type = static_cast<DataType>(recv_type);
  const DataType dat_type = p.send_type != DataType::kNone ? p.send_type : p.recv_type;
  bool finite = GetData(in + offsetof(MxtWire, dat), dat_type, p.dat);
  p.send_io_type = GetLe16(in + offsetof(MxtWire, send_io_type));
  p.recv_io_type = GetLe16(in + offsetof(MxtWire, recv_io_type));
  p.bit_top = GetLe16(in + offsetof(MxtWire, bit_top));
  p.bit_mask = GetLe16(in + offsetof(MxtWire, bit_mask));
  p.io_data = GetLe16(in + offsetof(MxtWire, io_data));
  p.t_count = GetLe16(in + offsetof(MxtWire, t_count));
  p.c_count = GetLe32(in + offsetof(MxtWire, c_count));
  for (std::size_t k = 0; k < 3; ++k) {
    p.recv_extra[k] = static_cast<DataType>(extra[k]);
    finite = GetData(in + dat_at[k], p.recv_extra[k], p.dat_extra[k]) && finite;
  }
  return finite ? Status::kOk : Status::kNotFinite;
}

}  // namespace tactus::hal::mxt
