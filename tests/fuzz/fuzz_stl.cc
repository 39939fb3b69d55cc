// libFuzzer: the STL loader (binary and ASCII) behind tactus explore --object FILE.stl.
// Properties: no crash or undefined behaviour; either one message naming the input, or a
// closed mesh with a finite, positive volume and box.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "hal/sim/mesh_shape.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  tactus::sim::MeshShape mesh;
  const std::string problem =
      mesh.ParseStl(std::string(reinterpret_cast<const char*>(data), size), "input.stl");
  if (!problem.empty()) {
    if (problem.rfind("input.stl", 0) != 0) {
      __builtin_printf("fuzz_stl: a message that does not name the file: %s\n", problem.c_str());
      std::abort();
    }
    return 0;
  }
  const tactus::sim::Bounds box = mesh.Box();
  if (mesh.triangles() < 4 || !(mesh.Volume() > 0.0) || !std::isfinite(mesh.Volume()) ||
      !box.lower.allFinite() || !box.upper.allFinite()) {
    __builtin_printf("fuzz_stl: an accepted mesh that is not a closed solid\n");
    std::abort();
  }
  return 0;
}
