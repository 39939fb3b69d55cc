// tactus replay: the model, its files and its metrics again from a saved run folder, without
// the rig (docs/host.md).
#include <CLI/CLI.hpp>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>

#include "host/cli_args.h"
#include "host/commands.h"
#include "host/live_option.h"
#include "host/mcap_reader.h"
#include "host/model_files.h"
#include "host/object_files.h"
#include "host/report/report.h"
#include "host/run_reader.h"

namespace tactus::host {

const char* const kReplayHelp =
    "Rebuilds the model of a saved run (tactus explore's folder) from its contacts.csv and "
    "summary.json, without the rig: model.{stl,obj,ply,glb}, contours.csv, primitives.json, "
    "metrics.json against the simulated object summary.json names, and the report. All are "
    "written, or none. Defaults from the configuration's [model] (tactus config --dump). "
    "With --live, instead: plays the folder's run.mcap over the live view at its recorded "
    "pace (--speed times faster), then exits. "
    "Exit: 0 written (or played), 2 bad usage or input (one line naming the file and problem).";

namespace {

int Fail(const std::string& message) { return cli::Fail("replay", message); }

// run.mcap over the live view, each message at its log time from the first (divided by
// `speed`), in the file's order. A file cut by a crash plays up to its last whole chunk.
int PlayLive(const std::string& run_dir, const LiveOption& option, double speed) {
  const std::string path = run_dir + "/run.mcap";
  std::ifstream in(path, std::ios::binary);
  if (!in) return Fail("cannot read '" + path + "'");
  std::ostringstream read;
  read << in.rdbuf();
  const std::string bytes = read.str();
  McapContents mcap;
  const std::string problem = ReadMcap(bytes, path, mcap);
  if (!problem.empty()) return Fail(problem);
  if (mcap.messages.empty()) return Fail(path + ": no messages");
  if (!mcap.complete)
    std::cerr << "tactus replay: " << path
              << " was cut short (a run that did not finish): playing what it holds\n";
  LiveView live;
  const std::string started = StartLive(option, "replay", live);
  if (!started.empty()) return Fail(started);
  for (const auto& [id, c] : mcap.channels) {
    const auto schema = mcap.schemas.find(c.schema_id);
    if (schema == mcap.schemas.end()) continue;  // a channel without a schema: not offered
    const auto qos = c.metadata.find("offered_qos_profiles");
    const bool latched =
        qos != c.metadata.end() && qos->second.find("durability: 1") != std::string::npos;
    live.Advertise({id, c.topic, c.message_encoding, schema->second.name, schema->second.encoding,
                    schema->second.data, latched});
  }
  WaitForViewer(option, "replay", live);
  const std::uint64_t first = mcap.messages.front().log_time_ns;
  const auto start = std::chrono::steady_clock::now();
  for (const McapContents::Message& m : mcap.messages) {
    const double after_s =
        static_cast<double>(m.log_time_ns > first ? m.log_time_ns - first : 0) * 1e-9 / speed;
    std::this_thread::sleep_until(start + std::chrono::duration<double>(after_s));
    live.Publish(m.channel_id, m.log_time_ns, m.data);
  }
  std::cerr << "tactus replay: played " << mcap.messages.size() << " messages of " << path << "\n";
  StopLive(option, "replay", live);
  return 0;
}

}  // namespace

int ReplayCommand(int argc, char** argv, const HostConfig& config) {
  std::string run_dir, out_dir, object;
  ModelFileOptions options = ModelOptionsFrom(config);
  bool metrics = true;
  int segments = options.loft.segments, subdivisions = options.loft.subdivisions;
  double chamfer_mm = options.loft.base_chamfer * 1e3;
  std::size_t samples = options.metrics.samples;
  bool no_metrics = false;
  CLI::App app{kReplayHelp, "tactus replay"};
  app.add_option("RUN_DIR", run_dir, "the run folder")->required();
  app.add_option("--out", out_dir, "where to write (default: RUN_DIR itself)");
  app.add_option("--object", object, "the true object for the metrics instead of summary.json's");
  app.add_option("--segments", segments, "points per contour")
      ->capture_default_str()
      ->check(CLI::Range(3, 4096));
  app.add_option("--subdivisions", subdivisions, "rings per gap between contours")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  app.add_option("--base-chamfer", chamfer_mm, "the 45-degree chamfer closing the base, mm")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 50.0));
  app.add_option("--samples", samples, "surface samples each way for the metrics")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{100}, std::size_t{10000000}));
  app.add_flag("--no-metrics", no_metrics, "no metrics.json (a run from a real rig has no truth)");
  LiveOption live;
  AddLiveOptions(app, live);
  double speed = 1.0;
  app.add_option("--speed", speed, "with --live: this many times the recorded pace")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 1000.0));
  if (const int rc = cli::Parse(app, argc, argv, "replay"); rc >= 0) return rc;
  if (live.enabled()) return PlayLive(run_dir, live, speed);
  options.loft.segments = segments;
  options.loft.subdivisions = subdivisions;
  options.loft.base_chamfer = chamfer_mm * 1e-3;
  options.metrics.samples = samples;
  metrics = !no_metrics;
  if (out_dir.empty()) out_dir = run_dir;

  RunInfo info;
  std::string problem = ReadRunSummary(run_dir + "/summary.json", info);
  if (!problem.empty()) return Fail(problem);
  std::vector<model::SurfacePoint> points;
  std::size_t incomplete = 0;
  problem = ReadContactsCsv(run_dir + "/contacts.csv", points, &incomplete);
  if (!problem.empty()) return Fail(problem);
  if (incomplete > 0) {
    std::cerr << "tactus replay: contacts.csv ends with a record cut short (the run did not "
                 "finish): read up to the last complete one\n";
  }
  if (info.partial) {
    std::cerr << "tactus replay: " << run_dir
              << " is a run that did not finish (its "
                 "journal): "
              << points.size() << " contacts were on disk\n";
  }

  static ObjectStore objects;
  sim::Scene scene;
  if (metrics) {
    const sim::Shape* shape = nullptr;
    problem = ResolveObject(object.empty() ? info.object : object, objects, shape);
    if (!problem.empty()) return Fail(problem);
    scene.SetObject(shape, WorldFromObject(info));
  }
  std::cerr << "tactus replay: building the model from " << points.size() << " contacts...\n";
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
              << " mm, volume error " << m.volume_error_pct << " %, F-score at 1 mm "
              << m.fscore_1mm << ", IoU " << m.iou << ", genus " << m.model_genus << " (true "
              << m.true_genus << ")";
  }
  std::cerr << "; written to " << out_dir << "/\n";
  return 0;
}

}  // namespace tactus::host
