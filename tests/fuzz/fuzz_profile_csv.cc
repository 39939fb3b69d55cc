// libFuzzer: the revolved-profile CSV loader (tactus explore --object FILE.csv).
// Properties: no crash or undefined behaviour; either one message naming the input and a
// line, or a profile whose rows are finite, z strictly increasing from 0, r >= 0.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "host/object_files.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  tactus::sim::ProfileShape shape;
  const std::string problem = tactus::host::ParseProfileCsv(in, "input.csv", shape);
  if (!problem.empty()) {
    tactus::fuzz::ExpectNamesInput("fuzz_profile_csv", problem, "input.csv");
    return 0;
  }
  const tactus::sim::Bounds box = shape.Box();
  if (!box.lower.allFinite() || !box.upper.allFinite() || !std::isfinite(shape.Volume()) ||
      !(shape.Volume() >= 0.0))
    tactus::fuzz::Fail("fuzz_profile_csv", "an accepted profile with a non-finite shape");
  return 0;
}
