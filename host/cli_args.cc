#include "host/cli_args.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>

namespace tactus::host::cli {

int Fail(const char* command, const std::string& message) {
  std::cerr << "tactus " << command << ": " << message << "\n";
  return 2;
}

bool ParseDouble(const std::string& text, double& value) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || errno != 0 || !std::isfinite(v)) return false;
  value = v;
  return true;
}

bool ParseLong(const std::string& text, long lo, long hi, long& value) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno != 0 || v < lo || v > hi) return false;
  value = v;
  return true;
}

bool ParseDoubles(const std::string& text, std::vector<double>& values) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, ',')) {
    double d = 0.0;
    if (!ParseDouble(part, d)) return false;
    out.push_back(d);
  }
  if (out.empty() || (!text.empty() && text.back() == ',')) return false;
  values = out;
  return true;
}

}  // namespace tactus::host::cli
