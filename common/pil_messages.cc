#include "common/pil_messages.h"

#include "common/wire_codec.h"

namespace tactus::link {
namespace {

using wire::Reader;
using wire::Writer;

// Flags as bits, the first argument in bit 0.
std::uint8_t Bits(bool b0, bool b1, bool b2, bool b3, bool b4, bool b5) {
  const bool flags[] = {b0, b1, b2, b3, b4, b5};
  unsigned v = 0;
  for (unsigned i = 0; i < 6; ++i) {
    if (flags[i]) v |= 1U << i;
  }
  return static_cast<std::uint8_t>(v);
}

}  // namespace

std::size_t Encode(const PilInputs& m, std::uint8_t* out) {
  Writer w(out);
  w.U64(m.now_ns);
  w.U8(Bits(m.ft_new, m.joints_new, m.arm_cycle, m.link_alive, m.want_pose, m.want_summary));
  w.U8(m.command);
  w.U8(m.arm_status);
  w.U16(m.ft_device_status);
  w.F32s(m.ft_raw);
  if (m.joints_new) w.F32s(m.joints);
  return w.size();
}

Status Decode(const std::uint8_t* payload, std::size_t length, PilInputs& m) {
  Reader r(payload, length);
  m.now_ns = r.U64();
  const std::uint8_t f = r.U8();
  if ((f & 0xC0u) != 0) return Status::kCorrupt;  // unknown flags
  m.ft_new = (f & 1u) != 0;
  m.joints_new = (f & 2u) != 0;
  m.arm_cycle = (f & 4u) != 0;
  m.link_alive = (f & 8u) != 0;
  m.want_pose = (f & 16u) != 0;
  m.want_summary = (f & 32u) != 0;
  m.command = r.U8();
  if (m.command > 3) return Status::kCorrupt;
  m.arm_status = r.U8();
  m.ft_device_status = r.U16();
  r.F32s(m.ft_raw);
  if (m.joints_new) r.F32s(m.joints);
  return r.Done();
}

std::size_t Encode(const PilOutputs& m, std::uint8_t* out) {
  Writer w(out);
  w.U8(Bits(m.arm_command_valid, m.transitioned, m.contact_recorded, m.in_contact, m.done, m.pose));
  w.U8(m.state);
  w.U8(m.reason);
  w.U8(m.trip);
  if (m.arm_command_valid) w.F32s(m.arm_command);
  if (m.contact_recorded) {
    w.F32s(m.contact.point);
    w.F32s(m.contact.normal);
    w.F32(m.contact.normal_force);
    w.F32(m.contact.deformation);
    w.F32(m.contact.stiffness);
    w.U16(m.contact.plane);
    w.U8(m.contact.status);
  }
  if (m.pose) {
    w.F32s(m.tip);
    w.F32s(m.sensor_origin);
    w.F32s(m.wrench);
  }
  return w.size();
}

Status Decode(const std::uint8_t* payload, std::size_t length, PilOutputs& m) {
  Reader r(payload, length);
  const std::uint8_t f = r.U8();
  if ((f & 0xC0u) != 0) return Status::kCorrupt;
  m.arm_command_valid = (f & 1u) != 0;
  m.transitioned = (f & 2u) != 0;
  m.contact_recorded = (f & 4u) != 0;
  m.in_contact = (f & 8u) != 0;
  m.done = (f & 16u) != 0;
  m.pose = (f & 32u) != 0;
  m.state = r.U8();
  m.reason = r.U8();
  m.trip = r.U8();
  if (m.arm_command_valid) r.F32s(m.arm_command);
  if (m.contact_recorded) {
    r.F32s(m.contact.point);
    r.F32s(m.contact.normal);
    m.contact.normal_force = r.F32();
    m.contact.deformation = r.F32();
    m.contact.stiffness = r.F32();
    m.contact.plane = r.U16();
    m.contact.status = r.U8();
  }
  if (m.pose) {
    r.F32s(m.tip);
    r.F32s(m.sensor_origin);
    r.F32s(m.wrench);
  }
  return r.Done();
}

std::size_t Encode(const PilSummary& m, std::uint8_t* out) {
  Writer w(out);
  w.U8(m.planes_closed);
  w.U8(m.planes_given_up);
  w.U8(m.top_contacts);
  w.U16(m.supervisor_trips);
  w.U8(m.trip);
  w.F32(m.stiffness);
  w.U8(m.done ? 1 : 0);
  return w.size();
}

Status Decode(const std::uint8_t* payload, std::size_t length, PilSummary& m) {
  Reader r(payload, length);
  m.planes_closed = r.U8();
  m.planes_given_up = r.U8();
  m.top_contacts = r.U8();
  m.supervisor_trips = r.U16();
  m.trip = r.U8();
  m.stiffness = r.F32();
  const std::uint8_t done = r.U8();
  if (done > 1) return Status::kCorrupt;
  m.done = done == 1;
  return r.Done();
}

}  // namespace tactus::link
