// Mesh files through Assimp in a child process (host/mesh_import.h): the triangles come
// back in metres; a file Assimp hangs on is cut off at the limit with one message.
#include "host/mesh_import.h"

#include <gtest/gtest.h>

#include <chrono>

namespace tactus::host {
namespace {

TEST(MeshImport, AnObjComesBackAsItsTrianglesInMetres) {
  const std::string obj =
      "v 0 0 0\nv 10 0 0\nv 0 10 0\nv 0 0 10\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  std::vector<std::array<Vec3, 3>> triangles;
  ASSERT_EQ(ImportMesh({"", obj, "obj"}, "tetra.obj", triangles), "");
  ASSERT_EQ(triangles.size(), 4u);
  EXPECT_NEAR((triangles[0][1] - triangles[0][0]).norm(), 0.010, 1e-12);
}

TEST(MeshImport, AFileTheReaderHangsOnIsCutOffWithOneMessage) {
  // Assimp 5.2.5's PLY reader loops for ever on a header cut short (found by fuzz_mesh).
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nelement fac10\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  std::vector<std::array<Vec3, 3>> triangles;
  const auto start = std::chrono::steady_clock::now();
  const std::string problem =
      ImportMesh({"", ply, "ply"}, "cut.ply", triangles, std::chrono::milliseconds(500));
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
  EXPECT_EQ(problem.rfind("cut.ply: ", 0), 0u) << problem;
  EXPECT_TRUE(triangles.empty());
}

TEST(MeshImport, NotAMeshIsOneMessageNamingTheInput) {
  std::vector<std::array<Vec3, 3>> triangles;
  const std::string problem = ImportMesh({"", "hello", "obj"}, "x.obj", triangles);
  EXPECT_EQ(problem.rfind("x.obj: ", 0), 0u) << problem;
  EXPECT_EQ(ImportMesh({"", "", "obj"}, "y.obj", triangles), "y.obj: empty");
  EXPECT_EQ(ImportMesh({"/nonexistent/z.ply", "", ""}, "/nonexistent/z.ply", triangles)
                .rfind("/nonexistent/z.ply: ", 0),
            0u);
}

}  // namespace
}  // namespace tactus::host
