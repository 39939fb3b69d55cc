// ROS 2 messages for run.mcap (the MCAP "ros2" profile): each type's definition as a
// `ros2msg` schema (the type's .msg text, then each type it uses after a line of 80 '='
// and "MSG: package/Type"), and its messages serialised in CDR as ROS 2 writes them
// (little-endian XCDR1: the encapsulation header 00 01 00 00, then each field aligned to
// its own size from the end of the header). The definitions are those of ROS 2 Humble to
// Jazzy (ros2/common_interfaces), so `ros2 bag play` finds the installed types they name.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "common/math.h"
#include "firmware/core/kinematics/arm_model.h"

namespace tactus::host::ros2 {

// Serialises fields in CDR, little-endian, after the encapsulation header.
class CdrWriter {
 public:
  CdrWriter();
  void U8(std::uint8_t v);
  void Bool(bool v) { U8(v ? 1 : 0); }
  void U32(std::uint32_t v);
  void I32(std::int32_t v);
  void F32(float v);
  void F64(double v);
  void String(std::string_view v);            // uint32 length with the NUL, bytes, NUL
  void Sequence(std::uint32_t n) { U32(n); }  // the element count of a sequence
  void Bytes(std::string_view v);             // a uint8[]: its count, then the bytes
  std::string Take() { return std::move(out_); }

 private:
  void Align(std::size_t n);
  void Raw(const void* p, std::size_t n);
  std::string out_;
};

// A type's name in MCAP (e.g. "geometry_msgs/msg/WrenchStamped") and its schema text.
struct Schema {
  const char* name;
  std::string text;
};
Schema WrenchStampedSchema();
Schema TfMessageSchema();
Schema JointStateSchema();
Schema PointCloud2Schema();
Schema MarkerSchema();

// Times are seconds from the run's start (builtin_interfaces/Time: sec, nanosec).
std::string WrenchStamped(double t_s, std::string_view frame, const Wrench& w);
// One transform, parent -> child.
std::string TfMessage(double t_s, std::string_view parent, std::string_view child,
                      const Vec3& translation, const Quat& rotation);
// The arm's six joints, "joint_1" to "joint_6", positions only (rad).
std::string JointState(double t_s, const kinematics::JointVector& q);
// Points of 24 bytes (float32 x, y, z, nx, ny, nz, little-endian), one row, in `frame`.
std::string PointCloud2(double t_s, std::string_view frame, std::string_view points);
// A TRIANGLE_LIST marker: `triangles` holds three corners a triangle (m, in `frame`).
std::string TriangleMarker(double t_s, std::string_view frame, std::string_view ns,
                           const std::vector<Vec3>& triangles);

}  // namespace tactus::host::ros2
