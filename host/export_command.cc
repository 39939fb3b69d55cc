// tactus export: a run's model mesh in the format asked for (docs/host.md).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include "host/cli_args.h"
#include "host/commands.h"
#include "host/model/export.h"

namespace tactus::host {

const char* const kExportHelp =
    "Writes a run folder's model mesh (its model.ply, as tactus explore or replay wrote it) as "
    "one file in the format asked for, through Assimp: stl (binary, a normal per facet), obj, "
    "ply (binary, vertex normals) or glb (glTF 2.0 binary), millimetres, world frame. Exit: 0 "
    "written, 2 bad usage or input.";

int ExportCommand(int argc, char** argv) {
  std::string run_dir, format = "stl", out;
  CLI::App app{kExportHelp, "tactus export"};
  app.add_option("RUN_DIR", run_dir, "the run folder")->required();
  app.add_option("--format", format, "stl, obj, ply or glb (gltf)")->capture_default_str();
  app.add_option("--out", out, "the file to write (default RUN_DIR/model.<format>)");
  if (const int rc = cli::Parse(app, argc, argv, "export"); rc >= 0) return rc;
  model::MeshFormat f = model::MeshFormat::kStl;
  if (!model::ParseMeshFormat(format, f))
    return cli::Fail("export", "unknown format '" + format + "' (stl, obj, ply or glb)");
  if (out.empty()) out = run_dir + "/model" + model::Extension(f);
  model::TriMesh mesh;
  std::string problem = model::ImportMesh(run_dir + "/model.ply", mesh);
  if (!problem.empty()) return cli::Fail("export", problem);
  // model.ply is in millimetres; the exporter takes metres.
  for (Vec3& v : mesh.vertices) v *= 1e-3;
  std::string bytes;
  problem = model::ExportMesh(mesh, f, bytes);
  if (!problem.empty()) return cli::Fail("export", problem);
  const std::string partial = out + ".partial";
  {
    std::ofstream file(partial, std::ios::binary);
    if (!(file << bytes) || !file.flush()) {
      std::remove(partial.c_str());
      return cli::Fail("export", "cannot write '" + out + "'");
    }
  }
  if (std::rename(partial.c_str(), out.c_str()) != 0) {
    std::remove(partial.c_str());
    return cli::Fail("export", "cannot write '" + out + "'");
  }
  std::cerr << "tactus export: " << mesh.faces.size() << " triangles to " << out << "\n";
  return 0;
}

}  // namespace tactus::host
