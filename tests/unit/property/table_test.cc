// The property runs' table: a row reads back as written, a malformed table is refused with
// its line, and the summary's percentiles are the nearest-rank ones.
#include "tests/bench/property/table.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

namespace tactus::property {
namespace {

RunRow Row(std::uint64_t seed, double force) {
  RunRow r;
  r.run_seed = seed;
  r.object = "generated:mug:" + std::to_string(seed);
  r.family = "mug";
  r.started = true;
  r.max_force_n = force;
  r.max_force_state = "follow";
  r.terminated = true;
  r.force_limit_n = 10.0;
  r.planes = 3;
  r.robot_s = 12.5;
  return r;
}

std::string Write(const std::string& name, const std::vector<std::string>& lines) {
  std::string path = ::testing::TempDir() + name;
  std::ofstream out(path);
  for (const std::string& l : lines) out << l << "\n";
  return path;
}

TEST(PropertyTable, ARowReadsBackAsWritten) {
  RunRow a = Row(7, 3.25);
  a.trip = "force_limit";
  a.shaft_points = 2;
  a.max_force_shaft_n = 1.75;
  RunRow b = Row(8, 1.5);
  b.started = false;
  b.problem = "the object overlaps the tool, at its start";
  const std::string path = Write("rows.csv", {kTableHeader, FormatRow(a), FormatRow(b)});
  std::vector<RunRow> rows;
  ASSERT_EQ(ReadTable(path, rows), "");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].run_seed, 7u);
  EXPECT_EQ(rows[0].object, a.object);
  EXPECT_DOUBLE_EQ(rows[0].max_force_n, 3.25);
  EXPECT_EQ(rows[0].trip, "force_limit");
  EXPECT_EQ(rows[0].shaft_points, 2u);
  EXPECT_DOUBLE_EQ(rows[0].max_force_shaft_n, 1.75);
  EXPECT_FALSE(rows[1].started);
  EXPECT_EQ(rows[1].problem, "the object overlaps the tool; at its start");  // no commas
}

TEST(PropertyTable, AMalformedTableIsRefusedWithItsLine) {
  std::vector<RunRow> rows;
  EXPECT_NE(ReadTable(Write("header.csv", {"seed,force"}), rows).find("header.csv:1:"),
            std::string::npos);
  std::string bad = FormatRow(Row(1, 2.0));
  bad.replace(bad.find(",2,"), 3, ",x,");
  EXPECT_NE(ReadTable(Write("bad.csv", {kTableHeader, FormatRow(Row(1, 2.0)), bad}), rows)
                .find("bad.csv:3: a field is not a number"),
            std::string::npos);
  EXPECT_NE(ReadTable(Write("short.csv", {kTableHeader, "1,2,3"}), rows).find("3 fields"),
            std::string::npos);
}

TEST(PropertyTable, CoverageFindsGapsAndRepeats) {
  std::vector<RunRow> rows = {Row(12, 1), Row(10, 1), Row(11, 1)};
  std::uint64_t base = 0;
  long count = 0;
  EXPECT_EQ(CheckCoverage(rows, base, count), "");
  EXPECT_EQ(base, 10u);
  EXPECT_EQ(count, 3);
  rows.push_back(Row(14, 1));
  EXPECT_EQ(CheckCoverage(rows, base, count), "runs 13 to 13 are missing");
  rows.back() = Row(12, 1);
  EXPECT_EQ(CheckCoverage(rows, base, count), "run seed 12 appears twice");
}

TEST(PropertyTable, PercentilesAreNearestRank) {
  std::vector<RunRow> rows;
  for (int i = 1; i <= 1000; ++i) rows.push_back(Row(static_cast<std::uint64_t>(i), 0.01 * i));
  rows.push_back(Row(1001, 11.0));  // one above the limit
  RunRow not_started = Row(1002, 0.0);
  not_started.started = false;
  rows.push_back(not_started);
  const Summary s = Summarize(rows);
  EXPECT_EQ(s.runs, 1002);
  EXPECT_EQ(s.not_started, 1);
  EXPECT_EQ(s.over_limit, 1);
  EXPECT_DOUBLE_EQ(s.max_force, 11.0);
  EXPECT_EQ(s.worst_seed, 1001u);
  // 1001 started: rank ceil(0.99 * 1001) = 991 -> 9.91 N; ceil(0.999 * 1001) = 1000 -> 10.0 N.
  EXPECT_DOUBLE_EQ(s.p99, 9.91);
  EXPECT_DOUBLE_EQ(s.p999, 10.0);
}

TEST(PropertyTable, PeaksAboveTheNominalCountTheOnesWithTheShaftTouching) {
  std::vector<RunRow> rows = {Row(1, 3.9), Row(2, 4.2), Row(3, 4.6), Row(4, 5.1)};
  rows[2].max_force_shaft_n = 1.77;                     // the tip and the shaft at once
  rows[3].max_force_shaft_n = 0.5 * host::kShaftLoadN;  // a brush below the noise: the tip's own
  rows[0].max_force_shaft_n = 2.0;                      // under the nominal: not counted
  const Summary s = Summarize(rows);
  EXPECT_EQ(s.over_nominal, 3);
  EXPECT_EQ(s.over_nominal_shaft, 1);
  EXPECT_NE(FormatSummary(s, "t").find("3 above the nominal 4.0 N, 1 of them with the shaft"),
            std::string::npos);
}

}  // namespace
}  // namespace tactus::property
