// Mesh files other than STL (OBJ, PLY, glTF) read through Assimp, in a child process.
// Assimp's parsers hang or crash on some malformed files (Debian's 5.2.5 loops for ever on
// a PLY whose header is cut short: tests/fuzz/corpus/mesh/ply_header_cut, found by
// fuzz_mesh), so each file is read by a fork()ed child that is killed after kImportLimit
// and sends back only the triangles; a hang or a crash is one message naming the file.
#pragma once

#include <array>
#include <chrono>
#include <string>
#include <vector>

#include "common/math.h"

namespace tactus::host {

// What to read: a file by its path, or a file's bytes with the extension saying the format
// ("obj", "ply", "glb", "gltf": a glTF's buffers must then be inside it).
struct MeshSource {
  std::string path;
  std::string bytes;
  std::string extension;
};

inline constexpr std::chrono::seconds kImportLimit{20};

// Every triangle of every mesh of the file, the nodes' transforms applied and polygons
// triangulated (points and lines left out), in metres from the file's millimetres.
// "" or one message naming `name`.
std::string ImportMesh(const MeshSource& source, const std::string& name,
                       std::vector<std::array<Vec3, 3>>& triangles,
                       std::chrono::milliseconds limit = kImportLimit);

}  // namespace tactus::host
