// The run folder written while the run goes on, so that a crash (SIGKILL, power loss) loses
// at most the last `flush_period` of records (issue 10: at most 100 ms). At the start it
// writes summary.json (marked "partial", with the object and its place, so `tactus
// replay` can rebuild a model from a cut run) and the header lines of contacts.csv, log.csv
// and events.csv; then it appends each new row as the run produces it, and writes the
// buffered rows to the files and fdatasync()s them at least every flush period. Every row
// ends with a newline, so a reader knows a last line without one for a record cut by the
// crash (host/run_reader.h skips it and says so). The folder written at the end
// (host/run_folder.h) replaces these files whole.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

#include "host/explore_run.h"
#include "host/run_folder.h"
#include "host/run_mcap.h"

namespace tactus::host {

class RunJournal {
 public:
  explicit RunJournal(std::chrono::milliseconds flush_period = std::chrono::milliseconds(50))
      : flush_period_(flush_period) {}
  RunJournal(const RunJournal&) = delete;
  RunJournal& operator=(const RunJournal&) = delete;
  ~RunJournal();

  // Creates `dir` and the files. "" or the problem.
  std::string Open(const std::string& dir, const RunInfo& info);
  // Appends what `result` gained since the last call; flushes once the period has passed.
  void Update(const ExploreResult& result);
  // Writes and syncs everything appended so far.
  void Flush();
  // Feeds `mcap` (opened by the caller, which finishes it) on each update and syncs it on
  // each flush; nullptr for none.
  void AttachMcap(RunMcap* mcap) { mcap_ = mcap; }
  bool is_open() const { return contacts_ != nullptr; }
  std::size_t flushes() const { return flushes_; }

 private:
  void Close();

  std::chrono::milliseconds flush_period_;
  std::chrono::steady_clock::time_point last_flush_;
  std::FILE* contacts_ = nullptr;
  std::FILE* log_ = nullptr;
  std::FILE* events_ = nullptr;
  RunMcap* mcap_ = nullptr;
  std::size_t contacts_written_ = 0, log_written_ = 0, events_written_ = 0;
  std::size_t flushes_ = 0;
};

}  // namespace tactus::host
