// tactus teleop: the paper's manual exploration with the (simulated) Phantom Omni.
#include <CLI/CLI.hpp>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "hal/harness/rig_loop.h"
#include "host/cli_args.h"
#include "host/commands.h"
#include "host/live_option.h"
#include "host/run_folder.h"
#include "host/run_mcap.h"
#include "host/teleop.h"

namespace tactus::host {

const char* const kTeleopHelp =
    "Drives the fingertip from a Phantom Omni on the simulated rig (the bottle at 450, 0 mm): "
    "while the grey button (the clutch) is held the tip follows the stylus, scaled, the "
    "Omni's +x as the robot's -y, +y as +z, +z as -x, and the tool turns as the stylus turns "
    "(up to 60 degrees; --upright keeps it pointing down); the contact force comes back to the "
    "stylus, scaled, clipped to 3.3 N, and off as soon as the stream is stale. The motion "
    "runs through the core's Controller: its force guard, hard limit, watchdogs and latched "
    "stop. Contacts are recorded as in exploration. Writes contacts.csv, feedback.csv, "
    "summary.json and run.mcap (as the run goes; --live serves it live). Exit: 0 done, 1 stopped "
    "by the supervisor, 2 bad usage or input (one line "
    "naming the file and line).";

namespace {

int Fail(const std::string& message) { return cli::Fail("teleop", message); }

std::string ReadStylus(const std::string& path, std::vector<hal::StylusSample>& out) {
  std::ifstream in(path);
  if (!in) return "cannot open '" + path + "'";
  std::string line;
  long n = 0;
  double last_t = -1.0;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#' || (n == 1 && line.rfind("timestamp_s", 0) == 0)) continue;
    std::stringstream ss(line);
    std::string f;
    double v[10];
    int k = 0;
    const std::string want =
        ": want 6 numbers (timestamp_s, x_mm, y_mm, z_mm, grey, white) or 10 (and the stylus's "
        "orientation as a quaternion qw, qx, qy, qz)";
    std::string where = path + ":" + std::to_string(n);
    while (std::getline(ss, f, ',')) {
      if (k >= 10 || !cli::ParseDouble(f, v[k])) return where.append(want);
      ++k;
    }
    if (k != 6 && k != 10) return where.append(want);
    if (!(v[0] > last_t) || v[0] > 1e6)
      return path + ":" + std::to_string(n) + ": times must increase";
    if (std::abs(v[1]) > 1000 || std::abs(v[2]) > 1000 || std::abs(v[3]) > 1000)
      return path + ":" + std::to_string(n) + ": the stylus is beyond a metre";
    last_t = v[0];
    hal::StylusSample s;
    s.timestamp_ns = static_cast<std::uint64_t>(std::llround(v[0] * 1e9));
    s.position = Vec3(v[1], v[2], v[3]) * 1e-3;
    s.grey = v[4] != 0.0;
    s.white = v[5] != 0.0;
    if (k == 10) {
      const Quat q(v[6], v[7], v[8], v[9]);
      // A unit quaternion to the file's rounding: anything else is not an orientation.
      if (std::abs(q.norm() - 1.0) > 1e-3)
        return path + ":" + std::to_string(n) +
               ": the orientation is not a unit quaternion (norm " + std::to_string(q.norm()) + ")";
      s.orientation = q.normalized();
    }
    out.push_back(s);
  }
  if (out.empty()) return path + ": no stylus samples";
  return "";
}

}  // namespace

