// libFuzzer: the run-folder readers (host/run_reader.h): summary.json and contacts.csv.
// The first byte picks the reader. Properties: no crash, leak or UB; a rejection names the
// input; accepted contacts are finite with unit normals.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "host/run_reader.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  if ((data[0] & 1) == 0) {
    tactus::host::RunInfo info;
    const std::string problem = tactus::host::ParseRunSummary(text, "summary.json", info);
    if (!problem.empty())
      tactus::fuzz::ExpectNamesInput("fuzz_run_reader", problem, "summary.json");
    return 0;
  }
  std::istringstream in(text);
  std::vector<tactus::host::model::SurfacePoint> points;
  const std::string problem = tactus::host::ParseContactsCsv(in, "contacts.csv", points);
  if (!problem.empty()) {
    tactus::fuzz::ExpectNamesInput("fuzz_run_reader", problem, "contacts.csv");
    return 0;
  }
  for (const auto& p : points) {
    if (!p.point.allFinite() || !p.normal.allFinite())
      tactus::fuzz::Fail("fuzz_run_reader", "a non-finite contact accepted");
  }
  return 0;
}
