// libFuzzer: the STL loader (binary and ASCII) behind tactus explore --object FILE.stl.
// Properties: no crash or undefined behaviour; either one message naming the input, or a
// closed mesh with a finite, positive volume and box.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "hal/sim/mesh_shape.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  tactus::sim::MeshShape mesh;
  const std::string problem =
      mesh.ParseStl(std::string(reinterpret_cast<const char*>(data), size), "input.stl");
  if (!problem.empty()) {
    tactus::fuzz::ExpectNamesInput("fuzz_stl", problem, "input.stl");
    return 0;
  }
  const tactus::sim::Bounds box = mesh.Box();
  if (mesh.triangles() < 4 || !(mesh.Volume() > 0.0) || !std::isfinite(mesh.Volume()) ||
      !box.lower.allFinite() || !box.upper.allFinite())
    tactus::fuzz::Fail("fuzz_stl", "an accepted mesh that is not a closed solid");
  return 0;
}