int TeleopCommand(int argc, char** argv, const HostConfig& config) {
  TeleopOptions o;
  o.settings = config.settings;
  o.seed = config.explore.seed;
  o.scale = config.teleop.scale;
  o.force_scale = config.teleop.force_scale;
  o.max_feedback_n = config.teleop.max_feedback_n;
  // The core's teleop skill's (teleop_skill.stale_ms, teleop_skill.max_speed_mm_s: the same
  // keys tactus-fw takes).
  o.stale_s = config.settings.controller.teleop.stale_s;
  o.max_tip_speed = config.settings.controller.teleop.max_speed;
  o.max_contact_force_n = config.teleop.max_contact_force_n;
  std::string out_dir = config.teleop.out, stylus_file, write_stylus;
  bool upright = false;
  double stale_ms = o.stale_s * 1e3;
  CLI::App app{kTeleopHelp, "tactus teleop"};
  app.add_option("--stylus", stylus_file,
                 "the stylus as CSV: timestamp_s, x_mm, y_mm, z_mm (device frame), grey, white "
                 "(0/1)[, qw, qx, qy, qz (its orientation, device frame)], times increasing "
                 "(default: the built-in demonstration: three touches round the bottle, a 0.3 s "
                 "gap)");
  app.add_flag("--upright", upright,
               "keep the tool pointing down (by default it turns as the stylus turns while the "
               "clutch is held, up to 60 degrees)");
  app.add_option("--write-stylus", write_stylus, "writes the demonstration's stylus CSV and exits");
  app.add_option("--out", out_dir, "the output folder")->capture_default_str();
  app.add_option("--scale", o.scale, "tip metres per stylus metre")
      ->capture_default_str()
      ->check(CLI::Range(1e-3, 100.0));
  app.add_option("--force-scale", o.force_scale, "stylus newtons per contact newton")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 100.0));
  app.add_option("--stale-ms", stale_ms, "no stylus sample for this long: feedback off, tip holds")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 10000.0));
  app.add_flag("--realtime", o.realtime,
               "paced to the wall clock, as with a real Omni (otherwise as fast as it computes)");
  LiveOption live_option;
  AddLiveOptions(app, live_option);
  if (const int rc = cli::Parse(app, argc, argv, "teleop"); rc >= 0) return rc;
  o.stale_s = stale_ms * 1e-3;
  o.follow_orientation = !upright;
  std::vector<hal::StylusSample> stylus;
  if (stylus_file.empty()) {
    stylus = DemoStylusScript(o);
  } else {
    const std::string problem = ReadStylus(stylus_file, stylus);
    if (!problem.empty()) return Fail(problem);
  }
  if (!write_stylus.empty()) {
    std::ostringstream csv;
    csv.precision(9);
    csv << "timestamp_s,x_mm,y_mm,z_mm,grey,white,qw,qx,qy,qz\n";
    for (const hal::StylusSample& s : stylus) {
      csv << static_cast<double>(s.timestamp_ns) * 1e-9 << ',' << s.position.x() * 1e3 << ','
          << s.position.y() * 1e3 << ',' << s.position.z() * 1e3 << ',' << (s.grey ? 1 : 0) << ','
          << (s.white ? 1 : 0) << ',' << s.orientation.w() << ',' << s.orientation.x() << ','
          << s.orientation.y() << ',' << s.orientation.z() << '\n';
    }
    std::ofstream f(write_stylus);
    if (!(f << csv.str())) return Fail("cannot write '" + write_stylus + "'");
    return 0;
  }
  // run.mcap as the run goes (host/run_mcap.h) and, with --live, the live view.
  LiveView live;
  const std::string live_problem = StartLive(live_option, "teleop", live);
  if (!live_problem.empty()) return Fail(live_problem);
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) return Fail("cannot create '" + out_dir + "': " + ec.message());
  RunMcap mcap;
  if (live_option.enabled()) mcap.AttachLive(&live);
  const std::string opened =
      mcap.Open(out_dir + "/run.mcap", {Mat3::Identity(), o.settings.robot.tool.tip_centre});
  if (!opened.empty()) return Fail(opened);
  o.mcap = &mcap;
  WaitForViewer(live_option, "teleop", live);
  TeleopResult r;
  const std::string problem = RunTeleop(o, stylus, r);
  if (!problem.empty()) return Fail(problem);
  const std::string mcap_written = mcap.Finish(r.record, {});
  if (!mcap_written.empty()) return Fail(mcap_written);
  StopLive(live_option, "teleop", live);
  std::ostringstream contacts, feedback, summary;
  contacts.precision(9);
  feedback.precision(6);
  contacts << "timestamp_s,x_mm,y_mm,z_mm,nx,ny,nz,normal_force_N,surface_error_mm\n";
  double sum2 = 0.0, worst = 0.0;
  for (const TeleopContact& c : r.contacts) {
    const Vec3 p = c.point * 1e3;
    contacts << c.t_s << ',' << p.x() << ',' << p.y() << ',' << p.z() << ',' << c.normal.x() << ','
             << c.normal.y() << ',' << c.normal.z() << ',' << c.normal_force << ','
             << c.surface_error * 1e3 << '\n';
    sum2 += c.surface_error * c.surface_error;
    worst = std::max(worst, c.surface_error);
  }
  feedback << "timestamp_s,fx_N,fy_N,fz_N,rendered_x_N,rendered_y_N,rendered_z_N,stale,clutch\n";
  for (const FeedbackRow& f : r.feedback) {
    feedback << f.t_s << ',' << f.commanded.x() << ',' << f.commanded.y() << ',' << f.commanded.z()
             << ',' << f.rendered.x() << ',' << f.rendered.y() << ',' << f.rendered.z() << ','
             << (f.stale ? 1 : 0) << ',' << (f.clutch ? 1 : 0) << '\n';
  }
  const double rms = r.contacts.empty() ? 0.0 : std::sqrt(sum2 / double(r.contacts.size()));
  summary << "{\n  \"contacts\": " << r.contacts.size()
          << ",\n  \"robot_time_s\": " << r.robot_time_s
          << ",\n  \"max_contact_force_n\": " << r.max_contact_force
          << ",\n  \"max_feedback_n\": " << r.max_feedback
          << ",\n  \"stale_steps\": " << r.stale_steps
          << ",\n  \"stale_max_rendered_n\": " << r.stale_max_rendered
          << ",\n  \"guard_limited_cycles\": " << r.held_steps << ",\n  \"trip\": \""
          << safety::TripName(r.trip) << "\""
          << ",\n  \"surface_error_rms_mm\": " << rms * 1e3
          << ",\n  \"surface_error_max_mm\": " << worst * 1e3
          << ",\n  \"max_tilt_deg\": " << r.max_tilt_rad * 180.0 / 3.14159265358979323846
          << "\n}\n";
  const std::string written = WriteFilesAtomically(out_dir, {{"contacts.csv", contacts.str()},
                                                             {"feedback.csv", feedback.str()},
                                                             {"summary.json", summary.str()}});
  if (!written.empty()) return Fail(written);
  std::cerr << "tactus teleop: " << r.contacts.size() << " contacts, max contact force "
            << r.max_contact_force << " N, max feedback " << r.max_feedback << " N, "
            << r.stale_steps << " stale steps (feedback then at most " << r.stale_max_rendered
            << " N), trip " << safety::TripName(r.trip) << ", surface error RMS " << rms * 1e3
            << " mm; written to " << out_dir << "/\n";
  return r.trip == safety::Trip::kNone ? 0 : 1;
}

}  // namespace tactus::host
