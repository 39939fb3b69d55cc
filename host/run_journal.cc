#include "host/run_journal.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace tactus::host {
namespace {

std::FILE* Create(const std::string& path, const char* header, std::string& problem) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) {
    problem = "cannot write '" + path + "': " + std::strerror(errno);
    return nullptr;
  }
  std::fputs(header, f);
  return f;
}

void Sync(std::FILE* f) {
  if (f == nullptr) return;
  std::fflush(f);
  ::fdatasync(::fileno(f));
}

}  // namespace

RunJournal::~RunJournal() { Close(); }

void RunJournal::Close() {
  // (Not AttachMcap(nullptr): the mcap may be gone; its file hands itself back on closing.)
  mcap_ = nullptr;
  for (int* index : {&contacts_file_, &log_file_, &events_file_}) {
    if (*index >= 0) static_cast<void>(writer_.Release(*index));
    *index = -1;
  }
  for (std::FILE** f : {&contacts_, &log_, &events_}) {
    if (*f != nullptr) std::fclose(*f);
    *f = nullptr;
  }
}

void RunJournal::AttachMcap(RunMcap* mcap) {
  if (mcap_ != nullptr) mcap_->RouteTo(nullptr);
  mcap_ = mcap;
  if (mcap_ != nullptr) mcap_->RouteTo(&writer_);
}

std::string RunJournal::Open(const std::string& dir, const RunInfo& info) {
  Close();
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return "cannot create '" + dir + "': " + ec.message();
  // summary.json first: what the run is of, marked partial (replaced at the end).
  std::string summary = SummaryJson(info, ExploreResult{});
  summary.insert(summary.find('{') + 1, "\n  \"partial\": true,");
  {
    std::ofstream out(dir + "/summary.json", std::ios::binary);
    if (!(out << summary) || !out.flush()) return "cannot write '" + dir + "/summary.json'";
  }
  std::string problem;
  contacts_ = Create(dir + "/contacts.csv", kContactsHeader, problem);
  if (contacts_ != nullptr) log_ = Create(dir + "/log.csv", kLogHeader, problem);
  if (log_ != nullptr) events_ = Create(dir + "/events.csv", kEventsHeader, problem);
  if (events_ == nullptr) {
    Close();
    return problem;
  }
  contacts_written_ = log_written_ = events_written_ = 0;
  for (std::FILE* f : {contacts_, log_, events_}) Sync(f);  // the headers, before the run
  contacts_file_ = writer_.Adopt(contacts_);
  log_file_ = writer_.Adopt(log_);
  events_file_ = writer_.Adopt(events_);
  return "";
}

void RunJournal::Update(const ExploreResult& r) {
  if (!is_open()) return;
  for (; contacts_written_ < r.contacts.size(); ++contacts_written_)
    writer_.Append(contacts_file_, ContactLine(r.contacts[contacts_written_]));
  for (; log_written_ < r.log.size(); ++log_written_)
    writer_.Append(log_file_, LogLine(r.log[log_written_]));
  for (; events_written_ < r.events.size(); ++events_written_)
    writer_.Append(events_file_, EventLine(r.events[events_written_]));
  if (mcap_ != nullptr) mcap_->Update(r);
  if (flush_period_.count() <= 0) Flush();
}

void RunJournal::Flush() {
  if (is_open()) writer_.Flush();
}

}  // namespace tactus::host
