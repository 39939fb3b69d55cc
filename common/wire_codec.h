// The big-endian payload writer and reader the host link's messages share
// (common/pil_messages.cc, common/fw_messages.cc). Internal to common/: not a wire format
// of its own. The reader never reads past its input; Done() says whether every byte was
// used and none was missing.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "common/can_frame.h"  // the big-endian helpers
#include "common/status.h"

namespace tactus::link::wire {

class Writer {
 public:
  explicit Writer(std::uint8_t* out) : p_(out), begin_(out) {}
  void U8(std::uint8_t v) { *p_++ = v; }
  void U16(std::uint16_t v) {
    PutU16(p_, v);
    p_ += 2;
  }
  void U64(std::uint64_t v) {
    PutU32(p_, static_cast<std::uint32_t>(v >> 32));
    PutU32(p_ + 4, static_cast<std::uint32_t>(v));
    p_ += 8;
  }
  void F32(float v) {
    PutF32(p_, v);
    p_ += 4;
  }
  template <std::size_t N>
  void F32s(const std::array<float, N>& v) {
    for (float x : v) F32(x);
  }
  std::size_t size() const { return static_cast<std::size_t>(p_ - begin_); }

 private:
  std::uint8_t* p_;
  std::uint8_t* begin_;
};

class Reader {
 public:
  Reader(const std::uint8_t* in, std::size_t length) : p_(in), left_(length) {}
  bool Take(std::size_t n) {
    if (n > left_) {
      ok_ = false;
      return false;
    }
    return true;
  }
  std::uint8_t U8() {
    if (!Take(1)) return 0;
    --left_;
    return *p_++;
  }
  std::uint16_t U16() {
    if (!Take(2)) return 0;
    const std::uint16_t v = GetU16(p_);
    p_ += 2;
    left_ -= 2;
    return v;
  }
  std::uint64_t U64() {
    if (!Take(8)) return 0;
    const std::uint64_t v = (std::uint64_t{GetU32(p_)} << 32) | GetU32(p_ + 4);
    p_ += 8;
    left_ -= 8;
    return v;
  }
  float F32() {
    if (!Take(4)) return 0.0F;
    const float v = GetF32(p_);
    p_ += 4;
    left_ -= 4;
    return v;
  }
  template <std::size_t N>
  void F32s(std::array<float, N>& v) {
    for (float& x : v) x = F32();
  }
  // Every byte used, none missing.
  Status Done() const { return ok_ && left_ == 0 ? Status::kOk : Status::kCorrupt; }

 private:
  const std::uint8_t* p_;
  std::size_t left_;
  bool ok_ = true;
};

}  // namespace tactus::link::wire
