// Model export through Assimp: STL (binary), OBJ, PLY and glTF 2.0 (binary .glb), in
// millimetres, to memory (the run folder writes them all or none).
#pragma once

#include <string>

#include "host/model/mesh.h"

namespace tactus::host::model {

enum class MeshFormat { kStl, kObj, kPly, kGlb };

// The file name's extension for each format (".stl", ".obj", ".ply", ".glb").
const char* Extension(MeshFormat format);
// Parses "stl", "obj", "ply", "glb" (or "gltf"); false for anything else.
bool ParseMeshFormat(const std::string& name, MeshFormat& format);

// The mesh (metres) as the bytes of one file in `format`, millimetres, with vertex
// normals. "" or the exporter's problem.
std::string ExportMesh(const TriMesh& mesh, MeshFormat format, std::string& bytes);

// Reads a mesh file back through Assimp (any format it knows), in the file's units.
// "" or the importer's problem. For tests and `tactus export --check`.
std::string ImportMesh(const std::string& path, TriMesh& mesh);

}  // namespace tactus::host::model
