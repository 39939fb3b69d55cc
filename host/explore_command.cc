// tactus explore: the autonomous exploration on the simulated rig (docs/host.md).
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "host/cli_args.h"
#include "host/commands.h"
#include "host/explore_run.h"
#include "host/model_files.h"
#include "host/object_files.h"
#include "host/pil_rig.h"
#include "host/report/report.h"
#include "host/run_folder.h"
#include "host/run_mcap.h"

namespace tactus::host {

const char* const kExploreUsage =
    "usage: tactus explore [--object NAME|FILE] [--out DIR] [--seed N] [--at X,Y] [--max-time S]\n"
    "                      [--planes N] [--rig sim|qemu] [--image FILE] [--quiet]\n"
    "\n"
    "explore  touches an unknown object with the fingertip on the simulated rig (MELFA RV-7FL,\n"
    "         Mini45 F/T sensor with noise, bias and drift, friction 0.3) and writes the run\n"
    "         folder: contacts.csv and contacts.ply (points corrected to the undeformed surface,\n"
    "         outward normals, mm), log.csv (the paper's record), events.csv (every state\n"
    "         transition with its reason), planes.csv and summary.json.\n"
    "  (defaults from the configuration's [explore] and [rig]: tactus config --dump)\n"
    "  --object    bottle (default), sphere, cylinder, rounded_box, cone, a revolved profile\n"
    "              CSV file (z_mm,r_mm rows, base at z = 0), or a closed STL mesh (.stl, binary\n"
    "              or ASCII, millimetres, base at z = 0)\n"
    "  --out       the run folder (default tactus-run)\n"
    "  --seed      seeds every noise source (default 1): the same seed gives the same run\n"
    "  --at X,Y[,YAW]  where the object stands on the table, mm in the robot's base frame,\n"
    "              and its turn about the vertical in degrees (default 450,0,0)\n"
    "  --max-time  gives up after this much robot time, s (default 900)\n"
    "  --planes    stops once N planes have closed (a short run: complete when they did)\n"
    "  --rig       sim (default): the core runs in this process; qemu: the core runs on the\n"
    "              Cortex-M7 in QEMU (processor in the loop), the rig here, each step over the\n"
    "              emulated UART (lock-stepped, about 1 s of wall time per robot second)\n"
    "  --image     the processor-in-the-loop image (default\n"
    "              build/m7/firmware/pil_explore_m7.elf, from the m7 preset)\n"
    "  --quiet     no progress line\n"
    "Exit: 0 complete, 1 finished but incomplete (or a supervisor trip), 2 bad usage or input.\n";

namespace {

int Fail(const std::string& message) { return cli::Fail("explore", message); }

}  // namespace

int ExploreCommand(int argc, char** argv, const HostConfig& config) {
  std::string object = config.explore.object;
  std::string out_dir = config.explore.out;
  ExploreOptions options;
  options.seed = config.explore.seed;
  options.max_robot_time_s = config.explore.max_time_s;
  options.max_planes = static_cast<std::uint32_t>(config.explore.planes);
  bool quiet = false;
  std::string rig_kind = "sim";
  std::string image = "build/m7/firmware/pil_explore_m7.elf";
  double at_x = config.explore.at_mm[0], at_y = config.explore.at_mm[1],
         at_yaw_deg = config.explore.yaw_deg;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    std::string v;
    auto next = [&]() {
      if (i + 1 >= argc) return false;
      v = argv[++i];
      return true;
    };
    if (a == "--help" || a == "-h") {
      std::cout << kExploreUsage;
      return 0;
    } else if (a == "--object") {
      if (!next()) return Fail("--object needs a name or a file");
      object = v;
    } else if (a == "--out") {
      if (!next() || v.empty()) return Fail("--out needs a folder");
      out_dir = v;
    } else if (a == "--seed") {
      char* end = nullptr;
      if (!next() || v.empty() || v[0] == '-') return Fail("--seed wants a non-negative integer");
      errno = 0;
      options.seed = std::strtoull(v.c_str(), &end, 10);
      if (*end != '\0' || errno != 0)
        return Fail("--seed wants a non-negative integer, not '" + v + "'");
    } else if (a == "--at") {
      // X,Y[,YAW]: millimetres, and the object's turn about the vertical in degrees.
      std::vector<double> values;
      if (!next() || !cli::ParseDoubles(v, values)) values.clear();
      if (values.size() != 2 && values.size() != 3)
        return Fail("--at wants X,Y in millimetres, optionally ,YAW in degrees");
      at_x = values[0];
      at_y = values[1];
      at_yaw_deg = values.size() == 3 ? values[2] : 0.0;
    } else if (a == "--max-time") {
      if (!next() || !cli::ParseDouble(v, options.max_robot_time_s) ||
          options.max_robot_time_s <= 0.0)
        return Fail("--max-time wants a positive number of seconds");
    } else if (a == "--planes") {
      char* end = nullptr;
      if (!next()) return Fail("--planes wants a positive integer");
      const unsigned long n = std::strtoul(v.c_str(), &end, 10);
      if (v.empty() || v[0] == '-' || *end != '\0' || n == 0 || n > 96)
        return Fail("--planes wants an integer from 1 to 96, not '" + v + "'");
      options.max_planes = static_cast<std::uint32_t>(n);
    } else if (a == "--rig") {
      if (!next() || (v != "sim" && v != "qemu")) return Fail("--rig wants sim or qemu");
      rig_kind = v;
    } else if (a == "--image") {
      if (!next() || v.empty()) return Fail("--image wants a file");
      image = v;
    } else if (a == "--quiet") {
      quiet = true;
    } else {
      return Fail("unknown option '" + a + "'\n" + kExploreUsage);
    }
  }

