// The output folder of `tactus explore` (docs/host.md lists every file and column).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "host/explore_run.h"

namespace tactus::host {

struct RunInfo {
  std::string object;  // name or file
  std::uint64_t seed = 1;
  double at_x_mm = 450.0, at_y_mm = 0.0, yaw_deg = 0.0;  // the object's place on the table
  bool partial = false;  // summary.json of a run still going, or cut (host/run_journal.h)
};

// The object's pose in the world: standing on the table at (x, y), turned by yaw.
Iso3 WorldFromObject(const RunInfo& info);

// The rows of contacts.csv, log.csv and events.csv (each ends with a newline), their header
// lines, and summary.json; shared by the folder written at the end and the journal written
// during the run (host/run_journal.h).
inline constexpr const char* kContactsHeader =
    "timestamp_s,x_mm,y_mm,z_mm,nx,ny,nz,normal_force_N,deformation_mm,stiffness_N_per_m,plane,"
    "point_sigma_mm,status,surface_error_mm,shaft_touching\n";
inline constexpr const char* kLogHeader =
    "timestamp_s,x_mm,y_mm,z_mm,Fx_N,Fy_N,Fz_N,Tx_Nm,Ty_Nm,Tz_Nm\n";
inline constexpr const char* kEventsHeader = "timestamp_s,state,reason,trip,x_mm,y_mm,z_mm\n";
std::string ContactLine(const RecordedContact& c);
std::string LogLine(const LogRow& row);
std::string EventLine(const Event& e);
std::string SummaryJson(const RunInfo& info, const ExploreResult& r);

// Writes every file of the run into `dir` (created if missing). Each file is written
// beside its final name and renamed into place once all are written, so a failed run leaves
// nothing half-written. Returns "" or the problem.
// `extra`: more files (the model's) written and renamed with the rest.
std::string WriteRunFolder(const std::string& dir, const RunInfo& info, const ExploreResult& r,
                           const std::vector<std::pair<std::string, std::string>>& extra = {});

// Writes `files` into `dir` (created if missing), all or none: each beside its name, then
// renamed into place. "" or the problem.
std::string WriteFilesAtomically(const std::string& dir,
                                 const std::vector<std::pair<std::string, std::string>>& files);

}  // namespace tactus::host
