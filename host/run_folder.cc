#include "host/run_folder.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace tactus::host {
namespace {

std::string Contacts(const ExploreResult& r) {
  std::string o = kContactsHeader;
  for (const RecordedContact& c : r.contacts) o += ContactLine(c);
  return o;
}

// The contacts withdrawn as possibly the shaft's (host/shadow_filter.h), as contacts.csv.
std::string Withdrawn(const ExploreResult& r) {
  std::string o = kContactsHeader;
  for (const RecordedContact& c : r.withdrawn) o += ContactLine(c);
  return o;
}

std::string Ply(const ExploreResult& r) {
  std::ostringstream o;
  o.precision(9);
  o << "ply\nformat ascii 1.0\ncomment tactus contacts, millimetres, world frame, outward normals\n"
    << "element vertex " << r.contacts.size()
    << "\nproperty float x\nproperty float y\nproperty float z\n"
       "property float nx\nproperty float ny\nproperty float nz\nend_header\n";
  for (const RecordedContact& c : r.contacts) {
    const Vec3 p = c.contact.point * 1e3;
    const Vec3& n = c.contact.normal;
    o << p.x() << ' ' << p.y() << ' ' << p.z() << ' ' << n.x() << ' ' << n.y() << ' ' << n.z()
      << '\n';
  }
  return o.str();
}

std::string Log(const ExploreResult& r) {
  std::string o = kLogHeader;
  for (const LogRow& row : r.log) o += LogLine(row);
  return o;
}

std::string Events(const ExploreResult& r) {
  std::string o = kEventsHeader;
  for (const Event& e : r.events) o += EventLine(e);
  return o;
}

std::string Planes(const ExploreResult& r) {
  std::ostringstream o;
  o.precision(9);
  o << "z_mm,centroid_x_mm,centroid_y_mm,radius_mm,contacts\n";
  for (const explore::PlaneSummary& p : r.plane_summaries) {
    o << p.z * 1e3 << ',' << p.centroid.x() * 1e3 << ',' << p.centroid.y() * 1e3 << ','
      << p.radius * 1e3 << ',' << p.contacts << '\n';
  }
  return o.str();
}

std::string Escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

// contacts.csv's plane: its index, `top` (the top probe's) or `host` (the host's mission's).
std::string PlaneName(std::uint16_t plane) {
  if (plane == explore::Explorer::kTopPlane) return "top";
  if (plane == explore::HostMission::kHostPlane) return "host";
  return std::to_string(plane);
}

}  // namespace

std::string ContactLine(const RecordedContact& c) {
  std::ostringstream o;
  o.precision(9);
  const Vec3 p = c.contact.point * 1e3;
  const Vec3& n = c.contact.normal;
  o << c.t_s << ',' << p.x() << ',' << p.y() << ',' << p.z() << ',' << n.x() << ',' << n.y() << ','
    << n.z() << ',' << c.contact.normal_force << ',' << c.contact.deformation * 1e3 << ','
    << c.contact.stiffness << ',' << PlaneName(c.contact.plane) << ',' << c.point_sigma_m * 1e3
    << ',' << StatusName(c.status) << ',' << c.surface_error_m * 1e3 << ','
    << (c.shaft_touching ? 1 : 0) << '\n';
  return o.str();
}

std::string LogLine(const LogRow& row) {
  std::ostringstream o;
  o.precision(10);
  const Vec3 p = row.sensor_origin * 1e3;
  o << row.t_s << ',' << p.x() << ',' << p.y() << ',' << p.z() << ',' << row.wrench.force.x() << ','
    << row.wrench.force.y() << ',' << row.wrench.force.z() << ',' << row.wrench.torque.x() << ','
    << row.wrench.torque.y() << ',' << row.wrench.torque.z() << '\n';
  return o.str();
}

std::string EventLine(const Event& e) {
  std::ostringstream o;
  o.precision(9);
  o << e.t_s << ',' << explore::StateName(e.state) << ',' << EventReasonName(e) << ','
    << safety::TripName(e.trip) << ',' << e.tip.x() * 1e3 << ',' << e.tip.y() * 1e3 << ','
    << e.tip.z() * 1e3 << '\n';
  return o.str();
}

