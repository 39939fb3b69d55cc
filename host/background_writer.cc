#include "host/background_writer.h"

#include <unistd.h>

namespace tactus::host {

BackgroundWriter::BackgroundWriter(std::chrono::milliseconds period)
    : period_(period), sync_(::fdatasync), thread_([this] { Run(); }) {}

BackgroundWriter::~BackgroundWriter() { Stop(); }

int BackgroundWriter::Adopt(std::FILE* file) {
  const std::lock_guard<std::mutex> lock(mutex_);
  files_.push_back(file);
  pending_.emplace_back();
  return static_cast<int>(files_.size()) - 1;
}

std::FILE* BackgroundWriter::Release(int file) {
  const std::lock_guard<std::mutex> io(io_mutex_);
  WriteRoundLocked();
  const std::lock_guard<std::mutex> lock(mutex_);
  if (file < 0 || static_cast<std::size_t>(file) >= files_.size()) return nullptr;
  std::FILE* f = files_[static_cast<std::size_t>(file)];
  files_[static_cast<std::size_t>(file)] = nullptr;
  return f;
}

void BackgroundWriter::Append(int file, std::string_view bytes) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (file < 0 || static_cast<std::size_t>(file) >= pending_.size()) return;
  pending_[static_cast<std::size_t>(file)].append(bytes);
}

void BackgroundWriter::Flush() { WriteRound(); }

void BackgroundWriter::Stop() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (stop_) return;
    stop_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
  WriteRound();
}

std::size_t BackgroundWriter::rounds() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return rounds_;
}

void BackgroundWriter::Run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_) {
    if (period_.count() <= 0) {  // no period: only Flush writes
      wake_.wait(lock, [this] { return stop_; });
      break;
    }
    wake_.wait_for(lock, period_, [this] { return stop_; });
    if (stop_) break;
    lock.unlock();
    WriteRound();
    lock.lock();
  }
}

void BackgroundWriter::WriteRound() {
  const std::lock_guard<std::mutex> io(io_mutex_);
  WriteRoundLocked();
}

void BackgroundWriter::WriteRoundLocked() {
  std::vector<std::string> taken;
  std::vector<std::FILE*> files;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    taken.resize(pending_.size());
    for (std::size_t i = 0; i < pending_.size(); ++i) taken[i].swap(pending_[i]);
    files = files_;
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (files[i] == nullptr) continue;
    if (!taken[i].empty()) std::fwrite(taken[i].data(), 1, taken[i].size(), files[i]);
    std::fflush(files[i]);
    sync_.load()(::fileno(files[i]));
  }
  const std::lock_guard<std::mutex> lock(mutex_);
  ++rounds_;
}

}  // namespace tactus::host
