#include "tests/bench/property/scenario.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "common/random.h"
#include "hal/harness/rig_loop.h"
#include "hal/sim/generated_object.h"
#include "hal/sim/objects.h"
#include "host/explore_run.h"
#include "host/object_files.h"

namespace tactus::property {
namespace {

constexpr double kTwoPi = 6.283185307179586;
constexpr std::array<const char*, 5> kBuiltins = {"bottle", "sphere", "cylinder", "rounded_box",
                                                  "cone"};

void PrintVerbose(const host::ExploreResult& result, const contact::ToolGeometry& tool,
                  const RunOptions& o) {
  for (const host::Event& e : result.events)
    std::printf("    t %.3f s %s (%s) trip %s, tip %.1f %.1f %.1f mm\n", e.t_s,
                explore::StateName(e.state), explore::ReasonName(e.reason),
                safety::TripName(e.trip), e.tip.x() * 1e3, e.tip.y() * 1e3, e.tip.z() * 1e3);
  std::printf("    largest force %.2f N at %.3f s in %s (the shaft's part %.2f N)\n",
              result.max_force_n, result.max_force_t_s, explore::StateName(result.max_force_state),
              result.max_force_shaft_n);
  std::printf("    true contact force at the end %.2f N\n", result.end_force_n);
  const double at = o.around_s >= 0.0 ? o.around_s : result.max_force_t_s;
  for (const host::LogRow& row : result.log) {
    if (row.t_s < at - 0.3 || row.t_s > at + 0.05) continue;
    std::printf(
        "      t %.3f s sensor origin %.1f %.1f %.1f mm, measured force %.2f N (%.2f %.2f "
        "%.2f)\n",
        row.t_s, row.sensor_origin.x() * 1e3, row.sensor_origin.y() * 1e3,
        row.sensor_origin.z() * 1e3, row.wrench.force.norm(), row.wrench.force.x(),
        row.wrench.force.y(), row.wrench.force.z());
  }
  for (const host::RecordedContact& c : result.contacts) {
    if (!c.shaft_touching && !o.all_points) continue;
    const Vec3 n = c.contact.normal;
    // The force's part along the surface's vertical tangent (world; the tool points down).
    const Vec3 f = Vec3(c.wrench.force.x(), -c.wrench.force.y(), -c.wrench.force.z());
    Vec3 tv = Vec3::UnitZ() - Vec3::UnitZ().dot(n) * n;
    const double vertical = tv.norm() > 1e-6 ? f.dot(tv.normalized()) / f.norm() : 0.0;
    // The moment about the tip centre along the horizontal tangent, over R |F|: a tip contact
    // sliding horizontally cannot make it (friction's moment is about the vertical tangent).
    const Vec3 m_sensor = c.wrench.torque - tool.tip_centre.cross(c.wrench.force);
    const Vec3 m = Vec3(m_sensor.x(), -m_sensor.y(), -m_sensor.z());
    const Vec3 th = Vec3::UnitZ().cross(n);
    const double out_of_plane =
        th.norm() > 1e-6 ? m.dot(th.normalized()) / (tool.tip_radius * f.norm()) : 0.0;
    std::printf("    point: shaft %d vertical share %.3f chi2 %.1f mu %.2f moment share %.3f\n",
                c.shaft_touching ? 1 : 0, vertical, c.residual_chi2, c.friction_ratio,
                out_of_plane);
    std::printf(
        "    shaft point: t %.3f s, status %s, tip centre %.1f %.1f %.1f mm, normal %.2f %.2f "
        "%.2f, force %.2f N, shaft force %.2f N at %.1f mm above the tip centre, surface error "
        "%.2f mm\n",
        c.t_s, StatusName(c.status), c.tip_centre.x() * 1e3, c.tip_centre.y() * 1e3,
        c.tip_centre.z() * 1e3, n.x(), n.y(), n.z(), c.wrench.force.norm(), c.shaft_force_n,
        (c.shaft_point.z() - c.tip_centre.z()) * 1e3, c.surface_error_m * 1e3);
  }
  for (const explore::PlaneSummary& p : result.plane_summaries)
    std::printf("    plane z %.1f mm: radius %.1f mm, %u contacts (stiffness estimate %.0f N/m)\n",
                p.z * 1e3, p.radius * 1e3, p.contacts, result.stiffness_n_per_m);
}

}  // namespace

bool ObjectSetFromName(const std::string& name, ObjectSet& set) {
  if (name == "builtin") {
    set = ObjectSet::kBuiltin;
  } else if (name == "generated") {
    set = ObjectSet::kGenerated;
  } else if (name == "all") {
    set = ObjectSet::kAll;
  } else {
    return false;
  }
  return true;
}

Scenario Draw(std::uint64_t run_seed, ObjectSet set) {
  Scenario s;
  s.run_seed = run_seed;
  bool generated = set == ObjectSet::kGenerated;
  if (set == ObjectSet::kAll) generated = Random(run_seed ^ 0x5EED'0B1Eull).Uniform() < 0.5;
  s.generated = generated;
  // The built-in draws are the same, in the same order, as before the generator (issue 10's
  // figures replay).
  Random r(run_seed);
  if (generated) {
    const std::uint64_t shape_seed = r.Next() % 1'000'000'000ull;
    sim::GeneratedShape shape;
    const Status st = sim::GenerateShape(shape_seed, sim::GeneratorLimits{}, shape);
    s.family = st == Status::kOk ? sim::FamilyName(shape.family) : "unknown";
    s.object = "generated:" + s.family + ":" + std::to_string(shape_seed);
  } else {
    s.object = kBuiltins[static_cast<std::size_t>(r.Uniform(0.0, 5.0)) % kBuiltins.size()];
    s.family = s.object;
    const sim::BuiltinObjects builtins;
    if (builtins.FindProfile(s.object.c_str()) != nullptr) s.scale = r.Uniform(0.8, 1.25);
  }
  s.sensor_seed = r.Next();
  // In this order: the order GCC evaluated the expression they were drawn in before.
  s.yaw = r.Uniform(0.0, kTwoPi);
  s.y = r.Uniform(-0.04, 0.04);
  s.x = r.Uniform(0.42, 0.48);
  s.kinetic_friction = r.Uniform(0.0, 0.5);
  s.stiffness = r.Uniform(1000.0, 8000.0);
  if (generated) {
    const double off = r.Uniform(0.0, 0.008), towards = r.Uniform(0.0, kTwoPi);
    s.off_x = off * std::cos(towards);
    s.off_y = off * std::sin(towards);
  }
  return s;
}

RunRow Run(const Scenario& s, const RunOptions& o) {
  RunRow row;
  row.run_seed = s.run_seed;
  row.object = s.object;
  row.family = s.family;
  row.stiffness = s.stiffness;
  row.friction = s.kinetic_friction;
  host::ObjectStore store;
  sim::ProfileShape scaled;
  const sim::Shape* shape = nullptr;
  std::string problem = host::ResolveObject(s.object, store, shape);
  if (problem.empty() && s.scale != 1.0) {
    const sim::ProfileShape* profile = store.builtins.FindProfile(s.object.c_str());
    std::vector<sim::ProfilePoint> points;
    for (std::size_t k = 0; k < profile->size(); ++k)
      points.push_back({profile->point(k).z * s.scale, profile->point(k).r * s.scale});
    if (scaled.Set(points.data(), points.size()) != Status::kOk) problem = "cannot scale it";
    shape = &scaled;
  }
  if (!problem.empty()) {
    row.problem = problem;
    return row;
  }
  host::ExploreOptions options;
  options.seed = s.sensor_seed;
  options.max_planes = o.planes;
  options.after_trip_s = o.after_trip_s;
  options.max_robot_time_s = o.max_robot_s;
  const Vec3 told(s.x, s.y, 0.0);
  options.world_from_object = Eigen::Translation3d(told + Vec3(s.off_x, s.off_y, 0.0)) *
                              Eigen::AngleAxisd(s.yaw, Vec3::UnitZ());
  sim::Scene scene;
  scene.SetObject(shape, options.world_from_object);
  sim::RigConfig rig = harness::DefaultRigConfig(options.seed);
  rig.material.kinetic_friction = s.kinetic_friction;
  rig.material.static_friction = s.kinetic_friction + 0.05;
  rig.material.stiffness_n_per_m = s.stiffness;
  ControllerConfig controller = harness::DefaultControllerConfig(rig, scene);
  controller.explorer.centre_guess = told.head<2>();  // where the user said it stands
  if (o.jump_settle_s >= 0.0) controller.explorer.jump_settle_s = o.jump_settle_s;
  controller.explorer.undercut_lean = o.lean_deg * 3.14159265358979323846 / 180.0;
  row.force_limit_n = controller.limits.force_limit_n;
  host::ExploreResult result;
  problem = host::RunExplore(rig, controller, scene, options, nullptr, result, nullptr);
  if (!problem.empty()) {
    row.problem = problem;
    return row;
  }
  row.started = true;
  row.max_force_n = result.max_force_n;
  row.max_force_state = explore::StateName(result.max_force_state);
  row.max_force_shaft_n = result.max_force_shaft_n;
  row.end_force_n = result.end_force_n;
  row.max_penetration_mm = result.max_penetration_m * 1e3;
  row.terminated = result.finished || (o.planes > 0 && result.planes >= o.planes) ||
                   result.trip != safety::Trip::kNone;
  row.trip = safety::TripName(result.trip);
  row.complete = result.complete;
  row.planes = result.planes;
  row.planes_given_up = result.planes_given_up;
  row.shaft_points = result.shaft_contacts_recorded;
  row.held = result.ft_outliers;
  row.jumps = result.reading_jumps;
  row.escapes = result.escapes;
  row.unreachable = result.unreachable;
  row.withdrawn = static_cast<std::uint32_t>(result.withdrawn.size());
  row.largest_step_n = result.largest_ft_step_n;
  row.largest_step_fraction = result.largest_step_fraction;
  row.worst_error_mm = result.SurfaceErrorMax() * 1e3;
  row.robot_s = result.robot_time_s;
  row.wall_s = result.wall_time_s;
  if (o.verbose) PrintVerbose(result, rig.tool, o);
  return row;
}

}  // namespace tactus::property