// Where the exploration met a surface it could not take points on from here, and why: each
// back-off that began for a shaft contact or an undercut (events.csv has the same rows).
std::string UnreachableJson(const ExploreResult& r) {
  std::ostringstream o;
  o.precision(6);
  o << "[";
  bool first = true;
  for (const Event& e : r.events) {
    if (e.reason != explore::Reason::kShaftContact && e.reason != explore::Reason::kUndercut)
      continue;
    o << (first ? "" : ",") << "\n    {\"t_s\": " << e.t_s << ", \"why\": \""
      << explore::ReasonName(e.reason) << "\", \"tip_mm\": [" << e.tip.x() * 1e3 << ", "
      << e.tip.y() * 1e3 << ", " << e.tip.z() * 1e3 << "]}";
    first = false;
  }
  o << (first ? "]" : "\n  ]");
  return o.str();
}

// How much of the surface model the contacts know, and where they do not (null before it
// is measured, or for a run with no surface).
std::string CoverageJson(const ExploreResult& r) {
  if (!r.has_coverage) return "null";
  const ExploreResult::Coverage& c = r.coverage;
  std::ostringstream o;
  o.precision(6);
  o << "{\"coverage_pct\": " << c.known_pct << ", \"surface_cm2\": " << c.area_cm2
    << ", \"unknown_cm2\": " << c.unknown_cm2;
  if (c.unknown_cm2 > 0.0) {
    o << ", \"unknown_centroid_mm\": [" << c.unknown_centroid.x() * 1e3 << ", "
      << c.unknown_centroid.y() * 1e3 << ", " << c.unknown_centroid.z() * 1e3
      << "], \"unknown_z_mm\": [" << c.unknown_z_min * 1e3 << ", " << c.unknown_z_max * 1e3 << "]";
  }
  o << ", \"unreachable_cm2\": " << c.unreachable_cm2
    << ", \"unreachable_below_z_mm\": " << c.reach_z * 1e3
    << ", \"lowest_contact_z_mm\": " << c.lowest_contact_z * 1e3 << "}";
  return o.str();
}

// A skills run's (tactus explore --skills): how each skill ended, in the script's order.
std::string Skills(const ExploreResult& r) {
  std::ostringstream o;
  o.precision(9);
  o << "skill,line,kind,outcome,t_s,tip_x_mm,tip_y_mm,tip_z_mm\n";
  for (const SkillEnd& e : r.skill_ends) {
    o << e.index << ',' << e.line << ',' << (e.kind == explore::SkillKind::kMove ? "move" : "touch")
      << ',' << explore::SkillOutcomeName(e.outcome) << ',' << e.t_s << ',' << e.tip.x() * 1e3
      << ',' << e.tip.y() * 1e3 << ',' << e.tip.z() * 1e3 << '\n';
  }
  return o.str();
}

