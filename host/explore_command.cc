// tactus explore: the autonomous exploration on the simulated rig (docs/host.md).
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "hal/harness/exploration_scene.h"
#include "host/cli_args.h"
#include "host/commands.h"
#include "host/explore_run.h"
#include "host/live_option.h"
#include "host/loopback_rig.h"
#include "host/model_files.h"
#include "host/object_files.h"
#include "host/pil_rig.h"
#include "host/report/report.h"
#include "host/run_folder.h"
#include "host/run_journal.h"
#include "host/run_mcap.h"

namespace tactus::host {

const char* const kExploreHelp =
    "Touches an unknown object with the fingertip on the simulated rig (MELFA RV-7FL, Mini45 "
    "F/T sensor with noise, bias and drift, friction 0.3) and writes the run folder: "
    "contacts.csv and contacts.ply (points corrected to the undeformed surface, outward "
    "normals, mm), log.csv (the paper's record), events.csv (every state transition with its "
    "reason), planes.csv, summary.json, the model (model.stl/.obj/.ply/.glb, contours.csv, "
    "primitives.json, metrics.json), run.mcap (Foxglove) and report.html. Defaults come from "
    "the configuration's [explore] and [rig] (tactus config --dump). Exit: 0 complete, 1 "
    "finished but incomplete (or a supervisor trip), 2 bad usage or input.";

namespace {

int Fail(const std::string& message) { return cli::Fail("explore", message); }

std::string SelfPath() {
  char path[4096];
  const ssize_t n = readlink("/proc/self/exe", path, sizeof path - 1);
  if (n <= 0) return "tactus";
  path[n] = '\0';
  return path;
}

}  // namespace

int ExploreCommand(int argc, char** argv, const HostConfig& config) {
  std::string object = config.explore.object;
  std::string out_dir = config.explore.out;
  ExploreOptions options;
  options.seed = config.explore.seed;
  options.max_robot_time_s = config.explore.max_time_s;
  options.max_planes = static_cast<std::uint32_t>(config.explore.planes);
  bool quiet = false;
  std::string rig_kind = config.explore.rig;
  std::string image = config.explore.image;
  double at_x = config.explore.at_mm[0], at_y = config.explore.at_mm[1],
         at_yaw_deg = config.explore.yaw_deg;
  std::string at_text, planes_text;
  CLI::App app{kExploreHelp, "tactus explore"};
  app.add_option("--object", object,
                 "bottle, sphere, cylinder, rounded_box, cone, a revolved profile CSV (z_mm,r_mm "
                 "rows, base at z = 0) or a closed STL mesh (.stl, mm, base at z = 0)")
      ->capture_default_str();
  app.add_option("--out", out_dir, "the run folder")->capture_default_str();
  app.add_option("--seed", options.seed, "seeds every noise source: the same seed, the same run")
      ->capture_default_str();
  app.add_option("--at", at_text,
                 "X,Y[,YAW]: where the object stands on the table, mm, robot base frame, and "
                 "its turn about the vertical, degrees (default 450,0,0)");
  app.add_option("--max-time", options.max_robot_time_s, "gives up after this much robot time, s")
      ->capture_default_str();
  app.add_option("--planes", planes_text,
                 "stops once N planes (1 to 96) have closed: complete when they did");
  double lean_deg =
      config.settings.controller.explorer.undercut_lean * 180.0 / 3.14159265358979323846;
  app.add_option("--lean", lean_deg,
                 "DEG: a plane out of reach with the tool upright (an undercut, a shaft contact) "
                 "is tried again with the shaft leaning out from the object by DEG, 0 to 60 "
                 "(0: never)")
      ->capture_default_str();
  app.add_option("--rig", rig_kind,
                 "sim: the core runs in this process; qemu: on the Cortex-M7 in QEMU "
                 "(processor in the loop), each step over the emulated UART, about 1 s of wall "
                 "time per robot second; loopback: tactus-fw with the real drivers and `tactus "
                 "peer` (the simulated devices on UDP) as separate processes, in real time")
      ->capture_default_str();
  std::string fw_path, fault, link_kind = "udp";
  app.add_option(
         "--link", link_kind,
         "--rig loopback: the host link to tactus-fw, udp (on loopback) or unix (Unix-domain "
         "datagram sockets in a folder under /tmp)")
      ->capture_default_str();
  app.add_option("--fw", fw_path, "tactus-fw for --rig loopback (default: next to tactus)");
  app.add_option("--fault", fault,
                 "--rig loopback: KIND@S, a device fault from S seconds after the first arm "
                 "move: lose-mxt (the arm's replies lost), late-mxt (each a packet late), "
                 "lose-can (the F/T sensor's replies lost), ft-watchdog (the F/T board reports a "
                 "watchdog reset, status bit 0); lose-mxt@S-E: the arm's controller answers "
                 "again from E seconds");
  double operator_reset_s = -1.0;
  app.add_option("--operator-reset", operator_reset_s,
                 "--rig loopback: S, after a trip wait S seconds, then reset and start again, "
                 "once (an operator at the console)");
  app.add_option("--image", image, "the processor-in-the-loop image (the m7 preset builds it)")
      ->capture_default_str();
  app.add_flag("--realtime", options.realtime,
               "--rig sim: robot time paced to the wall clock, as on a real rig (run.mcap and "
               "the journal are then written as a real run writes them)");
  std::string skills_path;
  app.add_option("--skills", skills_path,
                 "FILE: the host's mission instead of the plane sweep: the script's skills "
                 "(move, touch; docs/host.md) one at a time, with --rig sim or loopback; "
                 "skills.csv says how each ended");
  LiveOption live_option;
  AddLiveOptions(app, live_option);
  app.add_flag("--quiet", quiet, "no progress line");
  if (const int rc = cli::Parse(app, argc, argv, "explore"); rc >= 0) return rc;
  if (!(live_option.wait_s >= 0.0 && live_option.wait_s <= 3600.0))
    return Fail("--live-wait wants seconds from 0 to 3600");
  if (options.realtime && rig_kind != "sim")
    return Fail("--realtime is for --rig sim (qemu and loopback run at their own pace)");
  if (!at_text.empty()) {
    std::vector<double> values;
    if (!cli::ParseDoubles(at_text, values) || (values.size() != 2 && values.size() != 3))
      return Fail("--at wants X,Y in millimetres, optionally ,YAW in degrees");
    at_x = values[0];
    at_y = values[1];
    at_yaw_deg = values.size() == 3 ? values[2] : 0.0;
  }
  if (!planes_text.empty()) {
    long n = 0;
    if (!cli::ParseLong(planes_text, 1, 96, n))
      return Fail("--planes wants an integer from 1 to 96, not '" + planes_text + "'");
    options.max_planes = static_cast<std::uint32_t>(n);
  }
  if (!(lean_deg >= 0.0 && lean_deg <= 60.0)) return Fail("--lean wants degrees from 0 to 60");
  if (!(options.max_robot_time_s > 0.0) || !std::isfinite(options.max_robot_time_s))
    return Fail("--max-time wants a positive number of seconds");
  if (rig_kind != "sim" && rig_kind != "qemu" && rig_kind != "loopback")
    return Fail("--rig wants sim, qemu or loopback");
  if (object.empty() || out_dir.empty() || image.empty())
    return Fail("--object, --out and --image want a value");

  std::vector<ScriptedSkill> scripted;
  if (!skills_path.empty()) {
    if (rig_kind == "qemu") return Fail("--skills runs with --rig sim or loopback");
    if (!planes_text.empty()) return Fail("--planes is for the plane sweep, not --skills");
    const std::string bad = ReadSkillScript(skills_path, scripted);
    if (!bad.empty()) return Fail(bad);
  }
  SkillScript script(scripted);
  if (!scripted.empty()) options.skills = &script;

  static ObjectStore objects;  // static: the mesh and profile are large
  const sim::Shape* shape = nullptr;
  const std::string unknown = ResolveObject(object, objects, shape);
  if (!unknown.empty()) return Fail(unknown);
  sim::Scene scene;
  const RunInfo info{object, options.seed, at_x, at_y, at_yaw_deg};
  options.world_from_object = WorldFromObject(info);
  scene.SetObject(shape, options.world_from_object);

  // The rig simulates the configuration's robot (its arm, tool, rates).
  sim::RigConfig rig = harness::RigConfigFor(config.settings.robot, options.seed);
  rig.material.kinetic_friction = config.rig.kinetic_friction;
  rig.material.static_friction = config.rig.static_friction;
  rig.material.stiffness_n_per_m = config.rig.stiffness_n_per_m;
  // The configuration's parameters, and the calibration when it is valid (the tool as
  // `tactus calibrate` found it).
  config::Settings settings = config.settings;
  settings.controller.explorer.undercut_lean = lean_deg * 3.14159265358979323846 / 180.0;
  ControllerConfig controller = harness::DefaultControllerConfig(rig, scene, settings);
  if (rig_kind != "sim") {  // before QEMU or the processes start (RunExplore checks the sim)
    const std::string refused = harness::CheckExplorationScene(rig, controller, scene);
    if (!refused.empty()) return Fail("the rig refuses the scene: " + refused);
  }
  ExploreResult result;
  const ProgressFn progress = [quiet](const std::string& line) {
    if (!quiet) std::cerr << "\rtactus explore: " << line << std::flush;
  };
  QemuPilBackend pil;
  ControllerBackend* backend = nullptr;
  if (rig_kind == "qemu") {
    // The image is configured for the default run (hal/harness/rig_loop.h): the object at
    // 450,0 mm, upright.
    if (at_x != 450.0 || at_y != 0.0 || at_yaw_deg != 0.0)
      return Fail("--rig qemu explores the object at the default place (--at 450,0,0)");
    const std::string started = pil.Start(image, controller);
    if (!started.empty()) return Fail(started);
    backend = &pil;
  }
  std::string problem;
  if (!fault.empty()) {
    if (rig_kind != "loopback") return Fail("--fault is for --rig loopback");
    const std::size_t at_sign = fault.find('@');
    const std::string kind = fault.substr(0, at_sign);
    const std::size_t dash = at_sign == std::string::npos ? at_sign : fault.find('-', at_sign + 1);
    double after_s = 0.0, back_s = 0.0;
    const bool window = dash != std::string::npos;
    if (at_sign == std::string::npos ||
        !cli::ParseDouble(
            fault.substr(at_sign + 1, window ? dash - at_sign - 1 : std::string::npos), after_s) ||
        after_s < 0.0 ||
        (kind != "lose-mxt" && kind != "late-mxt" && kind != "lose-can" && kind != "ft-watchdog") ||
        (window && (kind != "lose-mxt" || !cli::ParseDouble(fault.substr(dash + 1), back_s) ||
                    !(back_s > after_s))))
      return Fail(
          "--fault wants lose-mxt@S, lose-mxt@S-E (E > S), late-mxt@S, lose-can@S or "
          "ft-watchdog@S, "
          "not '" +
          fault + "'");
  }
  if (operator_reset_s >= 0.0 && rig_kind != "loopback")
    return Fail("--operator-reset is for --rig loopback");
  if (link_kind != "udp" && link_kind != "unix") return Fail("--link wants udp or unix");
  if (link_kind != "udp" && rig_kind != "loopback") return Fail("--link is for --rig loopback");
  // The folder is written as the run goes (a crash loses at most the last 50 ms of
  // records), and replaced whole at the end.
  RunJournal journal;
  const std::string journal_problem = journal.Open(out_dir, info);
  if (!journal_problem.empty()) return Fail(journal_problem);
  options.journal = &journal;
  // run.mcap too, chunk by chunk (a crash leaves it readable up to its last chunk), and
  // with --live its channels on the live view as they are written.
  LiveView live;
  RunMcap mcap;
  const std::string live_problem = StartLive(live_option, "explore", live);
  if (!live_problem.empty()) return Fail(live_problem);
  if (live_option.enabled()) mcap.AttachLive(&live);
  const std::string mcap_problem =
      mcap.Open(out_dir + "/run.mcap", {controller.tool_orientation, rig.tool.tip_centre});
  if (!mcap_problem.empty()) return Fail(mcap_problem);
  journal.AttachMcap(&mcap);
  WaitForViewer(live_option, "explore", live);
  if (rig_kind == "loopback") {
    LoopbackOptions lo;
    lo.self = SelfPath();
    lo.fw = fw_path.empty() ? lo.self.substr(0, lo.self.rfind('/') + 1) + "tactus-fw" : fw_path;
    std::ostringstream at;
    at << at_x << "," << at_y << "," << at_yaw_deg;
    lo.peer_args = {"--object", object, "--at", at.str(), "--seed", std::to_string(options.seed)};
    if (!fault.empty()) {
      const std::size_t at_sign = fault.find('@');
      const std::size_t dash = fault.find('-', at_sign + 1);
      lo.peer_args.push_back("--" + fault.substr(0, at_sign) + "-after");
      lo.peer_args.push_back(fault.substr(
          at_sign + 1, dash == std::string::npos ? std::string::npos : dash - at_sign - 1));
      if (dash != std::string::npos) {
        lo.peer_args.push_back("--mxt-back-after");
        lo.peer_args.push_back(fault.substr(dash + 1));
      }
    }
    lo.operator_reset_s = operator_reset_s;
    const Vec3 expected = options.world_from_object.translation() * 1e3;
    std::ostringstream fw_at;
    fw_at << expected.x() << "," << expected.y() << "," << expected.z();
    // This machine is a virtual machine whose wake-ups are up to ~10 ms late now and then
    // (docs/hardware.md): the devices may go silent 50 ms before the hold, not 5.
    lo.fw_args = {"--at", fw_at.str(), "--tolerate-silence", "50"};
    // Both read the run's configuration (the keys it changes from the defaults: the
    // robot, the tuning, the rig's friction), written to the run folder.
    HostConfig used = config;
    used.settings = settings;
    const std::string config_written =
        WriteFilesAtomically(out_dir, {{"config.toml", DumpConfig(used, true)}});
    if (!config_written.empty()) return Fail(config_written);
    for (std::vector<std::string>* args : {&lo.fw_args, &lo.peer_args}) {
      args->push_back("--config");
      args->push_back(out_dir + "/config.toml");
    }
    lo.tip_radius_m = rig.tool.tip_radius;
    std::string link_dir;
    if (link_kind == "unix") {
      char dir_template[] = "/tmp/tactus-link-XXXXXX";
      if (mkdtemp(dir_template) == nullptr)
        return Fail(std::string("cannot make a folder for the link's sockets: ") +
                    std::strerror(errno));
      link_dir = dir_template;
      lo.unix_link_dir = link_dir;
    }
    LoopbackFigures figures;
    problem = RunLoopback(lo, scene, options, progress, result, figures);
    if (!link_dir.empty()) rmdir(link_dir.c_str());  // its sockets are gone with their ports
    if (!quiet) std::cerr << "\n";
    if (!problem.empty()) return Fail(problem);
    std::cerr << figures.fw_report << "tactus explore: loopback: " << figures.telemetry
              << " telemetry frames (" << figures.telemetry_lost << " lost), " << figures.commands
              << " commands (" << figures.rejected << " rejected); trip "
              << safety::TripName(result.trip) << "; peer: " << figures.peer_truth << "\n";
    if (result.ft_watchdog_reset)
      std::cerr << "tactus explore: the F/T board reset by its watchdog during the run (status "
                   "bit 0): its manual says the board should be replaced\n";
    if (result.ft_invalid_config)
      std::cerr << "tactus explore: the F/T board reports an invalid configuration (status "
                   "bit 8)\n";
  } else {
    problem = RunExplore(rig, controller, scene, options, progress, result, backend);
    if (!quiet) std::cerr << "\n";
    if (!problem.empty()) return Fail(problem);
  }
  // The model: a run too short for one (fewer than two planes) still writes its folder.
  ModelOutputs model;
  const std::string no_model =
      MakeModelFiles(ModelPoints(result), &scene, ModelOptionsFrom(config), model);
  if (!no_model.empty()) {
    // model.files holds the surface model's alone, when it could be made (surface.stl,
    // surface_metrics.json).
    std::cerr << "tactus explore: no model: " << no_model << "\n";
  }
  if (model.has_coverage) {
    const model::Coverage& c = model.coverage;
    ExploreResult::Coverage summary;
    summary.known_pct = c.known_pct;
    summary.area_cm2 = c.area_cm2;
    summary.unknown_cm2 = c.unknown_cm2;
    summary.unreachable_cm2 = c.unreachable_cm2;
    summary.unknown_centroid = c.unknown_centroid;
    summary.unknown_z_min = c.unknown_z_min;
    summary.unknown_z_max = c.unknown_z_max;
    summary.lowest_contact_z = c.lowest_contact_z;
    summary.reach_z = model::CoverageOptions{}.reach_height;
    ApplyCoverage(options, summary, result);
    std::cerr << "tactus explore: the contacts know " << c.known_pct << " % of the surface ("
              << c.unknown_cm2 << " cm^2 unknown";
    if (c.unknown_cm2 > 0.0)
      std::cerr << ", at z " << c.unknown_z_min * 1e3 << " to " << c.unknown_z_max * 1e3 << " mm";
    std::cerr << "; " << c.unreachable_cm2 << " cm^2 along the table, out of the tip's reach)\n";
  }
  journal.AttachMcap(nullptr);
  std::vector<Vec3> triangles;
  if (no_model.empty())
    for (std::size_t f = 0; f < model.model.mesh.faces.size(); ++f)
      for (const Vec3& v : model.model.mesh.Triangle(f)) triangles.push_back(v);
  const std::string mcap_written = mcap.Finish(result, triangles);
  if (!mcap_written.empty()) return Fail(mcap_written);
  StopLive(live_option, "explore", live);
  const std::string written = WriteRunFolder(out_dir, info, result, model.files);
  if (!written.empty()) return Fail(written);
  if (no_model.empty()) {
    const std::string report = report::WriteReport(out_dir, out_dir);
    if (!report.empty()) return Fail("the report: " + report);
  }
  if (model.has_surface_metrics) {
    const model::Metrics& m = model.surface_metrics;
    std::cerr << "tactus explore: the surface model alone (surface.stl): chamfer " << m.chamfer_mm
              << " mm, hausdorff " << m.hausdorff_mm << " mm, volume error " << m.volume_error_pct
              << " %, F-score at 1 mm " << m.fscore_1mm << ", at 5 mm " << m.fscore_5mm
              << (m.watertight ? "" : ", NOT WATERTIGHT") << "\n";
  }
  if (model.has_metrics) {
    const model::Metrics& m = model.metrics;
    std::cerr << "tactus explore: model " << (m.watertight ? "watertight" : "NOT WATERTIGHT")
              << ", chamfer " << m.chamfer_mm << " mm, hausdorff " << m.hausdorff_mm << " mm, p95 "
              << m.p95_mm << " mm, volume error " << m.volume_error_pct << " %, F-score at 1 mm "
              << m.fscore_1mm << ", IoU " << m.iou << ", genus " << m.model_genus << " (true "
              << m.true_genus << ")\n";
  }
  if (options.skills != nullptr) {
    // How many ended each way, in the order the ways first came (skills.csv has each).
    std::vector<std::pair<explore::SkillOutcome, int>> ways;
    for (const SkillEnd& e : result.skill_ends) {
      auto it = std::find_if(ways.begin(), ways.end(),
                             [&](const auto& w) { return w.first == e.outcome; });
      if (it == ways.end()) {
        ways.emplace_back(e.outcome, 1);
      } else {
        ++it->second;
      }
    }
    std::cerr << "tactus explore: " << result.skill_ends.size() << " of " << script.size()
              << " skills ended";
    for (std::size_t i = 0; i < ways.size(); ++i)
      std::cerr << (i == 0 ? ": " : ", ") << ways[i].second << " "
                << explore::SkillOutcomeName(ways[i].first);
    std::cerr << (result.skill_error.empty() ? "" : "; stopped: " + result.skill_error) << "\n";
  }
  std::cerr << "tactus explore: " << (result.complete ? "complete" : "INCOMPLETE") << ", "
            << result.planes << " planes, " << result.contacts.size() << " contacts, "
            << "surface error RMS " << result.SurfaceErrorRms() * 1e3 << " mm (max "
            << result.SurfaceErrorMax() * 1e3 << " mm), max force " << result.max_force_n
            << " N, robot " << result.robot_time_s << " s in " << result.wall_time_s
            << " s wall; results in " << out_dir << "/\n";
  return result.complete ? 0 : 1;
}

}  // namespace tactus::host
