// Little-endian byte helpers for the wire formats that use it (MELFA MXT, the Omni bridge);
// the big-endian ones of the ATI Net CAN protocol are in common/can_frame.h. Explicit byte
// shifts: no dependence on the machine's order or alignment.
#pragma once

#include <cstdint>
#include <cstring>

namespace tactus {

inline void PutLe16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}
inline void PutLe32(std::uint8_t* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
inline void PutLeF32(std::uint8_t* p, float v) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &v, 4);
  PutLe32(p, bits);
}
inline std::uint16_t GetLe16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}
inline std::uint32_t GetLe32(const std::uint8_t* p) {
  return std::uint32_t{p[0]} | (std::uint32_t{p[1]} << 8) | (std::uint32_t{p[2]} << 16) |
         (std::uint32_t{p[3]} << 24);
}
inline float GetLeF32(const std::uint8_t* p) {
  const std::uint32_t bits = GetLe32(p);
  float v = 0.0F;
  std::memcpy(&v, &bits, 4);
  return v;
}

}  // namespace tactus
