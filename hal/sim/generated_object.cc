#include "hal/sim/generated_object.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <vector>

#include "hal/sim/scene_check.h"

namespace tactus::sim {

double LowestZ(const IndexedMesh& mesh) {
  double z = std::numeric_limits<double>::infinity();
  for (const Vec3& v : mesh.vertices) z = std::min(z, v.z());
  return z;
}

int FloatingParts(const IndexedMesh& mesh, double clearance) {
  std::vector<std::uint32_t> parent(mesh.vertices.size());
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (const auto& f : mesh.faces) {
    const std::uint32_t a = find(f[0]);
    parent[find(f[1])] = a;
    parent[find(f[2])] = a;
  }
  std::vector<double> lowest(mesh.vertices.size(), std::numeric_limits<double>::infinity());
  for (std::uint32_t v = 0; v < mesh.vertices.size(); ++v) {
    double& z = lowest[find(v)];
    z = std::min(z, mesh.vertices[v].z());
  }
  int floating = 0;
  for (std::uint32_t v = 0; v < mesh.vertices.size(); ++v)
    if (find(v) == v && lowest[v] > clearance) ++floating;
  return floating;
}

std::string MakeGeneratedObject(std::uint64_t seed, const ShapeFamily* family,
                                const GeneratorLimits& limits, GeneratedObject& out, double cell) {
  SolidMeshOptions options;
  options.cell = cell;
  for (std::uint64_t k = 0; k < 8; ++k) {
    const std::uint64_t drawn = seed + k * kRetryStride;
    const Status s = family != nullptr ? GenerateShape(drawn, *family, limits, out.shape)
                                       : GenerateShape(drawn, limits, out.shape);
    if (s != Status::kOk) return "the generator refused seed " + std::to_string(seed);
    std::string problem = MeshSolid(out.shape.solid, options, out.mesh);
    if (!problem.empty()) return problem;
    // A part floating over the table, or a cut that took the whole foot away (the rig
    // refuses an object whose lowest point is above the table's tolerance: 2 blobs of the
    // 10,000 property runs did not start), is drawn again.
    if (FloatingParts(out.mesh, 2.0 * cell) > 0 ||
        LowestZ(out.mesh) > SceneLimits{}.table_tolerance)
      continue;
    out.drawn_seed = drawn;
    problem = out.truth.SetTriangles(
        out.mesh.Triangles(), std::string("generated ") + FamilyName(out.shape.family) + " (seed " +
                                  std::to_string(seed) + ")");
    return problem;
  }
  return "seed " + std::to_string(seed) + ": every draw left a part floating over the table";
}

}  // namespace tactus::sim
