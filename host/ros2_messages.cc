#include "host/ros2_messages.h"

#include <cmath>
#include <cstring>
#include <initializer_list>

namespace tactus::host::ros2 {
namespace {

// The definitions, as in ros2/common_interfaces (comments left out).
constexpr const char* kTime = "int32 sec\nuint32 nanosec\n";
constexpr const char* kDuration = "int32 sec\nuint32 nanosec\n";
constexpr const char* kHeader = "builtin_interfaces/Time stamp\nstring frame_id\n";
constexpr const char* kVector3 = "float64 x\nfloat64 y\nfloat64 z\n";
constexpr const char* kPoint = "float64 x\nfloat64 y\nfloat64 z\n";
constexpr const char* kQuaternion = "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n";
constexpr const char* kWrench = "Vector3 force\nVector3 torque\n";
constexpr const char* kTransform = "Vector3 translation\nQuaternion rotation\n";
constexpr const char* kTransformStamped =
    "std_msgs/Header header\nstring child_frame_id\nTransform transform\n";
constexpr const char* kPose = "Point position\nQuaternion orientation\n";
constexpr const char* kColorRgba = "float32 r\nfloat32 g\nfloat32 b\nfloat32 a\n";
constexpr const char* kPointField =
    "uint8 INT8    = 1\nuint8 UINT8   = 2\nuint8 INT16   = 3\nuint8 UINT16  = 4\n"
    "uint8 INT32   = 5\nuint8 UINT32  = 6\nuint8 FLOAT32 = 7\nuint8 FLOAT64 = 8\n"
    "string name\nuint32 offset\nuint8  datatype\nuint32 count\n";
constexpr const char* kCompressedImage = "std_msgs/Header header\nstring format\nuint8[] data\n";
constexpr const char* kUvCoordinate = "float32 u\nfloat32 v\n";
constexpr const char* kMeshFile = "string filename\nuint8[] data\n";

struct Part {
  const char* name;  // package/Type
  const char* text;
};

// The main text, then each part after the separator ROS's tools write.
std::string Definition(const char* main, std::initializer_list<Part> parts) {
  std::string s = main;
  for (const Part& p : parts) {
    s += std::string(80, '=');
    s += "\nMSG: ";
    s += p.name;
    s += "\n";
    s += p.text;
  }
  return s;
}

void Time(CdrWriter& w, double t_s) {
  const double ns = t_s > 0.0 ? std::round(t_s * 1e9) : 0.0;
  const auto total = static_cast<std::uint64_t>(ns);
  w.I32(static_cast<std::int32_t>(total / 1000000000u));
  w.U32(static_cast<std::uint32_t>(total % 1000000000u));
}

void Header(CdrWriter& w, double t_s, std::string_view frame) {
  Time(w, t_s);
  w.String(frame);
}

void Vector(CdrWriter& w, const Vec3& v) {
  w.F64(v.x());
  w.F64(v.y());
  w.F64(v.z());
}

void Rotation(CdrWriter& w, const Quat& q) {
  w.F64(q.x());
  w.F64(q.y());
  w.F64(q.z());
  w.F64(q.w());
}

}  // namespace

CdrWriter::CdrWriter() { out_.assign("\x00\x01\x00\x00", 4); }  // CDR, little-endian

void CdrWriter::Align(std::size_t n) {
  while ((out_.size() - 4) % n != 0) out_.push_back('\0');
}

void CdrWriter::Raw(const void* p, std::size_t n) {
  out_.append(static_cast<const char*>(p), n);  // little-endian host (x86-64)
}

void CdrWriter::U8(std::uint8_t v) { Raw(&v, 1); }
void CdrWriter::U32(std::uint32_t v) {
  Align(4);
  Raw(&v, 4);
}
void CdrWriter::I32(std::int32_t v) {
  Align(4);
  Raw(&v, 4);
}
void CdrWriter::F32(float v) {
  Align(4);
  Raw(&v, 4);
}
void CdrWriter::F64(double v) {
  Align(8);
  Raw(&v, 8);
}
void CdrWriter::String(std::string_view v) {
  U32(static_cast<std::uint32_t>(v.size() + 1));
  Raw(v.data(), v.size());
  out_.push_back('\0');
}
void CdrWriter::Bytes(std::string_view v) {
  U32(static_cast<std::uint32_t>(v.size()));
  Raw(v.data(), v.size());
}

Schema WrenchStampedSchema() {
  return {"geometry_msgs/msg/WrenchStamped", Definition("std_msgs/Header header\nWrench wrench\n",
                                                        {{"std_msgs/Header", kHeader},
                                                         {"builtin_interfaces/Time", kTime},
                                                         {"geometry_msgs/Wrench", kWrench},
                                                         {"geometry_msgs/Vector3", kVector3}})};
}

Schema TfMessageSchema() {
  return {"tf2_msgs/msg/TFMessage",
          Definition("geometry_msgs/TransformStamped[] transforms\n",
                     {{"geometry_msgs/TransformStamped", kTransformStamped},
                      {"std_msgs/Header", kHeader},
                      {"builtin_interfaces/Time", kTime},
                      {"geometry_msgs/Transform", kTransform},
                      {"geometry_msgs/Vector3", kVector3},
                      {"geometry_msgs/Quaternion", kQuaternion}})};
}

Schema JointStateSchema() {
  return {"sensor_msgs/msg/JointState",
          Definition("std_msgs/Header header\nstring[] name\nfloat64[] position\n"
                     "float64[] velocity\nfloat64[] effort\n",
                     {{"std_msgs/Header", kHeader}, {"builtin_interfaces/Time", kTime}})};
}

Schema PointCloud2Schema() {
  return {"sensor_msgs/msg/PointCloud2",
          Definition("std_msgs/Header header\nuint32 height\nuint32 width\nPointField[] fields\n"
                     "bool    is_bigendian\nuint32  point_step\nuint32  row_step\n"
                     "uint8[] data\nbool is_dense\n",
                     {{"std_msgs/Header", kHeader},
                      {"builtin_interfaces/Time", kTime},
                      {"sensor_msgs/PointField", kPointField}})};
}

Schema MarkerSchema() {
  return {"visualization_msgs/msg/Marker",
          Definition("int32 ARROW=0\nint32 CUBE=1\nint32 SPHERE=2\nint32 CYLINDER=3\n"
                     "int32 LINE_STRIP=4\nint32 LINE_LIST=5\nint32 CUBE_LIST=6\n"
                     "int32 SPHERE_LIST=7\nint32 POINTS=8\nint32 TEXT_VIEW_FACING=9\n"
                     "int32 MESH_RESOURCE=10\nint32 TRIANGLE_LIST=11\n"
                     "int32 ADD=0\nint32 MODIFY=0\nint32 DELETE=2\nint32 DELETEALL=3\n"
                     "std_msgs/Header header\nstring ns\nint32 id\nint32 type\nint32 action\n"
                     "geometry_msgs/Pose pose\ngeometry_msgs/Vector3 scale\n"
                     "std_msgs/ColorRGBA color\nbuiltin_interfaces/Duration lifetime\n"
                     "bool frame_locked\ngeometry_msgs/Point[] points\n"
                     "std_msgs/ColorRGBA[] colors\nstring texture_resource\n"
                     "sensor_msgs/CompressedImage texture\nUVCoordinate[] uv_coordinates\n"
                     "string text\nstring mesh_resource\nMeshFile mesh_file\n"
                     "bool mesh_use_embedded_materials\n",
                     {{"std_msgs/Header", kHeader},
                      {"builtin_interfaces/Time", kTime},
                      {"geometry_msgs/Pose", kPose},
                      {"geometry_msgs/Point", kPoint},
                      {"geometry_msgs/Quaternion", kQuaternion},
                      {"geometry_msgs/Vector3", kVector3},
                      {"std_msgs/ColorRGBA", kColorRgba},
                      {"builtin_interfaces/Duration", kDuration},
                      {"sensor_msgs/CompressedImage", kCompressedImage},
                      {"visualization_msgs/UVCoordinate", kUvCoordinate},
                      {"visualization_msgs/MeshFile", kMeshFile}})};
}

std::string WrenchStamped(double t_s, std::string_view frame, const Wrench& wrench) {
  CdrWriter w;
  Header(w, t_s, frame);
  Vector(w, wrench.force);
  Vector(w, wrench.torque);
  return w.Take();
}

std::string TfMessage(double t_s, std::string_view parent, std::string_view child,
                      const Vec3& translation, const Quat& rotation) {
  CdrWriter w;
  w.Sequence(1);
  Header(w, t_s, parent);
  w.String(child);
  Vector(w, translation);
  Rotation(w, rotation);
  return w.Take();
}

std::string JointState(double t_s, const kinematics::JointVector& q) {
  CdrWriter w;
  Header(w, t_s, "");
  const auto n = static_cast<std::uint32_t>(q.size());
  w.Sequence(n);
  for (std::uint32_t i = 0; i < n; ++i) w.String("joint_" + std::to_string(i + 1));
  w.Sequence(n);
  for (std::uint32_t i = 0; i < n; ++i) w.F64(q(static_cast<int>(i)));
  w.Sequence(0);  // velocity
  w.Sequence(0);  // effort
  return w.Take();
}

std::string PointCloud2(double t_s, std::string_view frame, std::string_view points) {
  constexpr std::uint32_t kStride = 24;
  constexpr std::uint8_t kFloat32 = 7;
  const auto n = static_cast<std::uint32_t>(points.size() / kStride);
  CdrWriter w;
  Header(w, t_s, frame);
  w.U32(1);  // height: one row
  w.U32(n);  // width
  const char* names[] = {"x", "y", "z", "nx", "ny", "nz"};
  w.Sequence(6);
  for (std::uint32_t k = 0; k < 6; ++k) {
    w.String(names[k]);
    w.U32(4 * k);
    w.U8(kFloat32);
    w.U32(1);
  }
  w.Bool(false);  // little-endian
  w.U32(kStride);
  w.U32(kStride * n);
  w.Bytes(points.substr(0, static_cast<std::size_t>(n) * kStride));
  w.Bool(true);  // no invalid points
  return w.Take();
}

std::string TriangleMarker(double t_s, std::string_view frame, std::string_view ns,
                           const std::vector<Vec3>& triangles) {
  constexpr std::int32_t kTriangleList = 11, kAdd = 0;
  CdrWriter w;
  Header(w, t_s, frame);
  w.String(ns);
  w.I32(0);  // id
  w.I32(kTriangleList);
  w.I32(kAdd);
  Vector(w, Vec3::Zero());  // pose: the points are in `frame`
  Rotation(w, Quat::Identity());
  Vector(w, Vec3(1.0, 1.0, 1.0));  // scale
  for (float c : {0.75f, 0.78f, 0.82f, 1.0f}) w.F32(c);
  w.I32(0);  // lifetime: forever
  w.U32(0);
  w.Bool(false);  // frame_locked
  const std::size_t n = triangles.size() / 3 * 3;
  w.Sequence(static_cast<std::uint32_t>(n));
  for (std::size_t i = 0; i < n; ++i) Vector(w, triangles[i]);
  w.Sequence(0);  // colors: the one colour
  w.String("");   // texture_resource
  Header(w, 0.0, "");
  w.String("");   // texture.format
  w.Bytes("");    // texture.data
  w.Sequence(0);  // uv_coordinates
  w.String("");   // text
  w.String("");   // mesh_resource
  w.String("");   // mesh_file.filename
  w.Bytes("");    // mesh_file.data
  w.Bool(false);  // mesh_use_embedded_materials
  return w.Take();
}

}  // namespace tactus::host::ros2
