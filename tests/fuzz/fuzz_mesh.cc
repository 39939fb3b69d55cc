// libFuzzer: the OBJ, PLY and glTF reader (host/mesh_import.h: Assimp's parsers in a child
// process, killed after 1 s here) and the mesh's checks and repair after it, behind tactus
// explore --object FILE.obj|.ply|.glb|.gltf. The first byte picks the format, the rest is
// the file.
// Properties: no crash, hang or undefined behaviour here (the child's are its own: they
// come back as one message); either one message naming the input, or a closed mesh with a
// finite, positive volume and box.
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "hal/sim/mesh_shape.h"
#include "host/mesh_import.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const char* const kFormats[] = {"obj", "ply", "glb", "gltf"};
  const std::string extension = kFormats[data[0] % 4];
  const std::string name = "input." + extension;
  const tactus::host::MeshSource source{
      "", std::string(reinterpret_cast<const char*>(data) + 1, size - 1), extension};
  std::vector<std::array<tactus::Vec3, 3>> triangles;
  std::string problem =
      tactus::host::ImportMesh(source, name, triangles, std::chrono::milliseconds(1000));
  tactus::sim::MeshShape mesh;
  if (problem.empty()) problem = mesh.SetTriangles(triangles, name);
  if (!problem.empty()) {
    tactus::fuzz::ExpectNamesInput("fuzz_mesh", problem, name);
    return 0;
  }
  const tactus::sim::Bounds box = mesh.Box();
  if (mesh.triangles() < 4 || !(mesh.Volume() > 0.0) || !std::isfinite(mesh.Volume()) ||
      !box.lower.allFinite() || !box.upper.allFinite())
    tactus::fuzz::Fail("fuzz_mesh", "an accepted mesh that is not a closed solid");
  return 0;
}
