// A classic CAN frame (11- or 29-bit identifier, up to 8 data bytes) as the core and the
// drivers pass it around, independent of SocketCAN's struct can_frame (the Linux backend
// converts), with the big-endian helpers the ATI Net CAN protocol uses.
#pragma once

#include <array>
#include <cstdint>
#include <cstring>

namespace tactus {

struct CanFrame {
  std::uint32_t id = 0;  // 11-bit standard identifier (29-bit with the extended flag)
  std::uint8_t len = 0;  // 0..8
  std::array<std::uint8_t, 8> data{};
};

inline void PutU16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v >> 8);
  p[1] = static_cast<std::uint8_t>(v);
}
inline void PutU32(std::uint8_t* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (24 - 8 * i));
}
inline void PutF32(std::uint8_t* p, float v) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &v, 4);
  PutU32(p, bits);
}
inline std::uint16_t GetU16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>((p[0] << 8) | p[1]);
}
inline std::uint32_t GetU32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         std::uint32_t{p[3]};
}
inline float GetF32(const std::uint8_t* p) {
  const std::uint32_t bits = GetU32(p);
  float v = 0.0F;
  std::memcpy(&v, &bits, 4);
  return v;
}

}  // namespace tactus
