// Files written off the caller's thread: Append copies the bytes into the file's buffer and
// returns (it never waits for the disk); a writer thread takes the buffers every period and
// writes them, fflush()es and fdatasync()s each file. A host loop that must answer in time
// (the loopback rig's link, with tactus-fw's 50 ms watchdog) appends its records here: an
// fdatasync, or a write() the kernel holds back while other processes fill the page cache,
// can take hundreds of milliseconds on a busy disk (issue 25: `dd ... conv=fsync` beside a
// loopback run tripped `link_timeout` in 6 runs of 6 while the journal synced in the loop).
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

namespace tactus::host {

class BackgroundWriter {
 public:
  // fdatasync(fd), or a test's stand-in for it.
  using SyncFn = int (*)(int fd);

  // Every `period` the thread writes what was appended; a period of 0: only Flush writes.
  explicit BackgroundWriter(std::chrono::milliseconds period);
  BackgroundWriter(const BackgroundWriter&) = delete;
  BackgroundWriter& operator=(const BackgroundWriter&) = delete;
  ~BackgroundWriter();  // Stop()

  // Takes `file` (open for writing, positioned where the bytes go); the writer writes to it
  // until Release. Returns its index.
  int Adopt(std::FILE* file);
  // The file back to the caller, everything appended to it written and synced first.
  std::FILE* Release(int file);
  // Queues `bytes` for `file`; never blocks on the disk (a short lock on the buffers).
  void Append(int file, std::string_view bytes);
  // Writes and syncs everything appended so far before it returns.
  void Flush();
  // A last Flush, then the thread ends. The files stay open (their owners close them).
  void Stop();
  // Rounds of writing and syncing done (the thread's and Flush's).
  std::size_t rounds() const;
  // Tests: the sync call, to make it slow or block (set before the first Append).
  void UseSyncForTest(SyncFn sync) { sync_.store(sync); }

 private:
  void Run();
  // Takes the buffers and writes them (under io_mutex_, so rounds keep the bytes' order).
  void WriteRound();
  void WriteRoundLocked();  // io_mutex_ held

  std::chrono::milliseconds period_;
  std::atomic<SyncFn> sync_;
  mutable std::mutex mutex_;  // files_, pending_, stop_, rounds_
  std::mutex io_mutex_;       // one round at a time
  std::condition_variable wake_;
  std::vector<std::FILE*> files_;
  std::vector<std::string> pending_;
  bool stop_ = false;
  std::size_t rounds_ = 0;
  std::thread thread_;
};

}  // namespace tactus::host
