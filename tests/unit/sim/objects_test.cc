// The rig's objects (signed distance, normals, volumes, bad profiles) and its contact
// physics (steady penetration against the stiffness, the friction cone, the shaft).
#include "hal/sim/objects.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "hal/sim/contact_physics.h"
#include "hal/sim/mesh_shape.h"
#include "host/object_files.h"

namespace tactus::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(Objects, ProfileCylinderMatchesTheAnalyticDistance) {
  ProfileShape cylinder;
  const ProfilePoint points[] = {{0.0, 0.035}, {0.120, 0.035}};
  ASSERT_EQ(cylinder.Set(points, 2), Status::kOk);
  const SurfaceQuery side = cylinder.Query(Vec3(0.05, 0.0, 0.06));
  EXPECT_NEAR(side.distance, 0.015, 1e-12);
  EXPECT_NEAR(side.normal.x(), 1.0, 1e-12);
  const SurfaceQuery inside = cylinder.Query(Vec3(0.0, 0.030, 0.06));
  EXPECT_NEAR(inside.distance, -0.005, 1e-12);
  EXPECT_NEAR(inside.normal.y(), 1.0, 1e-12);
  const SurfaceQuery above = cylinder.Query(Vec3(0.01, 0.0, 0.130));
  EXPECT_NEAR(above.distance, 0.010, 1e-12);
  EXPECT_NEAR(above.normal.z(), 1.0, 1e-12);
  EXPECT_NEAR(cylinder.Volume(), kPi * 0.035 * 0.035 * 0.120, 1e-12);
}

TEST(Objects, BuiltinsHaveTheirDocumentedSize) {
  BuiltinObjects objects;
  for (std::size_t i = 0; BuiltinObjects::Name(i) != nullptr; ++i) {
    EXPECT_NE(objects.Find(BuiltinObjects::Name(i)), nullptr) << BuiltinObjects::Name(i);
  }
  EXPECT_EQ(objects.Find("teapot"), nullptr);
  const Shape* bottle = objects.Find("bottle");
  // A 500 ml bottle, 65 mm across the body, 197 mm tall, 29 mm across the cap.
  EXPECT_NEAR(bottle->Volume() * 1e6, 500.0, 25.0);
  EXPECT_NEAR(bottle->SectionRadius(0.060), 0.0325, 1e-9);
  EXPECT_NEAR(bottle->SectionRadius(0.190), 0.0145, 1e-9);
  EXPECT_NEAR(bottle->Box().upper.z(), 0.197, 1e-9);
  EXPECT_NEAR(bottle->Query(Vec3(0.0, 0.0, 0.200)).distance, 0.003, 1e-9);
  const Shape* box = objects.Find("rounded_box");
  EXPECT_NEAR(box->Query(Vec3(0.050, 0.0, 0.050)).distance, 0.010, 1e-12);
  // Past a rounded corner the distance is to the rounding's arc.
  const Vec3 corner(0.040 - 0.008, 0.030 - 0.008, 0.100 - 0.008);
  const Vec3 out = corner + (0.008 + 0.005) * Vec3(1, 1, 1).normalized();
  EXPECT_NEAR(box->Query(out).distance, 0.005, 1e-9);
  const Shape* cone = objects.Find("cone");
  EXPECT_NEAR(cone->Volume(), kPi * 0.040 * 0.040 * 0.090 / 3.0, 1e-12);
}

TEST(Objects, NormalsAreDistanceGradients) {
  BuiltinObjects objects;
  const Shape* bottle = objects.Find("bottle");
  const double h = 1e-7;
  for (const Vec3& p : {Vec3(0.04, 0.01, 0.05), Vec3(0.02, -0.02, 0.15), Vec3(0.0, 0.017, 0.19),
                        Vec3(0.01, 0.0, 0.20)}) {
    const SurfaceQuery q = bottle->Query(p);
    Vec3 gradient;
    for (int i = 0; i < 3; ++i) {
      Vec3 d = Vec3::Zero();
      d(i) = h;
      gradient(i) = (bottle->Query(p + d).distance - bottle->Query(p - d).distance) / (2 * h);
    }
    EXPECT_LT((gradient - q.normal).norm(), 1e-5) << p.transpose();
  }
}

