// The run folder written while the run goes on, so that a crash (SIGKILL, power loss) loses
// at most the last `flush_period` of records (issue 10: at most 100 ms). At the start it
// writes summary.json (marked "partial", with the object and its place, so `tactus
// replay` can rebuild a model from a cut run) and the header lines of contacts.csv, log.csv
// and events.csv; then it appends each new row as the run produces it, and a writer thread
// (host/background_writer.h) writes the rows to the files and fdatasync()s them every flush
// period: Update never waits for the disk (the loopback rig's link loop calls it). Every row
// ends with a newline, so a reader knows a last line without one for a record cut by the
// crash (host/run_reader.h skips it and says so). The folder written at the end
// (host/run_folder.h) replaces these files whole.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

#include "host/background_writer.h"
#include "host/explore_run.h"
#include "host/run_folder.h"
#include "host/run_mcap.h"

namespace tactus::host {

class RunJournal {
 public:
  // A flush period of 0: every Update writes and syncs before it returns (tests).
  explicit RunJournal(std::chrono::milliseconds flush_period = std::chrono::milliseconds(50))
      : flush_period_(flush_period), writer_(flush_period) {}
  RunJournal(const RunJournal&) = delete;
  RunJournal& operator=(const RunJournal&) = delete;
  ~RunJournal();

  // Creates `dir` and the files. "" or the problem.
  std::string Open(const std::string& dir, const RunInfo& info);
  // Queues what `result` gained since the last call for the writer thread.
  void Update(const ExploreResult& result);
  // Writes and syncs everything appended so far before it returns.
  void Flush();
  // Feeds `mcap` (opened by the caller, which finishes it) on each update, its file written
  // and synced by the same thread; nullptr for none (the last one's file handed back). The
  // journal must outlive `mcap`.
  void AttachMcap(RunMcap* mcap);
  bool is_open() const { return contacts_ != nullptr; }
  // Rounds of writing and syncing so far.
  std::size_t flushes() const { return writer_.rounds(); }
  // Tests: the writer's sync call.
  void UseSyncForTest(BackgroundWriter::SyncFn sync) { writer_.UseSyncForTest(sync); }

 private:
  void Close();

  std::chrono::milliseconds flush_period_;
  BackgroundWriter writer_;
  std::FILE* contacts_ = nullptr;
  std::FILE* log_ = nullptr;
  std::FILE* events_ = nullptr;
  int contacts_file_ = -1, log_file_ = -1, events_file_ = -1;  // in writer_
  RunMcap* mcap_ = nullptr;
  std::size_t contacts_written_ = 0, log_written_ = 0, events_written_ = 0;
};

}  // namespace tactus::host
