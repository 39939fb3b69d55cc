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
    "Writes a solid-of-revolution object of the rig (bottle, cylinder, cone, or a profile CSV) "
    "as a closed binary STL in millimetres. Exit: 0 written, 2 bad usage or input.";

int ObjectCommand(int argc, char** argv) {
  auto fail = [](const std::string& m) { return cli::Fail("object", m); };
  std::string name, stl;
  int segments = 128;
  CLI::App app{kObjectHelp, "tactus object"};
  app.add_option("OBJECT", name, "bottle, cylinder, cone or a profile CSV")->required();
  app.add_option("--stl", stl, "the STL file to write")->required();
  app.add_option("--segments", segments, "segments around")
      ->capture_default_str()
      ->check(CLI::Range(3, 4096));
  if (const int rc = cli::Parse(app, argc, argv, "object"); rc >= 0) return rc;
  if (name.empty() || stl.empty()) return fail("needs an object and --stl FILE");
  const sim::BuiltinObjects builtins;
  sim::ProfileShape from_file;
  const sim::ProfileShape* profile = builtins.FindProfile(name.c_str());
  if (profile == nullptr) {
    if (name.find('.') == std::string::npos && name.find('/') == std::string::npos) {
      return fail("'" + name +
                  "' is not a solid of revolution here (bottle, cylinder, cone, or a "
                  "profile CSV)");
    }
    const std::string problem = LoadProfileCsv(name, from_file);
    if (!problem.empty()) return fail(problem);
    profile = &from_file;
  }
  const auto triangles = RevolveProfile(*profile, segments);
  const std::string problem = WriteBinaryStl(stl, triangles);
  if (!problem.empty()) return fail(problem);
  std::cerr << "tactus object: " << triangles.size() << " triangles written to " << stl << "\n";
  return 0;
}

}  // namespace tactus::host
