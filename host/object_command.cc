// tactus object: writes a built-in or profile object of the rig as a closed binary STL, to
// look at the ground truth or to feed it back as an STL object.
#include <cstdlib>
#include <iostream>
#include <string>

#include "hal/sim/objects.h"
#include "host/commands.h"
#include "host/object_files.h"

namespace tactus::host {

const char* const kObjectUsage =
    "usage: tactus object NAME|PROFILE.csv --stl FILE [--segments N]\n"
    "\n"
    "object   writes a solid-of-revolution object of the rig (bottle, cylinder, cone, or a\n"
    "         profile CSV) as a closed binary STL in millimetres, N segments around (default\n"
    "         128, 3-4096).\n"
    "Exit: 0 written, 2 bad usage or input.\n";

int ObjectCommand(int argc, char** argv) {
  auto fail = [](const std::string& m) {
    std::cerr << "tactus object: " << m << "\n";
    return 2;
  };
  std::string name, stl;
  int segments = 128;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::cout << kObjectUsage;
      return 0;
    } else if (a == "--stl" && i + 1 < argc) {
      stl = argv[++i];
    } else if (a == "--segments" && i + 1 < argc) {
      char* end = nullptr;
      const long n = std::strtol(argv[++i], &end, 10);
      if (*end != '\0' || n < 3 || n > 4096) return fail("--segments wants an integer in 3..4096");
      segments = static_cast<int>(n);
    } else if (!a.empty() && a[0] != '-' && name.empty()) {
      name = a;
    } else {
      return fail("unexpected '" + a + "'\n" + kObjectUsage);
    }
  }
  if (name.empty() || stl.empty())
    return fail(std::string("needs an object and --stl FILE\n") + kObjectUsage);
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
