// Simulated-rig benchmark: the F/T sensor's statistics from a 60 s static record against its
// configuration; time per rig step (arm servo + contact + F/T sensor) for every built-in object
// and a ~100k-triangle STL bottle, with the tip sliding round the object in contact at 30 mm/s
// (the exploration's case); and contact sanity figures from the same run.
//
//   sim_bench [--seconds S] [--json] [--check]
//
// --check asserts the figures (sensor noise and drift within 10 %, friction within the static
// cone, the mean normal force against the stiffness times the mean depth), not the times.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "firmware/core/kinematics/inverse.h"
#include "hal/sim/ft_sensor_sim.h"
#include "hal/sim/mesh_shape.h"
#include "hal/sim/objects.h"
#include "hal/sim/rig.h"
#include "host/object_files.h"

namespace tactus::sim {
namespace {

struct Row {
  std::string object;
  std::size_t triangles = 0;
  long steps = 0;
  double mean_us = 0, p99_us = 0, max_us = 0;
  double contact_fraction = 0;      // steps with the tip in contact
  double worst_friction_ratio = 0;  // tangential / normal
  double stiffness_ratio = 0;       // mean normal force / (k * mean depth)
};

Iso3 ToolPose(const Vec3& tip, const contact::ToolGeometry& tool) {
  Iso3 pose = Iso3::Identity();
  pose.linear() = Vec3(1, -1, -1).asDiagonal();
  pose.translation() = tip - pose.linear() * tool.tip_centre;
  return pose;
}

Row Measure(const std::string& name, const Shape* shape, double radius, double z, double seconds) {
  const Vec3 at(0.45, 0.0, 0.0);
  Scene scene;
  scene.SetObject(shape, Iso3(Eigen::Translation3d(at)));
  RigConfig config;
  const kinematics::ArmModel& arm = config.arm.model;
  const double path = radius + config.tool.tip_radius - 0.0007;  // 0.7 mm deep: about 1.4 N
  auto target = [&](double t) {
    const double a = 0.030 * t / path;
    return Vec3(at.x() + path * std::cos(a), at.y() + path * std::sin(a), z);
  };
  JointVector q;
  q << 0.0, 0.3, 1.8, 0.0, 1.0, 0.0;
  auto joints = [&](const Vec3& tip) {
    const Iso3 flange = ToolPose(tip, config.tool) * config.tool.flange_from_sensor.inverse();
    q = kinematics::SolveNearest(arm, flange, q).value();
    return q;
  };
  Rig rig(config, scene, joints(target(0.0)));
  Row row;
  row.object = name;
  const long steps = static_cast<long>(seconds * config.sensor.rate_hz);
  std::vector<double> times;
  times.reserve(static_cast<std::size_t>(steps));
  double fn_sum = 0, depth_sum = 0;
  long in_contact = 0;
  for (long i = 0; i < steps; ++i) {
    if (rig.ArmCycleDue())
      static_cast<void>(rig.CommandJoints(joints(target(static_cast<double>(i) * 1e-3))));
    const auto t0 = std::chrono::steady_clock::now();
    static_cast<void>(rig.Step());
    const auto t1 = std::chrono::steady_clock::now();
    times.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    const ProbeContact& c = rig.contact().tip;
    if (i > 500 && c.active) {
      ++in_contact;
      const double fn = c.force.dot(c.normal);
      const double ft = (c.force - fn * c.normal).norm();
      row.worst_friction_ratio = std::max(row.worst_friction_ratio, ft / fn);
      fn_sum += fn;
      depth_sum += c.penetration;
    }
  }
  std::sort(times.begin(), times.end());
  double sum = 0;
  for (double t : times) sum += t;
  row.steps = steps;
  row.mean_us = sum / static_cast<double>(steps);
  row.p99_us = times[static_cast<std::size_t>(0.99 * static_cast<double>(steps - 1))];
  row.max_us = times.back();
  row.contact_fraction = static_cast<double>(in_contact) / static_cast<double>(steps - 501);
  row.stiffness_ratio =
      depth_sum > 0 ? fn_sum / (config.material.stiffness_n_per_m * depth_sum) : 0;
  return row;
}

// A 60 s static record at 1 kHz: the white noise per axis from successive differences of the
// readings, the drift from its walk's increments scaled to 10 minutes.
struct SensorFigures {
  Vec6 noise_configured, noise_measured, drift_configured, drift_measured;
};

SensorFigures MeasureSensor() {
  FtSensorSimConfig config;
  config.bias << 0.8, -1.2, 3.5, 0.02, 0.011, -0.004;
  FtSensorSim sensor(config);
  hal::FtSample sample;
  Vec6 last_raw = Vec6::Zero(), last_drift = Vec6::Zero();
  Vec6 sq = Vec6::Zero(), step_sq = Vec6::Zero();
  const int n = 60000;
  for (int k = 0; k < n; ++k) {
    static_cast<void>(sensor.Read(static_cast<std::uint64_t>(k + 1) * 1'000'000, sample));
    const Vec6 raw = sample.raw.AsVector();
    if (k > 0) {
      sq += (raw - last_raw).cwiseAbs2();
      step_sq += (sensor.drift() - last_drift).cwiseAbs2();
    }
    last_raw = raw;
    last_drift = sensor.drift();
  }
  SensorFigures f;
  f.noise_configured << config.noise.force_sigma, config.noise.torque_sigma;
  f.noise_measured = (sq / (2.0 * (n - 1))).cwiseSqrt();
  f.drift_configured = config.drift_10min;
  f.drift_measured = (step_sq / (n - 1) * 600.0 * 1000.0).cwiseSqrt();
  return f;
}

}  // namespace
}  // namespace tactus::sim

