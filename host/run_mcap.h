// A run as MCAP, written as the run goes (host/mcap_writer.h: zstd chunks, message indexes,
// a summary), so that Foxglove opens and scrubs it, `ros2 bag play` plays it, and a run cut
// by a crash reads up to its last chunk. ROS 2 messages in CDR (host/ros2_messages.h):
//   /tf            tf2_msgs/msg/TFMessage           world -> sensor (100 Hz)
//   /tf_static     tf2_msgs/msg/TFMessage           sensor -> tip (once, transient local)
//   /wrench        geometry_msgs/msg/WrenchStamped  the conditioned wrench, sensor frame (100 Hz)
//   /joint_states  sensor_msgs/msg/JointState       the arm's joints (50 Hz; simulated rig)
//   /contacts      sensor_msgs/msg/PointCloud2      the contacts recorded in each robot second
//   /contacts/all  sensor_msgs/msg/PointCloud2      every contact kept, once, at the end
//   /model         visualization_msgs/msg/Marker    the model's mesh (a triangle list), at the end
// and JSON where no ROS 2 type fits:
//   /state         tactus.State                     every explorer transition: reason, trip
// Log and publish times are robot time in nanoseconds from the run's start. A chunk closes
// once it spans kChunkSpanS of robot time, so a crash loses at most that much.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "host/explore_run.h"
#include "host/live_view.h"
#include "host/mcap_writer.h"

namespace tactus::host {

struct RunMcapTool {
  // The sensor frame's orientation in the world, for rows that carry none (the loopback's).
  Mat3 sensor_rotation = Mat3::Identity();
  Vec3 tip_centre = Vec3::Zero();  // the tip's centre in the sensor frame (m)
};

class RunMcap {
 public:
  static constexpr double kChunkSpanS = 0.5;    // robot seconds a chunk holds at most
  static constexpr double kCloudPeriodS = 1.0;  // /contacts: the new points each robot second
  // /joint_states on every second log row (50 Hz): at the log's 100 Hz it is a quarter of
  // the file (the default bottle's: 2.60 -> 2.97 MB).
  static constexpr std::size_t kJointRowsEvery = 2;
  // zstd's level for the chunks: 6 makes the default bottle's file 3 % smaller than 3
  // (2.60 against 2.68 MB).
  static constexpr int kZstdLevel = 6;

  RunMcap() = default;
  RunMcap(const RunMcap&) = delete;
  RunMcap& operator=(const RunMcap&) = delete;

  // Every channel and message also on `live` (host/live_view.h), from Open or Start on;
  // nullptr for none. The live view must outlive this.
  void AttachLive(LiveView* live) { live_ = live; }
  // Creates the file and writes its header, schemas, channels and the tip's transform.
  // "" or the problem.
  std::string Open(const std::string& path, const RunMcapTool& tool);
  // The same into a sink the caller owns (tests).
  void Start(McapSink& sink, const RunMcapTool& tool);
  // Writes what `r` gained since the last call (rows, events, contacts).
  void Update(const ExploreResult& r);
  // Hands everything written to the disk (fdatasync), for the journal's flush.
  void Sync();
  // The file's bytes through `writer`'s thread (nullptr: written here again), so that Update
  // never waits for the disk (the journal's).
  void RouteTo(BackgroundWriter* writer) { file_.Route(writer); }
  // The last second's contacts, every contact kept (`r.contacts`, after withdrawals) on
  // /contacts/all, the model (three corners a triangle, world, m; none if empty), then the
  // summary; closes the file. "" or the problem.
  std::string Finish(const ExploreResult& r, const std::vector<Vec3>& model_triangles);

  bool is_open() const { return writer_ != nullptr; }
  const McapWriter* writer() const { return writer_.get(); }

 private:
  struct Pending {
    double t_s;
    float values[6];  // x, y, z, nx, ny, nz
  };
  void Until(const ExploreResult& r, double t_s);  // events and clouds up to t_s
  void Add(std::uint16_t channel, double t_s, const std::string& data);

  FileSink file_;
  LiveView* live_ = nullptr;
  std::map<std::string, std::uint16_t> schema_ids_;  // by type name
  std::unique_ptr<McapWriter> writer_;
  RunMcapTool tool_;
  std::uint16_t tf_ = 0, tf_static_ = 0, wrench_ = 0, joints_ = 0, cloud_ = 0, all_ = 0, model_ = 0,
                state_ = 0;
  std::size_t rows_ = 0, events_ = 0, contacts_ = 0;
  std::vector<Pending> pending_;
  double next_cloud_s_ = kCloudPeriodS;
  double chunk_from_s_ = 0.0;
};

}  // namespace tactus::host
