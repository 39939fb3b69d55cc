// Reading a run folder back: summary.json and contacts.csv, and their bad forms.
#include "host/run_reader.h"

#include <gtest/gtest.h>

#include <sstream>

namespace tactus::host {
namespace {

const char* const kHeader =
    "timestamp_s,x_mm,y_mm,z_mm,nx,ny,nz,normal_force_N,deformation_mm,stiffness_N_per_m,plane,"
    "point_sigma_mm,status,surface_error_mm,shaft_touching\n";

std::string Parse(const std::string& body, std::vector<model::SurfacePoint>& points) {
  std::istringstream in(std::string(kHeader) + body);
  return ParseContactsCsv(in, "c.csv", points);
}

TEST(RunReader, ContactsComeBackInMetresWithTheirPlanes) {
  std::vector<model::SurfacePoint> p;
  ASSERT_EQ(Parse("1.5,450,2,12,1,0,0,1.6,0.7,2000,3,2,ok,0.05,0\n"
                  "2.5,451,3,196.9,0,0,1,1.6,0.7,2000,top,2,ok,0.05,0\n",
                  p),
            "");
  ASSERT_EQ(p.size(), 2u);
  EXPECT_NEAR(p[0].point.x(), 0.450, 1e-15);
  EXPECT_NEAR(p[0].point.z(), 0.012, 1e-15);
  EXPECT_EQ(p[0].plane, 3);
  EXPECT_EQ(p[1].plane, model::kTopPlane);
  EXPECT_NEAR(p[1].normal.z(), 1.0, 1e-15);
}

TEST(RunReader, BadContactsNameTheFileLineAndProblem) {
  std::vector<model::SurfacePoint> p;
  EXPECT_EQ(Parse("1.5,450,2,12,1,0,0,1.6\n", p),
            "c.csv:2: 8 fields, the header has 15 (truncated?)");
  EXPECT_EQ(Parse("1.5,450,abc,12,1,0,0,1.6,0.7,2000,3,2,ok,0.05,0\n", p),
            "c.csv:2: 'y_mm' is not a finite number: 'abc'");
  EXPECT_EQ(Parse("1.5,450,2,12,1,1,0,1.6,0.7,2000,3,2,ok,0.05,0\n", p),
            "c.csv:2: the normal is not a unit vector");
  EXPECT_EQ(Parse("1.5,450,2,12,1,0,0,1.6,0.7,2000,side,2,ok,0.05,0\n", p),
            "c.csv:2: 'plane' is neither an index nor 'top' or 'host': 'side'");
  EXPECT_EQ(Parse("1.5,4e9,2,12,1,0,0,1.6,0.7,2000,1,2,ok,0.05,0\n", p),
            "c.csv:2: a point beyond a kilometre");
  EXPECT_EQ(Parse("", p), "c.csv: no contacts");
  std::istringstream other("a,b,c\n1,2,3\n");
  EXPECT_EQ(ParseContactsCsv(other, "o.csv", p),
            "o.csv:1: no column 'x_mm' (not a tactus contacts.csv?)");
  EXPECT_TRUE(p.empty());  // untouched by every failure
}

TEST(RunReader, SummaryGivesTheObjectAndItsPlace) {
  RunInfo info;
  ASSERT_EQ(ParseRunSummary(R"({"object": "cone", "seed": 4, "at_mm": [400, -20], "yaw_deg": 30})",
                            "s.json", info),
            "");
  EXPECT_EQ(info.object, "cone");
  EXPECT_EQ(info.seed, 4u);
  EXPECT_EQ(info.at_x_mm, 400.0);
  EXPECT_EQ(info.at_y_mm, -20.0);
  EXPECT_EQ(info.yaw_deg, 30.0);
  EXPECT_EQ(ParseRunSummary(R"({"object": "cone", "se)", "s.json", info),
            "s.json: not a JSON object (truncated?)");
  EXPECT_EQ(ParseRunSummary(R"({"seed": 1})", "s.json", info), "s.json: no \"object\" string");
  EXPECT_EQ(ParseRunSummary(R"({"object": "cone", "at_mm": [1]})", "s.json", info),
            "s.json: \"at_mm\" is not [x, y]");
  EXPECT_EQ(info.object, "cone");
  EXPECT_EQ(info.seed, 4u);  // untouched by the failures
}

}  // namespace
}  // namespace tactus::host
