#include "host/run_mcap.h"

#include <cmath>
#include <cstring>
#include <sstream>
#include <utility>

#include "host/ros2_messages.h"

namespace tactus::host {
namespace {

// The state's JSON Schema (no ROS 2 type fits it).
constexpr const char* kTimeSchema =
    R"({"type": "object", "properties": {"sec": {"type": "integer", "minimum": 0}, )"
    R"("nsec": {"type": "integer", "minimum": 0, "maximum": 999999999}}})";
constexpr const char* kVector3Schema =
    R"({"type": "object", "properties": {"x": {"type": "number"}, "y": {"type": "number"}, )"
    R"("z": {"type": "number"}}})";
std::string StateSchema() {
  std::ostringstream o;
  o << R"({"title": "tactus.State", "description": "an explorer transition", )"
    << R"("type": "object", "properties": {"timestamp": )" << kTimeSchema
    << R"(, "state": {"type": "string"}, "reason": {"type": "string"}, )"
    << R"("trip": {"type": "string"}, "tip_m": )" << kVector3Schema << "}}";
  return o.str();
}

// /tf_static as ROS 2 offers it: reliable, transient local (a late subscriber gets it).
constexpr const char* kTransientLocalQos =
    "- history: 3\n  depth: 0\n  reliability: 1\n  durability: 1\n"
    "  deadline:\n    sec: 2147483647\n    nsec: 4294967295\n"
    "  lifespan:\n    sec: 2147483647\n    nsec: 4294967295\n  liveliness: 1\n"
    "  liveliness_lease_duration:\n    sec: 2147483647\n    nsec: 4294967295\n"
    "  avoid_ros_namespace_conventions: false\n";

// Values on a binary grid, so that the low bytes of each float64 are zero and the chunks
// compress (the sensor's noise fills them otherwise): force to 2^-14 N (6e-5 N), torque to
// 2^-18 N m (4e-6 N m), positions to 2^-23 m (0.12 um), joints and unit quaternions to
// 2^-24 (6e-8). Each is far below what the instruments resolve (the Mini45 counts 1/80 N,
// its noise is 0.02 N) and below the 1e-4 and 1e-6 m read_mcap.mjs checks against the CSVs.
constexpr int kForceBits = 14, kTorqueBits = 18, kPositionBits = 23, kAngleBits = 24;

double Grid(double v, int bits) { return std::ldexp(std::nearbyint(std::ldexp(v, bits)), -bits); }
Vec3 Grid(const Vec3& v, int bits) {
  return {Grid(v.x(), bits), Grid(v.y(), bits), Grid(v.z(), bits)};
}
Quat Grid(const Quat& q) {
  return {Grid(q.w(), kAngleBits), Grid(q.x(), kAngleBits), Grid(q.y(), kAngleBits),
          Grid(q.z(), kAngleBits)};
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

void AppendPoint(std::string& bytes, const float (&values)[6]) {
  for (float f : values) {
    char b[4];
    std::memcpy(b, &f, 4);  // little-endian host (x86-64)
    bytes.append(b, 4);
  }
}

void PointValues(const RecordedContact& c, float (&values)[6]) {
  const Vec3& p = c.contact.point;
  const Vec3& n = c.contact.normal;
  const double v[6] = {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()};
  for (int k = 0; k < 6; ++k) values[k] = static_cast<float>(v[k]);
}

}  // namespace

std::string RunMcap::Open(const std::string& path, const RunMcapTool& tool) {
  std::string problem = file_.Open(path);
  if (!problem.empty()) return problem;
  Start(file_, tool);
  return "";
}

void RunMcap::Start(McapSink& sink, const RunMcapTool& tool) {
  tool_ = tool;
  McapOptions options;
  options.profile = "ros2";
  options.zstd_level = kZstdLevel;
  writer_ = std::make_unique<McapWriter>(options, sink);
  // Each channel into the file and, with a live view, advertised on it.
  // A transient-local channel (/tf_static) is latched on the live view: a viewer that
  // subscribes late gets its last message.
  auto channel = [this](const std::string& name, const char* schema_encoding,
                        const std::string& text, const char* topic, const char* encoding,
                        const std::map<std::string, std::string>& metadata = {}) {
    const bool latched = metadata.count("offered_qos_profiles") > 0 &&
                         metadata.at("offered_qos_profiles") == kTransientLocalQos;
    auto [it, added] = schema_ids_.try_emplace(name, 0);
    if (added) it->second = writer_->AddSchema(name, schema_encoding, text);
    const std::uint16_t id = writer_->AddChannel(it->second, topic, encoding, metadata);
    if (live_ != nullptr)
      live_->Advertise({id, topic, encoding, name, schema_encoding, text, latched});
    return id;
  };
  auto ros2 = [&channel](const ros2::Schema& s, const char* topic,
                         const std::map<std::string, std::string>& metadata = {}) {
    return channel(s.name, "ros2msg", s.text, topic, "cdr", metadata);
  };
  schema_ids_.clear();
  tf_ = ros2(ros2::TfMessageSchema(), "/tf");
  tf_static_ =
      ros2(ros2::TfMessageSchema(), "/tf_static", {{"offered_qos_profiles", kTransientLocalQos}});
  wrench_ = ros2(ros2::WrenchStampedSchema(), "/wrench");
  joints_ = ros2(ros2::JointStateSchema(), "/joint_states");
  cloud_ = ros2(ros2::PointCloud2Schema(), "/contacts");
  all_ = ros2(ros2::PointCloud2Schema(), "/contacts/all");
  model_ = ros2(ros2::MarkerSchema(), "/model");
  state_ = channel("tactus.State", "jsonschema", StateSchema(), "/state", "json");
  rows_ = events_ = contacts_ = 0;
  pending_.clear();
  next_cloud_s_ = kCloudPeriodS;
  chunk_from_s_ = 0.0;
  Add(tf_static_, 0.0, ros2::TfMessage(0.0, "sensor", "tip", tool.tip_centre, Quat::Identity()));
}

void RunMcap::Add(std::uint16_t channel, double t_s, const std::string& data) {
  if (writer_->pending_messages() == 0) chunk_from_s_ = t_s;
  if (t_s - chunk_from_s_ >= kChunkSpanS) {
    writer_->CloseChunk();
    chunk_from_s_ = t_s;
  }
  writer_->AddMessage(channel, Nanoseconds(t_s), Nanoseconds(t_s), data);
  if (live_ != nullptr) live_->Publish(channel, Nanoseconds(t_s), data);
}

void RunMcap::Until(const ExploreResult& r, double t_s) {
  for (; events_ < r.events.size() && r.events[events_].t_s <= t_s; ++events_) {
    const Event& ev = r.events[events_];
    Add(state_, ev.t_s,
        "{\"timestamp\": " + Time(ev.t_s) + ", \"state\": \"" + explore::StateName(ev.state) +
            "\", \"reason\": \"" + EventReasonName(ev) + "\", \"trip\": \"" +
            safety::TripName(ev.trip) + "\", \"tip_m\": " + Vector(ev.tip) + "}");
  }
  while (next_cloud_s_ <= t_s) {
    std::size_t n = 0;
    std::string bytes;
    for (; n < pending_.size() && pending_[n].t_s <= next_cloud_s_; ++n)
      AppendPoint(bytes, pending_[n].values);
    if (n > 0) {
      pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(n));
      Add(cloud_, next_cloud_s_, ros2::PointCloud2(next_cloud_s_, "world", bytes));
    }
    next_cloud_s_ += kCloudPeriodS;
  }
}

void RunMcap::Update(const ExploreResult& r) {
  if (!writer_) return;
  for (; contacts_ < r.contacts.size(); ++contacts_) {
    Pending p{r.contacts[contacts_].t_s, {}};
    PointValues(r.contacts[contacts_], p.values);
    pending_.push_back(p);
  }
  const Quat held(tool_.sensor_rotation);
  for (; rows_ < r.log.size(); ++rows_) {
    const LogRow& row = r.log[rows_];
    Until(r, row.t_s);
    Add(tf_, row.t_s,
        ros2::TfMessage(row.t_s, "world", "sensor", Grid(row.sensor_origin, kPositionBits),
                        Grid(row.has_pose ? row.sensor_rotation : held)));
    const Wrench w{Grid(row.wrench.force, kForceBits), Grid(row.wrench.torque, kTorqueBits)};
    Add(wrench_, row.t_s, ros2::WrenchStamped(row.t_s, "sensor", w));
    if (row.has_pose && rows_ % kJointRowsEvery == 0) {
      kinematics::JointVector q;
      for (int i = 0; i < q.size(); ++i) q(i) = Grid(row.joints(i), kAngleBits);
      Add(joints_, row.t_s, ros2::JointState(row.t_s, q));
    }
  }
}

void RunMcap::Sync() {
  if (file_.is_open()) file_.Sync();
}

std::string RunMcap::Finish(const ExploreResult& r, const std::vector<Vec3>& model_triangles) {
  if (!writer_) return "run.mcap was not opened";
  Update(r);
  const double end = std::fmax(r.robot_time_s, r.log.empty() ? 0.0 : r.log.back().t_s);
  Until(r, end);
  std::string bytes;
  for (const Pending& p : pending_) AppendPoint(bytes, p.values);
  if (!pending_.empty()) Add(cloud_, end, ros2::PointCloud2(end, "world", bytes));
  pending_.clear();
  bytes.clear();
  for (const RecordedContact& c : r.contacts) {
    float values[6];
    PointValues(c, values);
    AppendPoint(bytes, values);
  }
  Add(all_, end, ros2::PointCloud2(end, "world", bytes));
  if (!model_triangles.empty()) {
    std::vector<Vec3> corners(model_triangles.size());
    for (std::size_t i = 0; i < corners.size(); ++i)
      corners[i] = Grid(model_triangles[i], kPositionBits);
    Add(model_, end, ros2::TriangleMarker(end, "world", "model", corners));
  }
  const bool ok = writer_->Finish();
  writer_.reset();
  file_.Sync();
  file_.Close();
  return ok ? "" : "cannot write run.mcap (the disk is full?)";
}

}  // namespace tactus::host
