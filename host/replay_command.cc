// tactus replay: the model, its files and its metrics again from a saved run folder, without
// the rig (docs/host.md).
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

#include "host/cli_args.h"
#include "host/commands.h"
#include "host/model_files.h"
#include "host/object_files.h"
#include "host/report/report.h"
#include "host/run_reader.h"

namespace tactus::host {

const char* const kReplayUsage =
    "usage: tactus replay RUN_DIR [--out DIR] [--object NAME|FILE] [--segments N]\n"
    "                     [--subdivisions N] [--base-chamfer MM] [--samples N] [--no-metrics]\n"
    "\n"
    "replay   rebuilds the model of a saved run (tactus explore's folder) from its\n"
    "         contacts.csv and summary.json, without the rig: model.{stl,obj,ply,glb},\n"
    "         contours.csv, primitives.json and, against the simulated object named in\n"
    "         summary.json, metrics.json. All are written, or none.\n"
    "  (defaults from the configuration's [model]: tactus config --dump)\n"
    "  --out           where to write them (default: RUN_DIR itself)\n"
    "  --object        the true object for the metrics instead of summary.json's\n"
    "  --segments      points per contour (default 128, 3 to 4096)\n"
    "  --subdivisions  rings per gap between contours (default 4, 1 to 64)\n"
    "  --base-chamfer  the 45-degree chamfer closing the base, mm (default 2, 0 to 50)\n"
    "  --samples       surface samples each way for the metrics (default 20000, 100 to 1e7)\n"
    "  --no-metrics    no metrics.json (a run from a real rig has no truth)\n"
    "Exit: 0 written, 2 bad usage or input (one line naming the file and problem).\n";

namespace {

int Fail(const std::string& message) { return cli::Fail("replay", message); }

}  // namespace

int ReplayCommand(int argc, char** argv, const HostConfig& config) {
  std::string run_dir, out_dir, object;
  ModelFileOptions options = ModelOptionsFrom(config);
  bool metrics = true;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    std::string v;
    auto next = [&]() {
      if (i + 1 >= argc) return false;
      v = argv[++i];
      return true;
    };
    long n = 0;
    if (a == "--help" || a == "-h") {
      std::cout << kReplayUsage;
      return 0;
    } else if (a == "--out") {
      if (!next() || v.empty()) return Fail("--out needs a folder");
      out_dir = v;
    } else if (a == "--object") {
      if (!next() || v.empty()) return Fail("--object needs a name or a file");
      object = v;
    } else if (a == "--segments") {
      if (!next() || !cli::ParseLong(v, 3, 4096, n)) return Fail("--segments wants 3 to 4096");
      options.loft.segments = static_cast<int>(n);
    } else if (a == "--subdivisions") {
      if (!next() || !cli::ParseLong(v, 1, 64, n)) return Fail("--subdivisions wants 1 to 64");
      options.loft.subdivisions = static_cast<int>(n);
    } else if (a == "--base-chamfer") {
      double mm = -1.0;
      if (!next() || !cli::ParseDouble(v, mm) || !(mm >= 0.0 && mm <= 50.0))
        return Fail("--base-chamfer wants 0 to 50 mm");
      options.loft.base_chamfer = mm * 1e-3;
    } else if (a == "--samples") {
      if (!next() || !cli::ParseLong(v, 100, 10000000, n))
        return Fail("--samples wants 100 to 1e7");
      options.metrics.samples = static_cast<std::size_t>(n);
    } else if (a == "--no-metrics") {
      metrics = false;
    } else if (!a.empty() && a[0] == '-') {
      return Fail("unknown option '" + a + "'\n" + kReplayUsage);
    } else if (run_dir.empty()) {
      run_dir = a;
    } else {
      return Fail("one run folder at a time");
    }
  }
  if (run_dir.empty()) return Fail(std::string("replay needs a run folder\n") + kReplayUsage);
  if (out_dir.empty()) out_dir = run_dir;

  RunInfo info;
  std::string problem = ReadRunSummary(run_dir + "/summary.json", info);
  if (!problem.empty()) return Fail(problem);
  std::vector<model::SurfacePoint> points;
  problem = ReadContactsCsv(run_dir + "/contacts.csv", points);
  if (!problem.empty()) return Fail(problem);

  static ObjectStore objects;
  sim::Scene scene;
  if (metrics) {
    const sim::Shape* shape = nullptr;
    problem = ResolveObject(object.empty() ? info.object : object, objects, shape);
    if (!problem.empty()) return Fail(problem);
    scene.SetObject(shape, WorldFromObject(info));
  }
  ModelOutputs model;
  problem = MakeModelFiles(points, metrics ? &scene : nullptr, options, model);
  if (!problem.empty()) return Fail(problem);
  problem = WriteFilesAtomically(out_dir, model.files);
  if (!problem.empty()) return Fail(problem);
  // The report reads the new model from out_dir and the rest of the run from run_dir.
  problem = report::WriteReport(run_dir, out_dir, object, out_dir);
  if (!problem.empty()) return Fail("the report: " + problem);
  std::cerr << "tactus replay: " << points.size() << " contacts, " << model.model.contours.size()
            << " contours, " << model.model.mesh.faces.size() << " triangles";
  if (model.has_metrics) {
    const model::Metrics& m = model.metrics;
    std::cerr << "; " << (m.watertight ? "watertight" : "NOT WATERTIGHT") << ", chamfer "
              << m.chamfer_mm << " mm, hausdorff " << m.hausdorff_mm << " mm, p95 " << m.p95_mm
              << " mm, volume error " << m.volume_error_pct << " %";
  }
  std::cerr << "; written to " << out_dir << "/\n";
  return 0;
}

}  // namespace tactus::host
