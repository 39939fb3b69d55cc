#include "common/fw_messages.h"

#include <cmath>

#include "common/wire_codec.h"

namespace tactus::link {

std::size_t Encode(const Telemetry& m, std::uint8_t* out) {
  wire::Writer w(out);
  w.U64(m.now_ns);
  w.U8(m.health);
  w.U8(m.rejected);
  return w.size() + Encode(m.outputs, out + w.size());
}

Status Decode(const std::uint8_t* payload, std::size_t length, Telemetry& m) {
  constexpr std::size_t kHead = 10;
  if (length < kHead) return Status::kCorrupt;
  wire::Reader r(payload, kHead);
  m.now_ns = r.U64();
  m.health = r.U8();
  m.rejected = r.U8();
  if ((m.health & 0xF0u) != 0) return Status::kCorrupt;
  return Decode(payload + kHead, length - kHead, m.outputs);
}

std::size_t Encode(const LinkCommand& m, std::uint8_t* out) {
  wire::Writer w(out);
  w.U8(m.command);
  unsigned flags = 0;
  if (m.want_summary) flags |= 1U;
  if (m.set_force_limit) flags |= 2U;
  if (m.quit) flags |= 4U;
  w.U8(static_cast<std::uint8_t>(flags));
  w.F32(m.force_limit_n);
  return w.size();
}

Status Decode(const std::uint8_t* payload, std::size_t length, LinkCommand& m) {
  if (length != kLinkCommandBytes) return Status::kCorrupt;
  wire::Reader r(payload, length);
  m.command = r.U8();
  const std::uint8_t f = r.U8();
  m.force_limit_n = r.F32();
  if ((f & 0xF8u) != 0) return Status::kCorrupt;
  m.want_summary = (f & 1u) != 0;
  m.set_force_limit = (f & 2u) != 0;
  m.quit = (f & 4u) != 0;
  if (m.command > 3) return Status::kInvalidArgument;
  if (m.set_force_limit && !std::isfinite(m.force_limit_n)) return Status::kInvalidArgument;
  return r.Done();
}

}  // namespace tactus::link
