// The run journal (host/run_journal.h): the folder on disk while the run goes, the same
// rows the final folder has, and a record cut by a crash skipped (and said) on reading.
#include "host/run_journal.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <mutex>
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

// A sync the disk holds up (blocked here until the test lets it go) holds up the writer
// thread only: Update goes on taking rows, and what it took is in the files once the sync
// returns and the journal flushes.
std::mutex g_gate_mutex;
std::condition_variable g_gate;
bool g_gate_open = false;
int g_syncs_waiting = 0;

int BlockedSync(int) {
  std::unique_lock<std::mutex> lock(g_gate_mutex);
  ++g_syncs_waiting;
  g_gate.notify_all();
  g_gate.wait(lock, [] { return g_gate_open; });
  return 0;
}

TEST(RunJournal, ASyncTheDiskHoldsUpNeverHoldsUpTheUpdates) {
  const std::string dir = (std::filesystem::temp_directory_path() /
                           ("tactus-journal-blocked-" + std::to_string(getpid())))
                              .string();
  std::filesystem::remove_all(dir);
  g_gate_open = false;
  g_syncs_waiting = 0;
  std::string expected = kContactsHeader;
  {
    RunJournal journal(std::chrono::milliseconds(1));
    ASSERT_EQ(journal.Open(dir, RunInfo{"cylinder", 7, 450.0, 10.0, 0.0}), "");
    journal.UseSyncForTest(BlockedSync);
    ExploreResult r;
    r.contacts.push_back(Contact(1.0, 0.47));
    journal.Update(r);
    {
      // The writer thread is inside the sync now, and stays there.
      std::unique_lock<std::mutex> lock(g_gate_mutex);
      g_gate.wait(lock, [] { return g_syncs_waiting > 0; });
    }
    const std::size_t rounds = journal.flushes();
    // Thousands of rows while it waits (with the sync in the updates, the first would hang).
    for (int i = 0; i < 5000; ++i) {
      r.contacts.push_back(Contact(1.0 + 1e-3 * i, 0.47));
      r.log.push_back({0.5 + 1e-3 * i, Vec3(0.4, 0.0, 0.2), Wrench()});
      journal.Update(r);
    }
    EXPECT_EQ(journal.flushes(), rounds);  // no round has finished: one is still syncing
    {
      const std::lock_guard<std::mutex> lock(g_gate_mutex);
      g_gate_open = true;
    }
    g_gate.notify_all();
    journal.Flush();
    EXPECT_GT(journal.flushes(), rounds);
    for (const RecordedContact& c : r.contacts) expected += ContactLine(c);
  }
  EXPECT_EQ(Slurp(dir + "/contacts.csv"), expected);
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
