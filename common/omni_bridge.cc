#include "common/omni_bridge.h"

#include <cmath>
#include <cstring>

#include "common/byte_order.h"
#include "common/host_link.h"

namespace tactus::omni {
namespace {

void Seal(std::uint8_t* out, std::size_t size) {
  PutLe16(out + size - 2, link::Crc16(out, size - 2));
}
bool Sealed(const std::uint8_t* in, std::size_t size) {
  return GetLe16(in + size - 2) == link::Crc16(in, size - 2);
}

}  // namespace

void EncodeStylus(const StylusDatagram& d, std::uint8_t* out) {
  std::memset(out, 0, kStylusBytes);
  PutLe32(out, kStylusMagic);
  PutLe16(out + 4, kVersion);
  PutLe16(out + 6, static_cast<std::uint16_t>((d.grey ? 1U : 0U) | (d.white ? 2U : 0U)));
  PutLe32(out + 8, d.sequence);
  PutLe32(out + 12, static_cast<std::uint32_t>(d.timestamp_ns));
  PutLe32(out + 16, static_cast<std::uint32_t>(d.timestamp_ns >> 32));
  for (int i = 0; i < 3; ++i) PutLeF32(out + 20 + 4 * i, d.position[i]);
  for (int i = 0; i < 4; ++i) PutLeF32(out + 32 + 4 * i, d.orientation[i]);
  Seal(out, kStylusBytes);
}

void EncodeForce(const ForceDatagram& d, std::uint8_t* out) {
  std::memset(out, 0, kForceBytes);
  PutLe32(out, kForceMagic);
  PutLe16(out + 4, kVersion);
  PutLe16(out + 6, d.enabled ? 1U : 0U);
  PutLe32(out + 8, d.sequence);
  PutLe32(out + 12, d.stylus_sequence);
  for (int i = 0; i < 3; ++i) PutLeF32(out + 16 + 4 * i, d.force[i]);
  Seal(out, kForceBytes);
}

Status DecodeStylus(const std::uint8_t* in, std::size_t length, StylusDatagram& d) {
  d = StylusDatagram{};
  if (in == nullptr || length != kStylusBytes || GetLe32(in) != kStylusMagic ||
      GetLe16(in + 4) != kVersion || !Sealed(in, kStylusBytes)) {
    return Status::kCorrupt;
  }
  const std::uint16_t buttons = GetLe16(in + 6);
  if ((buttons & ~3U) != 0) return Status::kCorrupt;
  StylusDatagram r;
  r.grey = (buttons & 1U) != 0;
  r.white = (buttons & 2U) != 0;
  r.sequence = GetLe32(in + 8);
  r.timestamp_ns = std::uint64_t{GetLe32(in + 12)} | (std::uint64_t{GetLe32(in + 16)} << 32);
  double norm2 = 0.0;
  for (int i = 0; i < 3; ++i) r.position[i] = GetLeF32(in + 20 + 4 * i);
  for (int i = 0; i < 4; ++i) {
    r.orientation[i] = GetLeF32(in + 32 + 4 * i);
    norm2 += double(r.orientation[i]) * double(r.orientation[i]);
  }
  for (float v : r.position) {
    if (!std::isfinite(v)) return Status::kNotFinite;
  }
  if (!std::isfinite(norm2)) return Status::kNotFinite;
  if (std::fabs(norm2 - 1.0) > 1e-3) return Status::kInvalidArgument;
  d = r;
  return Status::kOk;
}

Status DecodeForce(const std::uint8_t* in, std::size_t length, ForceDatagram& d) {
  d = ForceDatagram{};
  if (in == nullptr || length != kForceBytes || GetLe32(in) != kForceMagic ||
      GetLe16(in + 4) != kVersion || !Sealed(in, kForceBytes)) {
    return Status::kCorrupt;
  }
  const std::uint16_t flags = GetLe16(in + 6);
  if ((flags & ~1U) != 0) return Status::kCorrupt;
  ForceDatagram r;
  r.enabled = (flags & 1U) != 0;
  r.sequence = GetLe32(in + 8);
  r.stylus_sequence = GetLe32(in + 12);
  for (int i = 0; i < 3; ++i) {
    r.force[i] = GetLeF32(in + 16 + 4 * i);
    if (!std::isfinite(r.force[i])) return Status::kNotFinite;
  }
  d = r;
  return Status::kOk;
}

}  // namespace tactus::omni
