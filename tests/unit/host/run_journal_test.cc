// The run journal (host/run_journal.h): the folder on disk while the run goes, the same
// rows the final folder has, and a record cut by a crash skipped (and said) on reading.
#include "host/run_journal.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "host/run_reader.h"

namespace tactus::host {
namespace {

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

RecordedContact Contact(double t, double x) {
  RecordedContact c;
  c.t_s = t;
  c.contact.point = Vec3(x, 0.0, 0.012);
  c.contact.normal = Vec3::UnitX();
  c.contact.plane = 0;
  return c;
}

TEST(RunJournal, WritesRowsAsTheyComeAndMarksTheSummaryPartial) {
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("tactus-journal-" + std::to_string(getpid())))
          .string();
  std::filesystem::remove_all(dir);
  RunJournal journal(std::chrono::milliseconds(0));  // flush on every update
  const RunInfo info{"cylinder", 7, 450.0, 10.0, 0.0};
  ASSERT_EQ(journal.Open(dir, info), "");
  RunInfo read;
  ASSERT_EQ(ReadRunSummary(dir + "/summary.json", read), "");
  EXPECT_TRUE(read.partial);
  EXPECT_EQ(read.object, "cylinder");
  EXPECT_EQ(read.at_y_mm, 10.0);
  EXPECT_EQ(Slurp(dir + "/contacts.csv"), kContactsHeader);

  ExploreResult r;
  r.contacts.push_back(Contact(1.0, 0.47));
  r.log.push_back({0.5, Vec3(0.4, 0.0, 0.2), Wrench()});
  journal.Update(r);
  EXPECT_EQ(Slurp(dir + "/contacts.csv"),
            std::string(kContactsHeader) + ContactLine(r.contacts[0]));
  r.contacts.push_back(Contact(1.1, 0.48));
  r.log.push_back({0.51, Vec3(0.4, 0.0, 0.2), Wrench()});
  journal.Update(r);
  EXPECT_EQ(Slurp(dir + "/contacts.csv"),
            std::string(kContactsHeader) + ContactLine(r.contacts[0]) + ContactLine(r.contacts[1]));
  EXPECT_EQ(Slurp(dir + "/log.csv"),
            std::string(kLogHeader) + LogLine(r.log[0]) + LogLine(r.log[1]));
  std::vector<model::SurfacePoint> points;
  std::size_t incomplete = 0;
  ASSERT_EQ(ReadContactsCsv(dir + "/contacts.csv", points, &incomplete), "");
  EXPECT_EQ(points.size(), 2u);
  EXPECT_EQ(incomplete, 0u);
  std::filesystem::remove_all(dir);
}

TEST(RunJournal, ACutLastRecordIsSkippedAndCounted) {
  const std::string whole = ContactLine(Contact(1.0, 0.47));
  const std::string cut = ContactLine(Contact(1.1, 0.48)).substr(0, 20);  // no newline
  std::istringstream in(std::string(kContactsHeader) + whole + cut);
  std::vector<model::SurfacePoint> points;
  std::size_t incomplete = 0;
  ASSERT_EQ(ParseContactsCsv(in, "c.csv", points, &incomplete), "");
  EXPECT_EQ(points.size(), 1u);
  EXPECT_EQ(incomplete, 1u);
  // A cut line in the middle is an error, as before: only the last can be cut by a crash.
  std::istringstream middle(std::string(kContactsHeader) + cut + "\n" + whole);
  EXPECT_NE(ParseContactsCsv(middle, "c.csv", points, &incomplete), "");
}

}  // namespace
}  // namespace tactus::host
