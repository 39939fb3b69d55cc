// ROS 2 messages in CDR (host/ros2_messages.h) against the layout ROS 2 writes, and the run's
// MCAP stream (host/run_mcap.h): chunks by robot time, each second's new contacts.
#include "host/ros2_messages.h"

#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "host/run_mcap.h"

namespace tactus::host {
namespace {

double F64At(const std::string& s, std::size_t at) {
  double v = 0.0;
  std::memcpy(&v, s.data() + at, 8);
  return v;
}
std::uint32_t U32At(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  std::memcpy(&v, s.data() + at, 4);
  return v;
}

TEST(Ros2Messages, AWrenchStampedIsLaidOutAsCdrWithItsFieldsAligned) {
  Wrench w;
  w.force = Vec3(1.0, 2.0, 3.0);
  w.torque = Vec3(-0.5, 0.25, 0.125);
  const std::string m = ros2::WrenchStamped(1.5, "sensor", w);
  // Header 00 01 00 00; stamp 1 s + 500,000,000 ns; "sensor" with its NUL (length 7);
  // then the float64s aligned to 8 from the end of the header: at 4 + 24.
  ASSERT_EQ(m.size(), 4u + 24 + 48);
  EXPECT_EQ(m.substr(0, 4), std::string("\x00\x01\x00\x00", 4));
  EXPECT_EQ(U32At(m, 4), 1u);
  EXPECT_EQ(U32At(m, 8), 500000000u);
  EXPECT_EQ(U32At(m, 12), 7u);
  EXPECT_EQ(std::string(m.data() + 16, 7), std::string("sensor\0", 7));
  EXPECT_EQ(m.substr(23, 5), std::string(5, '\0'));  // the padding
  EXPECT_EQ(F64At(m, 28), 1.0);
  EXPECT_EQ(F64At(m, 28 + 40), 0.125);
}

TEST(Ros2Messages, APointCloud2HoldsItsPointsInOneRow) {
  std::string points(48, '\0');
  const float x = 0.45f;
  std::memcpy(points.data() + 24, &x, 4);
  const std::string m = ros2::PointCloud2(2.0, "world", points);
  // Header: 4 + 4 + (4 + 6) = 18, aligned to 20: height 1, width 2.
  EXPECT_EQ(U32At(m, 4 + 20), 1u);
  EXPECT_EQ(U32At(m, 4 + 24), 2u);
  EXPECT_EQ(U32At(m, 4 + 28), 6u);  // six fields
  // The data is the last 48 bytes but one (is_dense), after its count.
  ASSERT_GT(m.size(), 53u);
  EXPECT_EQ(U32At(m, m.size() - 53), 48u);
  float back = 0.0f;
  std::memcpy(&back, m.data() + m.size() - 49 + 24, 4);
  EXPECT_EQ(back, x);
  EXPECT_EQ(m.back(), '\x01');
}

TEST(Ros2Messages, SchemasNameTheirTypesAndCarryEachTypeTheyUse) {
  const ros2::Schema s = ros2::TfMessageSchema();
  EXPECT_STREQ(s.name, "tf2_msgs/msg/TFMessage");
  EXPECT_EQ(s.text.rfind("geometry_msgs/TransformStamped[] transforms\n", 0), 0u);
  for (const char* part : {"MSG: geometry_msgs/TransformStamped\n", "MSG: std_msgs/Header\n",
                           "MSG: builtin_interfaces/Time\n", "MSG: geometry_msgs/Quaternion\n"})
    EXPECT_NE(s.text.find(std::string(80, '=') + "\n" + part), std::string::npos) << part;
  EXPECT_NE(ros2::MarkerSchema().text.find("MSG: visualization_msgs/MeshFile\n"),
            std::string::npos);
}

TEST(RunMcap, ChunksSpanHalfARobotSecondAndCloudsCarryEachSecondsNewPoints) {
  ExploreResult r;
  for (int i = 0; i < 300; ++i) {  // 3 s at 100 Hz
    LogRow row{0.01 * i, Vec3(0.4, 0.0, 0.2), Wrench()};
    row.has_pose = true;
    r.log.push_back(row);
  }
  for (int i = 0; i < 5; ++i) {
    RecordedContact c;
    c.t_s = 0.5 + 0.5 * i;  // 0.5, 1.0 | 1.5, 2.0 | 2.5
    c.contact.point = Vec3(0.45, 0.01 * i, 0.1);
    c.contact.normal = Vec3::UnitX();
    r.contacts.push_back(c);
  }
  r.robot_time_s = 3.0;
  StringSink sink;
  RunMcap mcap;
  mcap.Start(sink, {});
  mcap.Update(r);
  ASSERT_NE(mcap.writer(), nullptr);
  // 3 s of rows: chunks closed at 0.5, 1.0, ... 2.5 s; the last still open.
  EXPECT_EQ(mcap.writer()->chunks(), 5u);
  const std::uint64_t before = mcap.writer()->messages();
  ASSERT_EQ(mcap.Finish(r, {}), "");
  // /tf_static, then per row /tf and /wrench, every second row /joint_states; clouds at 1 s
  // and 2 s, the rest at the end; /contacts/all.
  EXPECT_EQ(before, 1u + 300 + 300 + 150 + 2);
  EXPECT_GT(sink.bytes().size(), 100u);
  EXPECT_EQ(sink.bytes().substr(sink.bytes().size() - 8), std::string("\x89MCAP0\r\n", 8));
}

}  // namespace
}  // namespace tactus::host