  static ObjectStore objects;  // static: the mesh and profile are large
  const sim::Shape* shape = nullptr;
  const std::string unknown = ResolveObject(object, objects, shape);
  if (!unknown.empty()) return Fail(unknown);
  sim::Scene scene;
  const RunInfo info{object, options.seed, at_x, at_y, at_yaw_deg};
  options.world_from_object = WorldFromObject(info);
  scene.SetObject(shape, options.world_from_object);

  sim::RigConfig rig = sim::DefaultRigConfig(options.seed);
  rig.material.kinetic_friction = config.rig.kinetic_friction;
  rig.material.static_friction = config.rig.static_friction;
  rig.material.stiffness_n_per_m = config.rig.stiffness_n_per_m;
  ControllerConfig controller = sim::DefaultControllerConfig(rig, scene);
  if (config.calibration.valid) {  // the tool as `tactus calibrate` found it
    const HostConfig::Calibration& c = config.calibration;
    contact::ToolGravity& g = controller.conditioner.gravity;
    g.mass = c.tool_mass_kg;
    g.mass_moment =
        c.tool_mass_kg * Vec3(c.tool_com_mm[0], c.tool_com_mm[1], c.tool_com_mm[2]) * 1e-3;
    g.force_offset = Vec3(c.force_offset_n[0], c.force_offset_n[1], c.force_offset_n[2]);
    g.torque_offset = Vec3(c.torque_offset_nm[0], c.torque_offset_nm[1], c.torque_offset_nm[2]);
  }
  ExploreResult result;
  const ProgressFn progress = [quiet](const std::string& line) {
    if (!quiet) std::cerr << "\rtactus explore: " << line << std::flush;
  };
  QemuPilBackend pil;
  ControllerBackend* backend = nullptr;
  if (rig_kind == "qemu") {
    // The image is configured for the default run (hal/sim/rig_loop.h): the object at
    // 450,0 mm, upright.
    if (at_x != 450.0 || at_y != 0.0 || at_yaw_deg != 0.0)
      return Fail("--rig qemu explores the object at the default place (--at 450,0,0)");
    const std::string started = pil.Start(image, controller);
    if (!started.empty()) return Fail(started);
    backend = &pil;
  }
  const std::string problem =
      RunExplore(rig, controller, scene, options, progress, result, backend);
  if (!quiet) std::cerr << "\n";
  if (!problem.empty()) return Fail(problem);
  // The model: a run too short for one (fewer than two planes) still writes its folder.
  ModelOutputs model;
  const std::string no_model =
      MakeModelFiles(ModelPoints(result), &scene, ModelOptionsFrom(config), model);
  if (!no_model.empty()) {
    std::cerr << "tactus explore: no model: " << no_model << "\n";
    model.files.clear();
  }
  model.files.emplace_back("run.mcap",
                           RunMcap(result, controller.tool_orientation, rig.tool.tip_centre));
  const std::string written = WriteRunFolder(out_dir, info, result, model.files);
  if (!written.empty()) return Fail(written);
  if (no_model.empty()) {
    const std::string report = report::WriteReport(out_dir, out_dir);
    if (!report.empty()) return Fail("the report: " + report);
  }
  if (model.has_metrics) {
    const model::Metrics& m = model.metrics;
    std::cerr << "tactus explore: model " << (m.watertight ? "watertight" : "NOT WATERTIGHT")
              << ", chamfer " << m.chamfer_mm << " mm, hausdorff " << m.hausdorff_mm << " mm, p95 "
              << m.p95_mm << " mm, volume error " << m.volume_error_pct << " %\n";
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
