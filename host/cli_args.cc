#include "host/cli_args.h"

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>

namespace tactus::host::cli {

int Parse(CLI::App& app, int argc, char** argv, const char* command) {
  try {
    app.parse(argc - 1, argv + 1);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::ParseError& e) {
    std::cerr << "tactus " << command << ": " << e.what() << " (tactus " << command << " --help)\n";
    return 2;
  }
  return -1;
}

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
