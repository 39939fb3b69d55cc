// The paper's record turned into world contact points.
#include "host/contact_log.h"

#include <gtest/gtest.h>

#include <sstream>

#include "tests/support/contact_fixtures.h"

namespace tactus::host {
namespace {

// Rows of the paper's record for contacts at known world points: the tool points down
// (sensor frame rotated 180 deg about x), the sensor origin moves in x between rows.
struct Synthetic {
  std::string csv;
  std::vector<Vec3> world_points_mm;
};

Synthetic MakeLog(double mu) {
  const contact::ToolGeometry tool;
  const Mat3 world_from_sensor =
      Eigen::AngleAxisd(3.14159265358979323846, Vec3::UnitX()).toRotationMatrix();
  Random random(4);
  Synthetic s;
  std::ostringstream csv;
  csv << "timestamp_s,x_mm,y_mm,z_mm,Fx_N,Fy_N,Fz_N,Tx_Nm,Ty_Nm,Tz_Nm\n";
  for (int k = 0; k < 20; ++k) {
    const Vec3 origin_m(0.400 + 0.001 * k, 0.0, 0.300);
    const Vec3 n = testing::RandomNormalInCap(random, tool.Axis(), -0.2);
    const Vec3 slide_world = Vec3::UnitX();  // the tip moves +x in the world
    const Vec3 slide = world_from_sensor.transpose() * slide_world;
    const Wrench w = testing::TipContactWrench(tool, n, slide, 2.0, mu);
    csv.precision(17);
    csv << 0.01 * k << ',' << origin_m.x() * 1e3 << ',' << origin_m.y() * 1e3 << ','
        << origin_m.z() * 1e3 << ',' << w.force.x() << ',' << w.force.y() << ',' << w.force.z()
        << ',' << w.torque.x() << ',' << w.torque.y() << ',' << w.torque.z() << '\n';
    s.world_points_mm.push_back(
        (origin_m + world_from_sensor * (tool.tip_centre + tool.tip_radius * n)) * 1e3);
  }
  csv << "20.0,400,0,300,0.01,0,0,0,0,0\n";  // a row without contact: filtered out
  s.csv = csv.str();
  return s;
}

std::vector<Vec3> Points(const std::string& output) {
  std::vector<Vec3> points;
  std::istringstream in(output);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string field;
    double v[4];
    for (double& x : v) {
      std::getline(row, field, ',');
      x = std::stod(field);
    }
    points.emplace_back(v[1], v[2], v[3]);
  }
  return points;
}

TEST(ContactLog, RecoversWorldPointsFromThePapersRecord) {
  for (SolverChoice solver : {SolverChoice::kWrench, SolverChoice::kFusion}) {
    const Synthetic log = MakeLog(0.3);
    std::istringstream in(log.csv);
    std::ostringstream out;
    ContactLogOptions options;
    options.solver = solver;
    ContactLogSummary summary;
    ASSERT_EQ(ConvertContactLog(in, "log.csv", options, out, summary), "");
    EXPECT_EQ(summary.rows, 21);
    EXPECT_EQ(summary.contacts, 20);
    EXPECT_EQ(summary.flagged, 0);
    const std::vector<Vec3> points = Points(out.str());
    ASSERT_EQ(points.size(), log.world_points_mm.size());
    for (std::size_t k = 0; k < points.size(); ++k) {
      EXPECT_LT((points[k] - log.world_points_mm[k]).norm(), 1e-6);
    }
  }
}

TEST(ContactLog, ThePapersRuleShowsItsFrictionBias) {
  const Synthetic log = MakeLog(0.3);
  std::istringstream in(log.csv);
  std::ostringstream out;
  ContactLogOptions options;
  options.solver = SolverChoice::kPaper;
  ContactLogSummary summary;
  ASSERT_EQ(ConvertContactLog(in, "log.csv", options, out, summary), "");
  const std::vector<Vec3> points = Points(out.str());
  for (std::size_t k = 0; k < points.size(); ++k) {
    EXPECT_NEAR((points[k] - log.world_points_mm[k]).norm(), 2.9, 0.05);
  }
}

TEST(ContactLog, BadInputNamesTheFileAndLine) {
  ContactLogOptions options;
  ContactLogSummary summary;
  std::ostringstream out;
  std::istringstream bad_number(
      "timestamp,x,y,z,Fx,Fy,Fz,Tx,Ty,Tz\n0,1,2,3,4,5,6,7,8,9\n0.1,1,2,3,abc,5,6,7,8,9\n");
  EXPECT_EQ(ConvertContactLog(bad_number, "run.csv", options, out, summary),
            "run.csv:3: column 5 is not a finite number: 'abc'");
  // Found by fuzzing the loaders: values beyond any rig are refused, not solved.
  std::istringstream huge_force("0,1,2,3,4,5,6,7,8,9\n0.1,1,2,3,4e200,5,6,7,8,9\n");
  EXPECT_EQ(ConvertContactLog(huge_force, "run.csv", options, out, summary),
            "run.csv:2: column 5 is beyond any rig's range (+-100000): '4e200'");
  std::istringstream short_row("0,1,2,3,4,5,6,7,8,9\n0,1,2\n");
  EXPECT_EQ(ConvertContactLog(short_row, "run.csv", options, out, summary),
            "run.csv:2: expected 10 comma-separated values (timestamp, x, y, z, Fx, Fy, Fz, Tx, "
            "Ty, Tz), found 3");
  std::istringstream nan_row("0,1,2,3,nan,5,6,7,8,9\n1,1,2,3,nan,5,6,7,8,9\n");
  EXPECT_NE(ConvertContactLog(nan_row, "run.csv", options, out, summary).find("run.csv:2:"),
            std::string::npos);
}

}  // namespace
}  // namespace tactus::host