std::string SummaryJson(const RunInfo& info, const ExploreResult& r) {
  std::ostringstream o;
  o.precision(6);
  o << "{\n"
    << "  \"object\": \"" << Escape(info.object) << "\",\n"
    << "  \"seed\": " << info.seed << ",\n"
    << "  \"at_mm\": [" << info.at_x_mm << ", " << info.at_y_mm << "],\n"
    << "  \"yaw_deg\": " << info.yaw_deg << ",\n"
    << "  \"contacts\": " << r.contacts.size() << ",\n"
    << "  \"planes\": " << r.planes << ",\n"
    << "  \"planes_given_up\": " << r.planes_given_up << ",\n"
    << "  \"top_contacts\": " << r.top_contacts << ",\n"
    << "  \"robot_time_s\": " << r.robot_time_s << ",\n"
    << "  \"wall_time_s\": " << r.wall_time_s << ",\n"
    << "  \"realtime_factor\": " << (r.wall_time_s > 0.0 ? r.robot_time_s / r.wall_time_s : 0.0)
    << ",\n"
    << "  \"max_force_n\": " << r.max_force_n << ",\n"
    << "  \"max_force_shaft_n\": " << r.max_force_shaft_n << ",\n"
    << "  \"supervisor_trips\": " << r.supervisor_trips << ",\n"
    << "  \"trip\": \"" << safety::TripName(r.trip) << "\",\n"
    << "  \"arm_refusals\": " << r.arm_refusals << ",\n"
    << "  \"shaft_contacts_recorded\": " << r.shaft_contacts_recorded << ",\n"
    << "  \"contacts_withdrawn\": " << r.withdrawn.size() << ",\n"
    << "  \"contacts_dropped\": " << r.contacts_dropped << ",\n"
    << "  \"escapes\": " << r.escapes << ",\n"
    << "  \"ft_watchdog_reset\": " << (r.ft_watchdog_reset ? "true" : "false") << ",\n"
    << "  \"ft_invalid_config\": " << (r.ft_invalid_config ? "true" : "false") << ",\n"
    << "  \"unreachable_planes\": " << r.unreachable << ",\n"
    << "  \"unreachable\": " << UnreachableJson(r) << ",\n"
    << "  \"stiffness_n_per_m\": " << r.stiffness_n_per_m << ",\n"
    << "  \"stiffest_press_n_per_m\": " << r.stiffest_n_per_m << ",\n"
    << "  \"guard_limited_cycles\": " << r.guard_limited_cycles << ",\n"
    << "  \"surface_error_rms_mm\": " << r.SurfaceErrorRms() * 1e3 << ",\n"
    << "  \"surface_error_max_mm\": " << r.SurfaceErrorMax() * 1e3 << ",\n"
    << "  \"coverage\": " << CoverageJson(r) << ",\n"
    << "  \"skills_ended\": " << r.skill_ends.size() << ",\n"
    << "  \"skill_error\": \"" << Escape(r.skill_error) << "\",\n"
    << "  \"complete_within_reach\": " << (r.complete_within_reach ? "true" : "false") << ",\n"
    << "  \"complete\": " << (r.complete ? "true" : "false") << "\n"
    << "}\n";
  return o.str();
}

Iso3 WorldFromObject(const RunInfo& info) {
  return Iso3(Eigen::Translation3d(info.at_x_mm * 1e-3, info.at_y_mm * 1e-3, 0.0) *
              Eigen::AngleAxisd(info.yaw_deg * 3.14159265358979323846 / 180.0, Vec3::UnitZ()));
}

std::string WriteRunFolder(const std::string& dir, const RunInfo& info, const ExploreResult& r,
                           const std::vector<std::pair<std::string, std::string>>& extra) {
  std::vector<std::pair<std::string, std::string>> files = {{"contacts.csv", Contacts(r)},
                                                            {"contacts.ply", Ply(r)},
                                                            {"log.csv", Log(r)},
                                                            {"events.csv", Events(r)},
                                                            {"planes.csv", Planes(r)},
                                                            {"summary.json", SummaryJson(info, r)},
                                                            {"withdrawn.csv", Withdrawn(r)}};
  if (!r.skill_ends.empty() || !r.skill_error.empty()) files.push_back({"skills.csv", Skills(r)});
  files.insert(files.end(), extra.begin(), extra.end());
  return WriteFilesAtomically(dir, files);
}

std::string WriteFilesAtomically(const std::string& dir,
                                 const std::vector<std::pair<std::string, std::string>>& files) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return "cannot create '" + dir + "': " + ec.message();
  std::vector<fs::path> written;
  for (const auto& [name, text] : files) {
    const fs::path tmp = fs::path(dir) / (name + ".partial");
    std::ofstream out(tmp, std::ios::binary);
    if (!(out << text) || !(out.flush())) {
      for (const fs::path& p : written) fs::remove(p, ec);
      fs::remove(tmp, ec);
      return "cannot write '" + tmp.string() + "'";
    }
    written.push_back(tmp);
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    fs::rename(written[i], fs::path(dir) / files[i].first, ec);
    if (ec) return "cannot rename '" + written[i].string() + "': " + ec.message();
  }
  return "";
}

}  // namespace tactus::host
