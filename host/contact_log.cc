#include "host/contact_log.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "firmware/core/contact/fusion_solver.h"
#include "firmware/core/contact/paper_rule.h"
#include "firmware/core/contact/wrench_solver.h"

namespace tactus::host {
namespace {

bool ParseRow(const std::string& line, double (&values)[10], std::string& problem) {
  std::vector<std::string> fields;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, ',')) fields.push_back(field);
  if (fields.size() != 10) {
    problem =
        "expected 10 comma-separated values (timestamp, x, y, z, Fx, Fy, Fz, Tx, Ty, Tz), found " +
        std::to_string(fields.size());
    return false;
  }
  for (std::size_t i = 0; i < 10; ++i) {
    const char* begin = fields[i].c_str();
    char* end = nullptr;
    errno = 0;
    values[i] = std::strtod(begin, &end);
    while (*end == ' ' || *end == '\t' || *end == '\r') ++end;
    if (end == begin || *end != '\0' || errno != 0 || !std::isfinite(values[i])) {
      problem = "column " + std::to_string(i + 1) + " is not a finite number: '" + fields[i] + "'";
      return false;
    }
    // Beyond any rig (s, mm, N, N*m): a corrupted row, not a measurement (and large enough
    // to overflow the solvers' squares).
    constexpr double kLimit[10] = {1e9, 1e6, 1e6, 1e6, 1e5, 1e5, 1e5, 1e4, 1e4, 1e4};
    if (std::abs(values[i]) > kLimit[i]) {
      problem = "column " + std::to_string(i + 1) + " is beyond any rig's range (+-" +
                std::to_string(static_cast<long>(kLimit[i])) + "): '" + fields[i] + "'";
      return false;
    }
  }
  return true;
}

Mat3 FromRpyDeg(const Vec3& rpy) {
  const double k = 3.14159265358979323846 / 180.0;
  return (Eigen::AngleAxisd(rpy.z() * k, Vec3::UnitZ()) *
          Eigen::AngleAxisd(rpy.y() * k, Vec3::UnitY()) *
          Eigen::AngleAxisd(rpy.x() * k, Vec3::UnitX()))
      .toRotationMatrix();
}

}  // namespace

std::string ConvertContactLog(std::istream& in, const std::string& name,
                              const ContactLogOptions& options, std::ostream& out,
                              ContactLogSummary& summary) {
  const Mat3 world_from_sensor = FromRpyDeg(options.rpy_deg);
  out.precision(12);  // 1e-9 mm on metre-scale coordinates
  out << "timestamp_s,x_mm,y_mm,z_mm,nx,ny,nz,normal_force_N,tangential_force_N,status\n";
  std::string line;
  long number = 0;
  Vec3 previous_position = Vec3::Zero();
  double previous_time = 0.0;
  bool have_previous = false;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    double v[10];
    std::string problem;
    if (!ParseRow(line, v, problem)) {
      if (number == 1) continue;  // the header
      std::string message = name;
      message.append(":").append(std::to_string(number)).append(": ").append(problem);
      return message;
    }
    ++summary.rows;
    const Vec3 sensor_origin_m = Vec3(v[1], v[2], v[3]) * 1e-3;
    const Wrench w{Vec3(v[4], v[5], v[6]), Vec3(v[7], v[8], v[9])};
    // The tip's velocity, for the fusion solver's friction model, from the logged motion.
    const Vec3 velocity_world =
        have_previous && v[0] > previous_time
            ? Vec3((sensor_origin_m - previous_position) / (v[0] - previous_time))
            : Vec3::Zero();
    previous_position = sensor_origin_m;
    previous_time = v[0];
    have_previous = true;
    if (w.force.norm() < options.min_force_n) continue;
    contact::ContactEstimate e;
    switch (options.solver) {
      case SolverChoice::kPaper:
        e = contact::SolvePaperRule(options.config, w);
        break;
      case SolverChoice::kWrench:
        e = contact::SolveFullWrench(options.config, w);
        break;
      case SolverChoice::kFusion: {
        contact::FusionOptions fusion;
        if (velocity_world.norm() > 1e-6) {
          fusion.friction = contact::FrictionModel::kSlidingDirection;
          fusion.tip_velocity = world_from_sensor.transpose() * velocity_world;
        }
        e = contact::SolveFusion(options.config, w, fusion);
        break;
      }
    }
    ++summary.contacts;
    if (!e.ok()) ++summary.flagged;
    const Vec3 p = (sensor_origin_m + world_from_sensor * e.point) * 1e3;
    const Vec3 n = world_from_sensor * e.normal;
    out << v[0] << ',' << p.x() << ',' << p.y() << ',' << p.z() << ',' << n.x() << ',' << n.y()
        << ',' << n.z() << ',' << e.normal_force << ',' << e.tangential_force << ','
        << StatusName(e.status) << '\n';
  }
  return {};
}

}  // namespace tactus::host
