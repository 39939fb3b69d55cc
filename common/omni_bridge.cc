#include "common/omni_bridge.h"

#include <cmath>
#include <cstring>

#include "common/host_link.h"

namespace tactus::omni {
namespace {

void Put16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}
void Put32(std::uint8_t* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
void PutF(std::uint8_t* p, float v) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &v, 4);
  Put32(p, bits);
}
std::uint16_t Get16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}
std::uint32_t Get32(const std::uint8_t* p) {
  return std::uint32_t{p[0]} | (std::uint32_t{p[1]} << 8) | (std::uint32_t{p[2]} << 16) |
         (std::uint32_t{p[3]} << 24);
}
float GetF(const std::uint8_t* p) {
  const std::uint32_t bits = Get32(p);
  float v = 0.0F;
  std::memcpy(&v, &bits, 4);
  return v;
}
void Seal(std::uint8_t* out, std::size_t size) {
  Put16(out + size - 2, link::Crc16(out, size - 2));
}
bool Sealed(const std::uint8_t* in, std::size_t size) {
  return Get16(in + size - 2) == link::Crc16(in, size - 2);
}

}  // namespace

void EncodeStylus(const StylusDatagram& d, std::uint8_t* out) {
  std::memset(out, 0, kStylusBytes);
  Put32(out, kStylusMagic);
  Put16(out + 4, kVersion);
  Put16(out + 6, static_cast<std::uint16_t>((d.grey ? 1U : 0U) | (d.white ? 2U : 0U)));
  Put32(out + 8, d.sequence);
  Put32(out + 12, static_cast<std::uint32_t>(d.timestamp_ns));
  Put32(out + 16, static_cast<std::uint32_t>(d.timestamp_ns >> 32));
  for (int i = 0; i < 3; ++i) PutF(out + 20 + 4 * i, d.position[i]);
  for (int i = 0; i < 4; ++i) PutF(out + 32 + 4 * i, d.orientation[i]);
  Seal(out, kStylusBytes);
}

void EncodeForce(const ForceDatagram& d, std::uint8_t* out) {
  std::memset(out, 0, kForceBytes);
  Put32(out, kForceMagic);
  Put16(out + 4, kVersion);
  Put16(out + 6, d.enabled ? 1U : 0U);
  Put32(out + 8, d.sequence);
  Put32(out + 12, d.stylus_sequence);
  for (int i = 0; i < 3; ++i) PutF(out + 16 + 4 * i, d.force[i]);
  Seal(out, kForceBytes);
}

Status DecodeStylus(const std::uint8_t* in, std::size_t length, StylusDatagram& d) {
  d = StylusDatagram{};
  if (in == nullptr || length != kStylusBytes || Get32(in) != kStylusMagic ||
      Get16(in + 4) != kVersion || !Sealed(in, kStylusBytes)) {
    return Status::kCorrupt;
  }
  const std::uint16_t buttons = Get16(in + 6);
  if ((buttons & ~3U) != 0) return Status::kCorrupt;
  StylusDatagram r;
  r.grey = (buttons & 1U) != 0;
  r.white = (buttons & 2U) != 0;
  r.sequence = Get32(in + 8);
  r.timestamp_ns = std::uint64_t{Get32(in + 12)} | (std::uint64_t{Get32(in + 16)} << 32);
  double norm2 = 0.0;
  for (int i = 0; i < 3; ++i) r.position[i] = GetF(in + 20 + 4 * i);
  for (int i = 0; i < 4; ++i) {
    r.orientation[i] = GetF(in + 32 + 4 * i);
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
  if (in == nullptr || length != kForceBytes || Get32(in) != kForceMagic ||
      Get16(in + 4) != kVersion || !Sealed(in, kForceBytes)) {
    return Status::kCorrupt;
  }
  const std::uint16_t flags = Get16(in + 6);
  if ((flags & ~1U) != 0) return Status::kCorrupt;
  ForceDatagram r;
  r.enabled = (flags & 1U) != 0;
  r.sequence = Get32(in + 8);
  r.stylus_sequence = Get32(in + 12);
  for (int i = 0; i < 3; ++i) {
    r.force[i] = GetF(in + 16 + 4 * i);
    if (!std::isfinite(r.force[i])) return Status::kNotFinite;
  }
  d = r;
  return Status::kOk;
}

}  // namespace tactus::omni
