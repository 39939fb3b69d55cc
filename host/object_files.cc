#include "host/object_files.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

namespace tactus::host {
namespace {

bool ParseNumber(const std::string& text, double& value) {
  const char* begin = text.c_str();
  while (*begin == ' ' || *begin == '\t') ++begin;
  char* end = nullptr;
  errno = 0;
  value = std::strtod(begin, &end);
  while (*end == ' ' || *end == '\t' || *end == '\r') ++end;
  return end != begin && *end == '\0' && errno == 0 && std::isfinite(value);
}

}  // namespace

std::string LoadProfileCsv(const std::string& path, sim::ProfileShape& shape) {
  std::ifstream in(path);
  if (!in) return "cannot open '" + path + "'";
  std::vector<sim::ProfilePoint> points;
  std::vector<long> lines;
  std::string line;
  long number = 0;
  bool header_allowed = true;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    const std::size_t comma = line.find(',');
    double z = 0.0, r = 0.0;
    const bool numbers =
        comma != std::string::npos && line.find(',', comma + 1) == std::string::npos &&
        ParseNumber(line.substr(0, comma), z) && ParseNumber(line.substr(comma + 1), r);
    if (!numbers) {
      if (header_allowed && points.empty()) {
        header_allowed = false;
        continue;
      }
      std::string message = path + ":" + std::to_string(number);
      message += ": expected two numbers 'z_mm,r_mm', found '";
      message += line;
      message += "'";
      return message;
    }
    header_allowed = false;
    if (r < 0.0)
      return path + ":" + std::to_string(number) + ": negative radius " + line.substr(comma + 1);
    if (!points.empty() && !(z * 1e-3 > points.back().z)) {
      return path + ":" + std::to_string(number) + ": z must increase from row to row (" +
             line.substr(0, comma) + " mm after " + std::to_string(points.back().z * 1e3) + " mm)";
    }
    if (points.size() >= sim::ProfileShape::kMaxPoints) {
      return path + ":" + std::to_string(number) + ": more than " +
             std::to_string(sim::ProfileShape::kMaxPoints) + " profile points";
    }
    points.push_back({z * 1e-3, r * 1e-3});
    lines.push_back(number);
  }
  if (points.size() < 2) return path + ": a profile needs at least two 'z_mm,r_mm' rows";
  if (std::abs(points.front().z) > 1e-9) {
    return path + ":" + std::to_string(lines.front()) + ": the profile's base must be at z = 0";
  }
  std::size_t bad = 0;
  if (shape.Set(points.data(), points.size(), &bad) != Status::kOk) {
    const long at = bad < lines.size() ? lines[bad] : lines.back();
    return path + ":" + std::to_string(at) + ": not a valid profile (every radius zero?)";
  }
  return "";
}

}  // namespace tactus::host
