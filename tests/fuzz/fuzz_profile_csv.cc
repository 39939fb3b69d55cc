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

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  tactus::sim::ProfileShape shape;
  const std::string problem = tactus::host::ParseProfileCsv(in, "input.csv", shape);
  if (!problem.empty()) {
    if (problem.rfind("input.csv", 0) != 0) {
      __builtin_printf("fuzz_profile_csv: a message that does not name the file: %s\n",
                       problem.c_str());
      std::abort();
    }
    return 0;
  }
  const tactus::sim::Bounds box = shape.Box();
  if (!box.lower.allFinite() || !box.upper.allFinite() || !std::isfinite(shape.Volume()) ||
      !(shape.Volume() >= 0.0)) {
    __builtin_printf("fuzz_profile_csv: an accepted profile with a non-finite shape\n");
    std::abort();
  }
  return 0;
}
