// tactus object: writes a built-in or profile object of the rig as a closed binary STL, to
// look at the ground truth or to feed it back as an STL object.
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <iostream>
#include <string>

#include "hal/sim/objects.h"
#include "host/cli_args.h"
#include "host/commands.h"
#include "host/object_files.h"

namespace tactus::host {

const char* const kObjectHelp =
    "Writes an object of the rig as a closed binary STL in millimetres: a solid of revolution "
    "(bottle, cylinder, cone, or a profile CSV) or a generated one, generated:SEED or "
    "generated:FAMILY:SEED (families: mug, bowl, cup, bottle, egg, vase, overhang, mushroom, "
    "blob, ring, prism), the same object `tactus explore --object generated:...` touches. "
    "Exit: 0 written, 2 bad usage or input.";

namespace {

// The generated solid's primitives and operations, one line each.
void Describe(const sim::GeneratedObject& g, std::ostream& out) {
  const sim::CsgSolid& s = g.shape.solid;
  out << "family " << sim::FamilyName(g.shape.family) << ", drawn from seed " << g.drawn_seed
      << ", " << s.size() << " nodes (metres; the last is the solid, cut by the table z >= 0)\n";
  for (int i = 0; i < s.size(); ++i) {
    const sim::CsgNode& n = s.node(i);
    out << "  " << i << " " << sim::CsgKindName(n.kind);
    if (n.left >= 0) {
      out << " " << n.left << " " << n.right << "\n";
      continue;
    }
    const Eigen::AngleAxisd turn(n.rotation);
    out << " a " << n.a << " b " << n.b << " c " << n.c << " d " << n.d << " at " << n.centre.x()
        << " " << n.centre.y() << " " << n.centre.z() << " turned " << turn.angle() << " rad about "
        << turn.axis().x() << " " << turn.axis().y() << " " << turn.axis().z() << "\n";
  }
}

}  // namespace

int ObjectCommand(int argc, char** argv) {
  auto fail = [](const std::string& m) { return cli::Fail("object", m); };
  std::string name, stl;
  int segments = 128;
  double cell_mm = sim::kGeneratedCell * 1e3;
  bool describe = false;
  CLI::App app{kObjectHelp, "tactus object"};
  app.add_option("OBJECT", name,
                 "bottle, cylinder, cone, a profile CSV, or generated:[FAMILY:]SEED")
      ->required();
  app.add_option("--stl", stl, "the STL file to write")->required();
  app.add_option("--segments", segments, "segments around")
      ->capture_default_str()
      ->check(CLI::Range(3, 4096));
  app.add_option("--cell", cell_mm, "a generated object's mesh grid, mm")
      ->capture_default_str()
      ->check(CLI::Range(0.25, 10.0));
  app.add_flag("--describe", describe, "a generated object: print its primitives on stdout");
  if (const int rc = cli::Parse(app, argc, argv, "object"); rc >= 0) return rc;
  if (name.empty() || stl.empty()) return fail("needs an object and --stl FILE");
  std::uint64_t seed = 0;
  bool has_family = false;
  sim::ShapeFamily family = sim::ShapeFamily::kBlob;
  std::string problem;
  if (ParseGeneratedName(name, seed, has_family, family, problem)) {
    if (!problem.empty()) return fail(problem);
    sim::GeneratedObject g;
    problem = sim::MakeGeneratedObject(seed, has_family ? &family : nullptr, sim::GeneratorLimits{},
                                       g, cell_mm * 1e-3);
    if (!problem.empty()) return fail(problem);
    if (describe) Describe(g, std::cout);
    problem = WriteBinaryStl(stl, g.mesh.Triangles());
    if (!problem.empty()) return fail(problem);
    const sim::Bounds box = g.truth.Box();
    std::cerr << "tactus object: generated " << sim::FamilyName(g.shape.family) << " (seed " << seed
              << "), " << g.mesh.faces.size() << " triangles, " << (box.upper - box.lower).x() * 1e3
              << " x " << (box.upper - box.lower).y() * 1e3 << " x " << box.upper.z() * 1e3
              << " mm, " << g.truth.Volume() * 1e6 << " cm^3, written to " << stl << "\n";
    return 0;
  }
  const sim::BuiltinObjects builtins;
  sim::ProfileShape from_file;
  const sim::ProfileShape* profile = builtins.FindProfile(name.c_str());
  if (profile == nullptr) {
    if (name.find('.') == std::string::npos && name.find('/') == std::string::npos) {
      return fail("'" + name +
                  "' is not a solid of revolution here (bottle, cylinder, cone, or a "
                  "profile CSV) nor generated:[FAMILY:]SEED");
    }
    problem = LoadProfileCsv(name, from_file);
    if (!problem.empty()) return fail(problem);
    profile = &from_file;
  }
  const auto triangles = RevolveProfile(*profile, segments);
  problem = WriteBinaryStl(stl, triangles);
  if (!problem.empty()) return fail(problem);
  std::cerr << "tactus object: " << triangles.size() << " triangles written to " << stl << "\n";
  return 0;
}

}  // namespace tactus::host
