// The host twin of the firmware-in-the-loop image: the same run (hal/harness/fil_run.h) built
// for the host, and the equivalence check against the M7's output.
//
//   fil_host [object=NAME] [seed=N] [planes=N] [steps=N]                 prints the run's lines
//   fil_host [object=NAME] [seed=N] [planes=N] [steps=N] --compare FILE  compares them with FILE
//   (the
//       M7 image's output; its P and M lines, which only the target writes, are skipped)
//
// Equivalence: T and E lines identical, C lines at the same step with every value within
// 1e-9 relative (|a - b| <= 1e-9 max(|a|, |b|, 1)). Exit: 0 equivalent (or printed),
// 1 different (the first difference is printed), 2 bad usage or an unreadable file.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hal/harness/fil_run.h"

namespace {

class Collect final : public tactus::harness::FilSink {
 public:
  void Line(const char* text, std::size_t length) override {
    lines.emplace_back(text, length - 1);  // without the '\n'
  }
  std::vector<std::string> lines;
};

std::vector<std::string> Split(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

bool HexDouble(const std::string& text, double& value) {
  if (text.size() != 16) return false;
  std::uint64_t bits = 0;
  for (char c : text) {
    bits <<= 4;
    if (c >= '0' && c <= '9') {
      bits |= static_cast<std::uint64_t>(c - '0');
    } else if (c >= 'a' && c <= 'f') {
      bits |= static_cast<std::uint64_t>(c - 'a' + 10);
    } else {
      return false;
    }
  }
  std::memcpy(&value, &bits, sizeof value);
  return true;
}

// Empty when equivalent, else why not.
std::string CompareLine(const std::string& host, const std::string& target, double& worst) {
  if (host == target) return "";
  const std::vector<std::string> a = Split(host), b = Split(target);
  if (a.size() != b.size() || a.empty() || a[0] != "C" || b[0] != "C" || a[1] != b[1]) {
    return "differs";
  }
  for (std::size_t i = 2; i < a.size(); ++i) {
    double x = 0.0, y = 0.0;
    if (!HexDouble(a[i], x) || !HexDouble(b[i], y)) return "malformed value";
    const double scale = std::fmax(1.0, std::fmax(std::fabs(x), std::fabs(y)));
    const double rel = std::fabs(x - y) / scale;
    if (!(rel <= 1e-9)) {
      char why[80];
      std::snprintf(why, sizeof why, "value %zu differs by %.3g relative", i - 1, rel);
      return why;
    }
    worst = std::fmax(worst, rel);
  }
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  tactus::harness::FilOptions options;
  std::string compare;
  std::string object = "bottle";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--compare" && i + 1 < argc) {
      compare = argv[++i];
    } else if (a.rfind("object=", 0) == 0) {
      object = a.substr(7);
    } else if (a.rfind("seed=", 0) == 0) {
      options.seed = std::stoull(a.substr(5));
    } else if (a.rfind("steps=", 0) == 0) {
      options.max_steps = std::stoull(a.substr(6));
    } else if (a.rfind("planes=", 0) == 0) {
      options.planes = static_cast<std::uint32_t>(std::stoul(a.substr(7)));
    } else {
      std::fprintf(stderr, "fil_host: bad argument '%s'\n", a.c_str());
      return 2;
    }
  }
  options.object = object.c_str();
  Collect host;
  if (tactus::harness::RunFil(options, host) != tactus::Status::kOk) {
    std::fprintf(stderr, "fil_host: the run could not start (object '%s')\n", object.c_str());
    return 2;
  }
  if (compare.empty()) {
    for (const std::string& l : host.lines) std::printf("%s\n", l.c_str());
    return 0;
  }
  std::ifstream in(compare);
  if (!in) {
    std::fprintf(stderr, "fil_host: cannot read '%s'\n", compare.c_str());
    return 2;
  }
  std::vector<std::string> target;
  for (std::string l; std::getline(in, l);) {
    if (!l.empty() && (l[0] == 'T' || l[0] == 'C' || l[0] == 'E')) target.push_back(l);
  }
  double worst = 0.0;
  std::size_t transitions = 0, contacts = 0;
  for (std::size_t i = 0; i < host.lines.size() || i < target.size(); ++i) {
    if (i >= host.lines.size() || i >= target.size()) {
      std::fprintf(stderr, "fil_host: line %zu: %s has no counterpart\n", i + 1,
                   i >= target.size() ? "the host's" : "the target's");
      return 1;
    }
    const std::string why = CompareLine(host.lines[i], target[i], worst);
    if (!why.empty()) {
      std::fprintf(stderr, "fil_host: line %zu %s:\n  host   %s\n  target %s\n", i + 1, why.c_str(),
                   host.lines[i].c_str(), target[i].c_str());
      return 1;
    }
    if (host.lines[i][0] == 'T') ++transitions;
    if (host.lines[i][0] == 'C') ++contacts;
  }
  std::printf(
      "fil_host: equivalent: %zu transitions, %zu contacts, largest relative difference %.3g\n",
      transitions, contacts, worst);
  return 0;
}