int main(int argc, char** argv) {
  using namespace tactus;
  using namespace tactus::sim;
  double seconds = 20.0;
  bool json = false, check = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--seconds" && i + 1 < argc) {
      char* end = nullptr;
      seconds = std::strtod(argv[++i], &end);
      if (*end != '\0') seconds = 0.0;  // refused below
    } else if (a == "--json") {
      json = true;
    } else if (a == "--check") {
      check = true;
    } else {
      std::fprintf(stderr, "usage: sim_bench [--seconds S] [--json] [--check]\n");
      return 2;
    }
  }
  if (!(seconds >= 1.0)) {
    std::fprintf(stderr, "sim_bench: --seconds wants at least 1\n");
    return 2;
  }
  BuiltinObjects objects;
  ProfilePoint points[ProfileShape::kMaxPoints];
  ProfileShape bottle;
  static_cast<void>(bottle.Set(points, BottleProfile(points, ProfileShape::kMaxPoints)));
  MeshShape mesh;
  const int segments = static_cast<int>(100000 / (2 * bottle.size()));
  const std::string stl_error = mesh.SetTriangles(host::RevolveProfile(bottle, segments), "bottle");
  if (!stl_error.empty()) {
    std::fprintf(stderr, "sim_bench: %s\n", stl_error.c_str());
    return 1;
  }
  std::vector<Row> rows;
  rows.push_back(Measure("bottle", objects.Find("bottle"), 0.0325, 0.06, seconds));
  rows.push_back(Measure("sphere", objects.Find("sphere"), std::sqrt(0.04 * 0.04 - 0.02 * 0.02),
                         0.02, seconds));
  rows.push_back(Measure("cylinder", objects.Find("cylinder"), 0.035, 0.06, seconds));
  rows.push_back(Measure("rounded_box (across the 60 mm side)", objects.Find("rounded_box"), 0.030,
                         0.05, seconds));
  rows.push_back(Measure("cone", objects.Find("cone"), 0.040 * (1.0 - 0.03 / 0.09), 0.03, seconds));
  Row stl = Measure("bottle.stl", &mesh, 0.0325, 0.06, seconds);
  stl.triangles = mesh.triangles();
  rows.push_back(stl);
  const SensorFigures sensor = MeasureSensor();
  bool ok = true;
  const char* axes[6] = {"Fx", "Fy", "Fz", "Tx", "Ty", "Tz"};
  if (json) {
    std::printf("{\"sensor\": [\n");
    for (int i = 0; i < 6; ++i) {
      std::printf(
          "  {\"axis\": \"%s\", \"noise_configured\": %.6g, \"noise_measured\": %.6g, "
          "\"drift_10min_configured\": %.6g, \"drift_10min_measured\": %.6g}%s\n",
          axes[i], sensor.noise_configured(i), sensor.noise_measured(i), sensor.drift_configured(i),
          sensor.drift_measured(i), i < 5 ? "," : "");
    }
    std::printf("], \"steps\": [\n");
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const Row& r = rows[i];
      std::printf(
          "  {\"object\": \"%s\", \"triangles\": %zu, \"steps\": %ld, \"mean_us\": %.3f, "
          "\"p99_us\": %.3f, \"max_us\": %.3f, \"contact_fraction\": %.3f, "
          "\"worst_friction_ratio\": %.4f, \"stiffness_ratio\": %.4f}%s\n",
          r.object.c_str(), r.triangles, r.steps, r.mean_us, r.p99_us, r.max_us, r.contact_fraction,
          r.worst_friction_ratio, r.stiffness_ratio, i + 1 < rows.size() ? "," : "");
    }
    std::printf("]}\n");
  } else {
    std::printf("sensor, 60 s static record at 1 kHz (N, N*m)\n%-4s %12s %12s %14s %14s\n", "axis",
                "noise cfg", "noise meas", "drift10 cfg", "drift10 meas");
    for (int i = 0; i < 6; ++i) {
      std::printf("%-4s %12.6f %12.6f %14.6f %14.6f\n", axes[i], sensor.noise_configured(i),
                  sensor.noise_measured(i), sensor.drift_configured(i), sensor.drift_measured(i));
    }
    std::printf("\n");
    std::printf("%-38s %9s %9s %9s %9s %8s %10s %9s\n", "object (tip sliding at 30 mm/s)",
                "triangles", "mean us", "p99 us", "max us", "contact", "max Ft/Fn", "F/(k d)");
    for (const Row& r : rows) {
      std::printf("%-38s %9zu %9.3f %9.3f %9.1f %7.1f%% %10.4f %9.4f\n", r.object.c_str(),
                  r.triangles, r.mean_us, r.p99_us, r.max_us, 100.0 * r.contact_fraction,
                  r.worst_friction_ratio, r.stiffness_ratio);
    }
  }
  if (check) {
    for (int i = 0; i < 6; ++i) {
      if (std::abs(sensor.noise_measured(i) / sensor.noise_configured(i) - 1.0) > 0.10 ||
          std::abs(sensor.drift_measured(i) / sensor.drift_configured(i) - 1.0) > 0.10) {
        std::fprintf(stderr, "sim_bench: FAILED sensor axis %s\n", axes[i]);
        ok = false;
      }
    }
    const ContactMaterial m;
    for (const Row& r : rows) {
      if (r.contact_fraction < 0.95 || r.worst_friction_ratio > m.static_friction * (1 + 1e-9) ||
          std::abs(r.stiffness_ratio - 1.0) > 0.05) {
        std::fprintf(stderr, "sim_bench: FAILED for %s\n", r.object.c_str());
        ok = false;
      }
    }
    std::printf("sim_bench: %s\n", ok ? "all checks passed" : "FAILED");
  }
  return ok ? 0 : 1;
}