TEST(Objects, BadProfilesAreRefusedWithTheirIndex) {
  ProfileShape shape;
  std::size_t bad = 99;
  const ProfilePoint decreasing[] = {{0.0, 0.01}, {0.02, 0.01}, {0.01, 0.01}};
  EXPECT_EQ(shape.Set(decreasing, 3, &bad), Status::kInvalidArgument);
  EXPECT_EQ(bad, 2u);
  const ProfilePoint negative[] = {{0.0, 0.01}, {0.02, -0.01}};
  EXPECT_EQ(shape.Set(negative, 2, &bad), Status::kInvalidArgument);
  EXPECT_EQ(bad, 1u);
  const ProfilePoint one[] = {{0.0, 0.01}};
  EXPECT_EQ(shape.Set(one, 1, &bad), Status::kInvalidArgument);
}

std::string WriteFile(const std::string& name, const std::string& text) {
  std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(Objects, ProfileCsvErrorsNameFileAndLine) {
  ProfileShape shape;
  EXPECT_EQ(host::LoadProfileCsv(WriteFile("ok.csv", "z_mm,r_mm\n0,20\n50,20\n80,10\n"), shape),
            "");
  EXPECT_NEAR(shape.SectionRadius(0.065), 0.015, 1e-12);
  const std::string p1 = WriteFile("dec.csv", "z_mm,r_mm\n0,20\n50,20\n40,10\n");
  EXPECT_EQ(host::LoadProfileCsv(p1, shape).rfind(p1 + ":4: z must increase", 0), 0u);
  const std::string p2 = WriteFile("neg.csv", "0,20\n50,-3\n");
  EXPECT_EQ(host::LoadProfileCsv(p2, shape).rfind(p2 + ":2: negative radius", 0), 0u);
  // Found by fuzzing: a radius of 4e66 mm was accepted and the volume overflowed.
  const std::string p2b = WriteFile("huge.csv", "0,20\n50,4e66\n");
  EXPECT_EQ(host::LoadProfileCsv(p2b, shape).rfind(p2b + ":2: beyond 10000 mm", 0), 0u);
  const std::string p3 = WriteFile("junk.csv", "z_mm,r_mm\n0,20\n50,abc\n");
  EXPECT_EQ(host::LoadProfileCsv(p3, shape).rfind(p3 + ":3: expected two numbers", 0), 0u);
  const std::string p4 = WriteFile("empty.csv", "");
  EXPECT_NE(host::LoadProfileCsv(p4, shape).find("at least two"), std::string::npos);
  const std::string p5 = WriteFile("base.csv", "5,20\n50,20\n");
  EXPECT_NE(host::LoadProfileCsv(p5, shape).find("base must be at z = 0"), std::string::npos);
  EXPECT_EQ(host::LoadProfileCsv("/no/such/file.csv", shape), "cannot open '/no/such/file.csv'");
  // Untouched after the failures.
  EXPECT_NEAR(shape.SectionRadius(0.065), 0.015, 1e-12);
}

ProfileShape Cylinder() {
  ProfileShape c;
  const ProfilePoint points[] = {{0.0, 0.035}, {0.120, 0.035}};
  EXPECT_EQ(c.Set(points, 2), Status::kOk);
  return c;
}

TEST(Mesh, RevolvedCylinderMatchesTheProfile) {
  const ProfileShape cylinder = Cylinder();
  const auto triangles = host::RevolveProfile(cylinder, 256);
  const std::string path = ::testing::TempDir() + "cylinder.stl";
  ASSERT_EQ(host::WriteBinaryStl(path, triangles), "");
  MeshShape mesh;
  ASSERT_EQ(mesh.LoadStl(path), "");
  EXPECT_EQ(mesh.triangles(), triangles.size());
  // A 256-gon's area is 0.01 % below the circle's.
  EXPECT_NEAR(mesh.Volume() / cylinder.Volume(), 1.0, 2e-4);
  for (const Vec3& p : {Vec3(0.05, 0.0, 0.06), Vec3(0.0, 0.03, 0.06), Vec3(0.01, 0.01, 0.13),
                        Vec3(-0.02, 0.01, -0.01), Vec3(0.04, 0.0, 0.125)}) {
    const SurfaceQuery a = cylinder.Query(p), b = mesh.Query(p);
    EXPECT_NEAR(a.distance, b.distance, 2e-5) << p.transpose();  // float STL, 256 facets
    EXPECT_GT(a.normal.dot(b.normal), 0.999) << p.transpose();
  }
}

TEST(Mesh, BadMeshesAreRefused) {
  const auto good = host::RevolveProfile(Cylinder(), 16);
  MeshShape mesh;
  ASSERT_EQ(mesh.SetTriangles(good, "good"), "");
  auto open = good;
  open.pop_back();
  EXPECT_NE(mesh.SetTriangles(open, "open").find("not closed"), std::string::npos);
  auto doubled = good;
  doubled.push_back(good.front());
  EXPECT_NE(mesh.SetTriangles(doubled, "doubled").find("non-manifold"), std::string::npos);
  auto flipped = good;
  for (auto& t : flipped) std::swap(t[1], t[2]);
  EXPECT_NE(mesh.SetTriangles(flipped, "flipped").find("inside out"), std::string::npos);
  // A facet collapsed onto an edge leaves its neighbours open: dropping it does not close
  // the mesh, and the refusal names the repair tried.
  auto degenerate = good;
  degenerate[3][1] = degenerate[3][0];
  const std::string refused = mesh.SetTriangles(degenerate, "degenerate");
  EXPECT_NE(refused.find("not closed"), std::string::npos) << refused;
  EXPECT_NE(refused.find("1 degenerate (zero-area) facet dropped"), std::string::npos) << refused;
  // Two facets back to back: every edge twice, once each way, and no volume (the STL fuzzer
  // found one left after a repair: tests/fuzz/corpus/stl/back_to_back.stl).
  const std::array<Vec3, 3> t{Vec3(0, 0, 0), Vec3(0.01, 0, 0), Vec3(0, 0.01, 0)};
  const std::vector<std::array<Vec3, 3>> pillow{t, {t[0], t[2], t[1]}};
  const std::string flat = mesh.SetTriangles(pillow, "pillow");
  EXPECT_NE(flat.find("encloses no volume"), std::string::npos) << flat;
  // Untouched by the failures.
  EXPECT_EQ(mesh.triangles(), good.size());
}

// Meshes as CAD tools and marching cubes write them (issue 26): an edge split at a point
// that then lands on (or within a micrometre of) one end leaves two facets with a repeated
// vertex; a zero-area facet that closes a T-junction has its neighbour split. Both load,
// the same solid as before, and say what was repaired.
TEST(Mesh, DegenerateFacetsAreDroppedAndNearDuplicateVerticesWelded) {
  const auto good = host::RevolveProfile(Cylinder(), 16);
  MeshShape reference;
  ASSERT_EQ(reference.SetTriangles(good, "good"), "");
  EXPECT_EQ(reference.repair_note(), "");
  // Facet 20 (a, b, x) and the facet across its edge ab, (b, a, y), split at m.
  const std::size_t t = 20;
  const Vec3 a = good[t][0], b = good[t][1], x = good[t][2];
  std::size_t across = good.size();
  std::size_t at = 0;
  for (std::size_t u = 0; u < good.size(); ++u) {
    for (std::size_t i = 0; i < 3; ++i) {
      if (good[u][i] == b && good[u][(i + 1) % 3] == a) {
        across = u;
        at = i;
      }
    }
  }
  ASSERT_LT(across, good.size());
  const Vec3 y = good[across][(at + 2) % 3];
  // m on a: the facets (a, m, x) and (m, a, y) have a repeated vertex.
  auto split = good;
  split[t] = {a, a, x};
  split.push_back({a, b, x});
  split[across] = {b, a, y};
  split.push_back({a, a, y});
  MeshShape repaired;
  ASSERT_EQ(repaired.SetTriangles(split, "split"), "");
  EXPECT_EQ(repaired.triangles(), good.size());
  EXPECT_EQ(repaired.repairs().dropped_facets, 2u);
  EXPECT_EQ(repaired.repairs().welded_vertices, 0u);
  EXPECT_NEAR(repaired.Volume(), reference.Volume(), 1e-12);
  EXPECT_EQ(repaired.repair_note(), "split: repaired: 2 degenerate (zero-area) facets dropped");
  // One facet writes its corner a 0.3 um off (each STL facet has its own copy of a vertex):
  // open as it is, closed once welded.
  auto apart = good;
  apart[t][0] = a + Vec3(3e-7, 0.0, 0.0);
  ASSERT_EQ(repaired.SetTriangles(apart, "apart"), "");
  EXPECT_EQ(repaired.repairs().welded_vertices, 1u);
  EXPECT_EQ(repaired.repairs().dropped_facets, 0u);
  EXPECT_NEAR(repaired.Volume() / reference.Volume(), 1.0, 1e-6);
  EXPECT_EQ(repaired.repair_note(), "apart: repaired: 1 near-duplicate vertex welded");
  // 2 um off is not a near-duplicate: refused as open, the weld tried and failed.
  apart[t][0] = a + Vec3(2e-6, 0.0, 0.0);
  EXPECT_NE(repaired.SetTriangles(apart, "far").find("not closed"), std::string::npos);
  // A T-junction closed by a zero-area facet (a, b, m), m the middle of ab: the facet across
  // ab is split at m.
  const Vec3 m = 0.5 * (a + b);
  auto tee = good;
  tee[t] = {a, m, x};
  tee.push_back({m, b, x});
  tee.push_back({a, b, m});
  MeshShape mesh;
  ASSERT_EQ(mesh.SetTriangles(tee, "tee"), "");
  EXPECT_EQ(mesh.repairs().dropped_facets, 1u);
  EXPECT_EQ(mesh.repairs().split_facets, 1u);
  EXPECT_EQ(mesh.triangles(), good.size() + 2);
  EXPECT_NEAR(mesh.Volume(), reference.Volume(), 1e-12);
  for (const Vec3& p : {Vec3(0.05, 0.0, 0.06), Vec3(0.0, 0.03, 0.06), Vec3(0.01, 0.01, 0.13)}) {
    EXPECT_NEAR(mesh.Query(p).distance, reference.Query(p).distance, 1e-12) << p.transpose();
  }
  // A good mesh loaded after a repaired one says nothing.
  ASSERT_EQ(mesh.SetTriangles(good, "good"), "");
  EXPECT_EQ(mesh.repair_note(), "");
  EXPECT_EQ(mesh.repairs().dropped_facets, 0u);
}

// The same solid as OBJ and PLY (millimetres, as an STL), read through Assimp into the
// same checks: the same volume; an OBJ with its quads split and a repeated-vertex facet is
// repaired and says so; an unknown or broken file is one message naming it (issue 26).
TEST(Mesh, ObjAndPlyObjectsLoadThroughTheSameChecks) {
  const auto good = host::RevolveProfile(Cylinder(), 24);
  MeshShape reference;
  ASSERT_EQ(reference.SetTriangles(good, "good"), "");
  std::string obj, ply_vertices, ply_faces;
  for (const auto& t : good) {
    for (const Vec3& p : t) {
      const std::string xyz = std::to_string(p.x() * 1e3) + " " + std::to_string(p.y() * 1e3) +
                              " " + std::to_string(p.z() * 1e3) + "\n";
      obj += "v " + xyz;
      ply_vertices += xyz;
    }
  }
  for (std::size_t t = 0; t < good.size(); ++t) {
    obj += "f " + std::to_string(3 * t + 1) + " " + std::to_string(3 * t + 2) + " " +
           std::to_string(3 * t + 3) + "\n";
    ply_faces += "3 " + std::to_string(3 * t) + " " + std::to_string(3 * t + 1) + " " +
                 std::to_string(3 * t + 2) + "\n";
  }
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex " + std::to_string(3 * good.size()) +
      "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
      std::to_string(good.size()) + "\nproperty list uchar int vertex_indices\nend_header\n" +
      ply_vertices + ply_faces;
  for (const auto& [file, text] :
       {std::pair<std::string, std::string>{"cylinder.obj", obj}, {"cylinder.PLY", ply}}) {
    host::ObjectStore store;
    const sim::Shape* shape = nullptr;
    ASSERT_EQ(host::ResolveObject(WriteFile(file, text), store, shape), "") << file;
    ASSERT_EQ(shape, &store.mesh);
    EXPECT_EQ(store.mesh.triangles(), good.size()) << file;
    // %f keeps 1e-6 mm: the volume to 1e-6.
    EXPECT_NEAR(store.mesh.Volume() / reference.Volume(), 1.0, 1e-6) << file;
    EXPECT_EQ(store.mesh.repair_note(), "") << file;
  }
  // A facet with a repeated vertex: dropped, and said.
  const std::string with_degenerate = WriteFile("degenerate.obj", obj + "f 1 1 2\n");
  host::ObjectStore store;
  const sim::Shape* shape = nullptr;
  ASSERT_EQ(host::ResolveObject(with_degenerate, store, shape), "");
  EXPECT_EQ(store.mesh.repair_note(),
            with_degenerate + ": repaired: 1 degenerate (zero-area) facet dropped");
  // Open: refused with its reason, naming the file.
  std::string open_obj = obj.substr(0, obj.rfind("f "));
  const std::string open_file = WriteFile("open.obj", open_obj);
  const std::string refused = host::ResolveObject(open_file, store, shape);
  EXPECT_EQ(refused.rfind(open_file + ": not closed", 0), 0u) << refused;
  const std::string junk = WriteFile("junk.ply", "this is not a mesh\n");
  EXPECT_EQ(host::ResolveObject(junk, store, shape).rfind(junk + ": ", 0), 0u);
}

TEST(Mesh, StlFileErrorsNameTheFile) {
  MeshShape mesh;
  const std::string empty = WriteFile("empty.stl", "");
  EXPECT_EQ(mesh.LoadStl(empty), empty + ": empty file");
  const std::string junk = WriteFile("junk.stl", "this is not a mesh at all, just text");
  EXPECT_NE(mesh.LoadStl(junk).find("not an STL file"), std::string::npos);
  const std::string bad = WriteFile("bad.stl",
                                    "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n"
                                    "   vertex 1 0 nan\n");
  EXPECT_EQ(mesh.LoadStl(bad).rfind(bad + ":5: expected 'vertex X Y Z'", 0), 0u);
  const std::string two = WriteFile("two.stl",
                                    "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n"
                                    "   vertex 1 0 0\n  endloop\n endfacet\nendsolid x\n");
  EXPECT_EQ(mesh.LoadStl(two).rfind(two + ":6: a facet's loop needs exactly three", 0), 0u);
  // Found by fuzzing the loaders: a vertex beyond 100 m is a corrupted file.
  const std::string far = WriteFile("far.stl",
                                    "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n"
                                    "   vertex 1e9 0 0\n   vertex 0 1 0\n  endloop\n endfacet\n"
                                    "endsolid x\n");
  EXPECT_EQ(mesh.LoadStl(far), far + ": triangle 0: a vertex beyond 100 m");
  // An ASCII tetrahedron that is closed but has one face turned: non-manifold orientation.
  const std::string tet = WriteFile(
      "tet.stl",
      "solid t\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 0 10 0\nvertex 10 0 0\n"
      "endloop\nendfacet\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 10 0 0\n"
      "vertex 0 0 10\nendloop\nendfacet\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\n"
      "vertex 0 0 10\nvertex 0 10 0\nendloop\nendfacet\nfacet normal 0 0 0\nouter loop\n"
      "vertex 10 0 0\nvertex 0 10 0\nvertex 0 0 10\nendloop\nendfacet\nendsolid t\n");
  EXPECT_EQ(mesh.LoadStl(tet), "");
  EXPECT_NEAR(mesh.Volume(), 1e-6 / 6.0, 1e-15);  // a 10 mm right tetrahedron
  EXPECT_EQ(mesh.LoadStl("/no/such.stl"), "cannot open '/no/such.stl'");
}

class ContactPhysicsTest : public ::testing::Test {
 protected:
  ContactPhysicsTest() : physics(contact::ToolGeometry{}, ContactMaterial{}) {
    scene.SetObject(objects.Find("cylinder"), Iso3::Identity());
  }
  // The tool pointing down with its tip centre at `tip`.
  static Iso3 ToolAt(const Vec3& tip) {
    Iso3 pose = Iso3::Identity();
    pose.linear() = Vec3(1, -1, -1).asDiagonal();
    pose.translation() = tip - pose.linear() * contact::ToolGeometry{}.tip_centre;
    return pose;
  }
  BuiltinObjects objects;
  Scene scene;
  ContactPhysics physics;
};

TEST_F(ContactPhysicsTest, SteadyPenetrationMatchesTheStiffness) {
  const double depth = 0.0007;
  const Vec3 tip(0.035 + 0.010 - depth, 0.0, 0.060);
  for (int i = 0; i < 10; ++i) physics.Step(scene, ToolAt(tip), 0.001);
  const ContactState& s = physics.state();
  ASSERT_TRUE(s.tip.active);
  EXPECT_FALSE(s.shaft.active);
  EXPECT_NEAR(s.tip.penetration, depth, 1e-12);
  EXPECT_NEAR(s.tip.force.norm(), ContactMaterial{}.stiffness_n_per_m * depth, 1e-9);
  // The wrench at the sensor: the force, and its moment about the sensor origin.
  const Iso3 pose = ToolAt(tip);
  const Vec3 f_sensor = pose.linear().transpose() * s.tip.force;
  EXPECT_LT((s.at_sensor.force - f_sensor).norm(), 1e-12);
  const Vec3 lever = pose.inverse() * s.tip.point;
  EXPECT_LT((s.at_sensor.torque - lever.cross(f_sensor)).norm(), 1e-12);
}

TEST_F(ContactPhysicsTest, FrictionSticksThenSlidesWithinTheCone) {
  const ContactMaterial m;
  const double radius = 0.035 + 0.010 - 0.0007;
  bool slipped = false;
  for (int i = 0; i < 2000; ++i) {
    const double a = 0.03 * i * 0.001 / radius;  // 30 mm/s around the cylinder
    physics.Step(scene, ToolAt(Vec3(radius * std::cos(a), radius * std::sin(a), 0.06)), 0.001);
    const ProbeContact& c = physics.state().tip;
    ASSERT_TRUE(c.active);
    const double fn = c.force.dot(c.normal);
    const double ft = (c.force - fn * c.normal).norm();
    EXPECT_LE(ft, m.static_friction * fn * (1 + 1e-9));
    if (c.slipping) {
      slipped = true;
      EXPECT_NEAR(ft, m.kinetic_friction * fn, 1e-9);
      // Friction opposes the tip's motion (counter-clockwise here).
      const Vec3 motion(-std::sin(a), std::cos(a), 0.0);
      EXPECT_LT(c.force.dot(motion), 0.0);
    }
  }
  EXPECT_TRUE(slipped);
}

TEST_F(ContactPhysicsTest, TheShaftCollides) {
  // A 40 mm ball floating at 100 mm; the tip beside and below its equator, clear of it by
  // 1.6 mm, the shaft rising past the equator 2 mm inside the ball.
  const SphereShape ball(0.040, Vec3(0.0, 0.0, 0.100));
  Scene over;
  over.has_table = false;
  over.SetObject(&ball, Iso3::Identity());
  physics.Step(over, ToolAt(Vec3(0.042, 0.0, 0.070)), 0.001);
  const ContactState& s = physics.state();
  EXPECT_FALSE(s.tip.active);
  ASSERT_TRUE(s.shaft.active);
  EXPECT_NEAR(s.shaft.penetration, 0.002, 2e-4);  // sampled along the axis at 1 mm
  EXPECT_GT(s.shaft.force.x(), 0.0);              // pushed away from the ball
  // Far from the ball: nothing.
  physics.Step(over, ToolAt(Vec3(0.070, 0.0, 0.070)), 0.001);
  EXPECT_FALSE(physics.state().any());
}

TEST_F(ContactPhysicsTest, CachedClearancesGiveTheSameContactsAsQueryingEveryStep) {
  // In from 30 mm out at 20 mm/s, onto the cylinder, along it, and out again: the physics
  // that skips queries while a clearance lasts against one that forgets it every step.
  ContactPhysics fresh(contact::ToolGeometry{}, ContactMaterial{});
  int touching = 0;
  for (int i = 0; i < 4000; ++i) {
    const double t = i * 0.001;
    // The tip centre's distance from the axis: 30 mm clear, in to 1 mm deep by 1.55 s,
    // held there until 2.5 s, then out.
    const double touch = 0.035 + 0.010;
    double out = touch + 0.030 - 0.020 * t;
    if (t > 1.55) out = touch - 0.001;
    if (t > 2.5) out = touch - 0.001 + 0.040 * (t - 2.5);
    const double a = 0.2 * t;
    const Iso3 pose = ToolAt(Vec3(out * std::cos(a), out * std::sin(a), 0.06 - 0.01 * t));
    const ContactState& cached = physics.Step(scene, pose, 0.001);
    fresh.SceneMoved();
    const ContactState& every = fresh.Step(scene, pose, 0.001);
    ASSERT_EQ(cached.tip.active, every.tip.active) << "step " << i;
    ASSERT_EQ(cached.shaft.active, every.shaft.active) << "step " << i;
    ASSERT_EQ(cached.at_sensor.force, every.at_sensor.force) << "step " << i;
    ASSERT_EQ(cached.at_sensor.torque, every.at_sensor.torque) << "step " << i;
    if (cached.tip.active) ++touching;
  }
  EXPECT_GT(touching, 100);  // it did touch, and let go (the last steps are clear)
  EXPECT_FALSE(physics.state().tip.active);
}

}  // namespace
}  // namespace tactus::sim
