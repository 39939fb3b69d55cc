#include "host/run_reader.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace tactus::host {
namespace {

bool ParseNumber(const std::string& text, double& value) {
  char* end = nullptr;
  errno = 0;
  value = std::strtod(text.c_str(), &end);
  return end != text.c_str() && *end == '\0' && errno == 0 && std::isfinite(value);
}

constexpr double kMaxMm = 1e6;  // no rig reaches a kilometre

}  // namespace

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, ',')) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

std::string ParseRunSummary(const std::string& text, const std::string& name, RunInfo& info) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) return name + ": not a JSON object (truncated?)";
  RunInfo out;
  if (!j.contains("object") || !j["object"].is_string() || j["object"].get<std::string>().empty())
    return name + ": no \"object\" string";
  out.object = j["object"].get<std::string>();
  if (j.contains("seed")) {
    if (!j["seed"].is_number_unsigned()) return name + ": \"seed\" is not a non-negative integer";
    out.seed = j["seed"].get<std::uint64_t>();
  }
  if (j.contains("at_mm")) {
    const auto& at = j["at_mm"];
    if (!at.is_array() || at.size() != 2 || !at[0].is_number() || !at[1].is_number())
      return name + ": \"at_mm\" is not [x, y]";
    out.at_x_mm = at[0].get<double>();
    out.at_y_mm = at[1].get<double>();
  }
  if (j.contains("yaw_deg")) {
    if (!j["yaw_deg"].is_number()) return name + ": \"yaw_deg\" is not a number";
    out.yaw_deg = j["yaw_deg"].get<double>();
  }
  if (j.contains("partial")) {
    if (!j["partial"].is_boolean()) return name + ": \"partial\" is not true or false";
    out.partial = j["partial"].get<bool>();
  }
  if (!std::isfinite(out.at_x_mm) || !std::isfinite(out.at_y_mm) || !std::isfinite(out.yaw_deg) ||
      std::abs(out.at_x_mm) > kMaxMm || std::abs(out.at_y_mm) > kMaxMm)
    return name + ": the object's place is out of range";
  info = out;
  return "";
}

std::string ReadRunSummary(const std::string& path, RunInfo& info) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "cannot open '" + path + "'";
  std::ostringstream text;
  text << in.rdbuf();
  return ParseRunSummary(text.str(), path, info);
}

std::string ParseContactsCsv(std::istream& in, const std::string& name,
                             std::vector<model::SurfacePoint>& points, std::size_t* incomplete) {
  std::string line;
  long number = 0;
  if (!std::getline(in, line)) return name + ": empty (no header line)";
  ++number;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  // The columns by name: the file may gain columns, never lose these.
  const std::vector<std::string> header = SplitCsvLine(line);
  const char* wanted[] = {"x_mm", "y_mm", "z_mm", "nx", "ny", "nz", "plane"};
  std::size_t column[7];
  for (std::size_t k = 0; k < 7; ++k) {
    column[k] = header.size();
    for (std::size_t c = 0; c < header.size(); ++c) {
      if (header[c] == wanted[k]) column[k] = c;
    }
    if (column[k] == header.size())
      return name + ":1: no column '" + wanted[k] + "' (not a tactus contacts.csv?)";
  }
  std::vector<model::SurfacePoint> out;
  while (std::getline(in, line)) {
    ++number;
    // tactus ends every record with a newline: a last line without one was cut by a crash
    // (the journal's files, host/run_journal.h). It is skipped, and said.
    if (in.eof() && !line.empty()) {
      if (incomplete != nullptr) ++*incomplete;
      break;
    }
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> f = SplitCsvLine(line);
    const std::string where = name + ":" + std::to_string(number) + ": ";
    if (f.size() != header.size()) {
      return where + std::to_string(f.size()) + " fields, the header has " +
             std::to_string(header.size()) + " (truncated?)";
    }
    double v[6];
    for (std::size_t k = 0; k < 6; ++k) {
      if (!ParseNumber(f[column[k]], v[k]))
        return where + "'" + wanted[k] + "' is not a finite number: '" + f[column[k]] + "'";
    }
    model::SurfacePoint p;
    p.point = Vec3(v[0], v[1], v[2]);
    if (p.point.cwiseAbs().maxCoeff() > kMaxMm) return where + "a point beyond a kilometre";
    p.point *= 1e-3;
    p.normal = Vec3(v[3], v[4], v[5]);
    const double len = p.normal.norm();
    if (std::abs(len - 1.0) > 1e-3) return where + "the normal is not a unit vector";
    p.normal /= len;
    const std::string& plane = f[column[6]];
    if (plane == "top") {
      p.plane = model::kTopPlane;
    } else if (plane == "host") {
      p.plane = model::kNoPlane;
    } else {
      char* end = nullptr;
      errno = 0;
      const long index = std::strtol(plane.c_str(), &end, 10);
      if (plane.empty() || *end != '\0' || errno != 0 || index < 0 || index > 65533) {
        std::string problem = where;
        problem += "'plane' is neither an index nor 'top' or 'host': '";
        problem += plane;
        problem += "'";
        return problem;
      }
      p.plane = static_cast<int>(index);
    }
    out.push_back(p);
  }
  if (out.empty()) return name + ": no contacts";
  points = std::move(out);
  return "";
}

std::string ReadContactsCsv(const std::string& path, std::vector<model::SurfacePoint>& points,
                            std::size_t* incomplete) {
  std::ifstream in(path);
  if (!in) return "cannot open '" + path + "'";
  return ParseContactsCsv(in, path, points, incomplete);
}

}  // namespace tactus::host
