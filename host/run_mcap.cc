#include "host/run_mcap.h"

#include <cmath>
#include <cstring>
#include <sstream>

#include "host/mcap_writer.h"

namespace tactus::host {
namespace {

// JSON Schemas of the messages (Foxglove's for the two it draws, ours for the rest).
constexpr const char* kTimeSchema =
    R"({"type": "object", "properties": {"sec": {"type": "integer", "minimum": 0}, )"
    R"("nsec": {"type": "integer", "minimum": 0, "maximum": 999999999}}})";
constexpr const char* kVector3Schema =
    R"({"type": "object", "properties": {"x": {"type": "number"}, "y": {"type": "number"}, )"
    R"("z": {"type": "number"}}})";
constexpr const char* kQuaternionSchema =
    R"({"type": "object", "properties": {"x": {"type": "number"}, "y": {"type": "number"}, )"
    R"("z": {"type": "number"}, "w": {"type": "number"}}})";

std::string FrameTransformSchema() {
  std::ostringstream o;
  o << R"({"title": "foxglove.FrameTransform", "type": "object", "properties": {)"
    << R"("timestamp": )" << kTimeSchema << R"(, "parent_frame_id": {"type": "string"}, )"
    << R"("child_frame_id": {"type": "string"}, "translation": )" << kVector3Schema
    << R"(, "rotation": )" << kQuaternionSchema << "}}";
  return o.str();
}

std::string PointCloudSchema() {
  std::ostringstream o;
  o << R"({"title": "foxglove.PointCloud", "type": "object", "properties": {)"
    << R"("timestamp": )" << kTimeSchema << R"(, "frame_id": {"type": "string"}, )"
    << R"("pose": {"type": "object", "properties": {"position": )" << kVector3Schema
    << R"(, "orientation": )" << kQuaternionSchema << "}}, "
    << R"("point_stride": {"type": "integer", "minimum": 0}, )"
    << R"("fields": {"type": "array", "items": {"type": "object", "properties": {)"
    << R"("name": {"type": "string"}, "offset": {"type": "integer", "minimum": 0}, )"
    << R"("type": {"type": "integer", "description": "foxglove.NumericType: 7 FLOAT32"}}}}, )"
    << R"("data": {"type": "string", "contentEncoding": "base64"}}})";
  return o.str();
}

std::string WrenchSchema() {
  std::ostringstream o;
  o << R"({"title": "tactus.Wrench", "description": "conditioned F/T reading, sensor frame", )"
    << R"("type": "object", "properties": {"timestamp": )" << kTimeSchema
    << R"(, "frame_id": {"type": "string"}, "force_n": )" << kVector3Schema << R"(, "torque_nm": )"
    << kVector3Schema << "}}";
  return o.str();
}

std::string StateSchema() {
  std::ostringstream o;
  o << R"({"title": "tactus.State", "description": "an explorer transition", )"
    << R"("type": "object", "properties": {"timestamp": )" << kTimeSchema
    << R"(, "state": {"type": "string"}, "reason": {"type": "string"}, )"
    << R"("trip": {"type": "string"}, "tip_m": )" << kVector3Schema << "}}";
  return o.str();
}

std::uint64_t Nanoseconds(double t_s) {
  return t_s > 0.0 ? static_cast<std::uint64_t>(std::llround(t_s * 1e9)) : 0;
}

std::string Time(double t_s) {
  const std::uint64_t ns = Nanoseconds(t_s);
  return "{\"sec\": " + std::to_string(ns / 1000000000u) +
         ", \"nsec\": " + std::to_string(ns % 1000000000u) + "}";
}

std::string Vector(const Vec3& v) {
  std::ostringstream o;
  o.precision(9);
  o << "{\"x\": " << v.x() << ", \"y\": " << v.y() << ", \"z\": " << v.z() << "}";
  return o.str();
}

std::string Rotation(const Quat& q) {
  std::ostringstream o;
  o.precision(12);
  o << "{\"x\": " << q.x() << ", \"y\": " << q.y() << ", \"z\": " << q.z() << ", \"w\": " << q.w()
    << "}";
  return o.str();
}

std::string Transform(double t, const char* parent, const char* child, const Vec3& translation,
                      const Quat& rotation) {
  return "{\"timestamp\": " + Time(t) + ", \"parent_frame_id\": \"" + parent +
         "\", \"child_frame_id\": \"" + child + "\", \"translation\": " + Vector(translation) +
         ", \"rotation\": " + Rotation(rotation) + "}";
}

// The contacts [from, to): x, y, z, nx, ny, nz as float32, 24 bytes a point.
std::string Cloud(double t, const ExploreResult& r, std::size_t from, std::size_t to) {
  std::string bytes;
  bytes.reserve((to - from) * 24);
  for (std::size_t i = from; i < to; ++i) {
    const Vec3& p = r.contacts[i].contact.point;
    const Vec3& n = r.contacts[i].contact.normal;
    for (double v : {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()}) {
      const auto f = static_cast<float>(v);
      char b[4];
      std::memcpy(b, &f, 4);  // little-endian host (x86-64, Cortex-M)
      bytes.append(b, 4);
    }
  }
  std::string fields;
  const char* names[] = {"x", "y", "z", "nx", "ny", "nz"};
  for (int k = 0; k < 6; ++k) {
    fields += (k ? ", " : "");
    fields += "{\"name\": \"";
    fields += names[k];
    fields += "\", \"offset\": " + std::to_string(4 * k) + ", \"type\": 7}";
  }
  return "{\"timestamp\": " + Time(t) +
         ", \"frame_id\": \"world\", \"pose\": {\"position\": {\"x\": 0, \"y\": 0, \"z\": 0}, "
         "\"orientation\": {\"x\": 0, \"y\": 0, \"z\": 0, \"w\": 1}}, \"point_stride\": 24, "
         "\"fields\": [" +
         fields + "], \"data\": \"" + Base64(bytes) + "\"}";
}

}  // namespace

std::string RunMcap(const ExploreResult& r, const Mat3& sensor_rotation, const Vec3& tip_centre) {
  McapWriter w("", "tactus");
  const std::uint16_t tf = w.AddChannel(
      w.AddSchema("foxglove.FrameTransform", "jsonschema", FrameTransformSchema()), "/tf", "json");
  const std::uint16_t wrench =
      w.AddChannel(w.AddSchema("tactus.Wrench", "jsonschema", WrenchSchema()), "/wrench", "json");
  const std::uint16_t cloud_schema =
      w.AddSchema("foxglove.PointCloud", "jsonschema", PointCloudSchema());
  const std::uint16_t cloud = w.AddChannel(cloud_schema, "/contacts", "json");
  const std::uint16_t all = w.AddChannel(cloud_schema, "/contacts/all", "json");
  const std::uint16_t state =
      w.AddChannel(w.AddSchema("tactus.State", "jsonschema", StateSchema()), "/state", "json");
  const Quat q(sensor_rotation);
  w.AddMessage(tf, 0, 0, Transform(0.0, "sensor", "tip", tip_centre, Quat::Identity()));
  // Merged in time order: log rows, events and, each robot second, the contacts recorded in it.
  std::size_t e = 0, contacts = 0, sent = 0;
  double next_cloud = 1.0;
  auto flush_until = [&](double t) {
    while (e < r.events.size() && r.events[e].t_s <= t) {
      const Event& ev = r.events[e++];
      std::string m = "{\"timestamp\": " + Time(ev.t_s) + ", \"state\": \"" +
                      explore::StateName(ev.state) + "\", \"reason\": \"" +
                      explore::ReasonName(ev.reason) + "\", \"trip\": \"" +
                      safety::TripName(ev.trip) + "\", \"tip_m\": " + Vector(ev.tip) + "}";
      w.AddMessage(state, Nanoseconds(ev.t_s), Nanoseconds(ev.t_s), m);
    }
    while (next_cloud <= t) {
      while (contacts < r.contacts.size() && r.contacts[contacts].t_s <= next_cloud) ++contacts;
      if (contacts > sent) {
        w.AddMessage(cloud, Nanoseconds(next_cloud), Nanoseconds(next_cloud),
                     Cloud(next_cloud, r, sent, contacts));
        sent = contacts;
      }
      next_cloud += 1.0;
    }
  };
  for (const LogRow& row : r.log) {
    flush_until(row.t_s);
    const std::uint64_t ns = Nanoseconds(row.t_s);
    w.AddMessage(tf, ns, ns, Transform(row.t_s, "world", "sensor", row.sensor_origin, q));
    w.AddMessage(wrench, ns, ns,
                 "{\"timestamp\": " + Time(row.t_s) +
                     ", \"frame_id\": \"sensor\", \"force_n\": " + Vector(row.wrench.force) +
                     ", \"torque_nm\": " + Vector(row.wrench.torque) + "}");
  }
  flush_until(r.robot_time_s);
  // The last second's, then every contact once, on its own channel.
  if (r.contacts.size() > sent)
    w.AddMessage(cloud, Nanoseconds(r.robot_time_s), Nanoseconds(r.robot_time_s),
                 Cloud(r.robot_time_s, r, sent, r.contacts.size()));
  w.AddMessage(all, Nanoseconds(r.robot_time_s), Nanoseconds(r.robot_time_s),
               Cloud(r.robot_time_s, r, 0, r.contacts.size()));
  return w.Finish();
}

}  // namespace tactus::host
