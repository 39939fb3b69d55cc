#include "common/fw_messages.h"

#include <cmath>

#include "common/wire_codec.h"

namespace tactus::link {

std::size_t Encode(const Telemetry& m, std::uint8_t* out) {
  wire::Writer w(out);
  w.U64(m.now_ns);
  w.U8(m.health);
  w.U8(m.rejected);
  w.U8(m.skill_flags);
  w.U16(m.skill_taken);
  w.U16(m.skill_ended);
  w.U8(m.skill_outcome);
  w.U8(m.skills_refused);
  return w.size() + Encode(m.outputs, out + w.size());
}

Status Decode(const std::uint8_t* payload, std::size_t length, Telemetry& m) {
  constexpr std::size_t kHead = 17;
  if (length < kHead) return Status::kCorrupt;
  wire::Reader r(payload, kHead);
  m.now_ns = r.U64();
  m.health = r.U8();
  m.rejected = r.U8();
  m.skill_flags = r.U8();
  m.skill_taken = r.U16();
  m.skill_ended = r.U16();
  m.skill_outcome = r.U8();
  m.skills_refused = r.U8();
  if ((m.health & 0xC0u) != 0 || (m.skill_flags & 0xFCu) != 0 ||
      m.skill_outcome > kLastSkillOutcome)
    return Status::kCorrupt;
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
  if (m.command > 5 || m.command == 4) return Status::kInvalidArgument;  // 4: teleop, not here
  if (m.set_force_limit && !std::isfinite(m.force_limit_n)) return Status::kInvalidArgument;
  return r.Done();
}

std::size_t Encode(const PlaneMessage& m, std::uint8_t* out) {
  wire::Writer w(out);
  w.U8(m.index);
  w.F32(m.z);
  for (float x : m.centroid) w.F32(x);
  w.F32(m.radius);
  w.F32(m.tip_radius_max);
  w.U16(m.contacts);
  return w.size();
}

Status Decode(const std::uint8_t* payload, std::size_t length, PlaneMessage& m) {
  if (length != kPlaneMessageBytes) return Status::kCorrupt;
  wire::Reader r(payload, length);
  m.index = r.U8();
  bool finite = std::isfinite(m.z = r.F32());
  for (float& x : m.centroid) finite = std::isfinite(x = r.F32()) && finite;
  finite = std::isfinite(m.radius = r.F32()) && finite;
  finite = std::isfinite(m.tip_radius_max = r.F32()) && finite;
  m.contacts = r.U16();
  if (!finite || m.radius < 0.0F || m.tip_radius_max < 0.0F) return Status::kInvalidArgument;
  return r.Done();
}

}  // namespace tactus::link

namespace tactus::link {

std::size_t Encode(const SkillMessage& m, std::uint8_t* out) {
  wire::Writer w(out);
  w.U16(m.sequence);
  w.U8(m.kind);
  for (float x : m.vector) w.F32(x);
  for (float x : m.tilt) w.F32(x);
  w.F32(m.travel);
  return w.size();
}

Status Decode(const std::uint8_t* payload, std::size_t length, SkillMessage& m) {
  if (length != kSkillMessageBytes) return Status::kCorrupt;
  wire::Reader r(payload, length);
  m.sequence = r.U16();
  m.kind = r.U8();
  bool finite = true;
  for (float& x : m.vector) finite = std::isfinite(x = r.F32()) && finite;
  for (float& x : m.tilt) finite = std::isfinite(x = r.F32()) && finite;
  m.travel = r.F32();
  if (m.kind < 1 || m.kind > 2 || !finite || !std::isfinite(m.travel))
    return Status::kInvalidArgument;
  return r.Done();
}

}  // namespace tactus::link
