// Objects for the simulated rig from files: a revolved profile CSV (`z_mm,r_mm` rows,
// base at z = 0, z strictly increasing). Errors name the file and line.
#pragma once

#include <array>
#include <istream>
#include <string>
#include <vector>

#include "hal/sim/generated_object.h"
#include "hal/sim/mesh_shape.h"
#include "hal/sim/objects.h"
#include "hal/sim/profile_shape.h"

namespace tactus::host {

// Fills `shape`; returns "" or one message "file:line: problem" (shape untouched then).
std::string LoadProfileCsv(const std::string& path, sim::ProfileShape& shape);
// The same from a stream; `name` stands for the file in messages.
std::string ParseProfileCsv(std::istream& in, const std::string& name, sim::ProfileShape& shape);

// A closed triangle mesh of the solid of revolution (metres, counter-clockwise seen from
// outside): `segments` around, one ring per profile point, fans closing base and top.
std::vector<std::array<Vec3, 3>> RevolveProfile(const sim::ProfileShape& shape, int segments);

// Writes triangles (metres) as a binary STL in millimetres; "" or the problem.
std::string WriteBinaryStl(const std::string& path,
                           const std::vector<std::array<Vec3, 3>>& triangles);

// Somewhere for the object named on a command line to live: one of each kind.
struct ObjectStore {
  sim::BuiltinObjects builtins;
  sim::ProfileShape profile;
  sim::MeshShape mesh;
  sim::GeneratedObject generated;
};

// "generated:SEED" or "generated:FAMILY:SEED" (hal/sim/shape_generator.h): true and the parts
// when `name` starts with "generated:"; `problem` says what is wrong with the rest (empty when
// it is right).
bool ParseGeneratedName(const std::string& name, std::uint64_t& seed, bool& has_family,
                        sim::ShapeFamily& family, std::string& problem);

// An OBJ, PLY or glTF (.gltf, .glb) mesh through Assimp into `mesh`: every mesh of the file,
// its nodes' transforms applied, polygons triangulated, points and lines left out; in
// millimetres, z up, as an STL (and as `tactus export` writes them); then the mesh's own
// checks and repair (sim::MeshShape::SetTriangles); read in a child process that is killed
// if it hangs (host/mesh_import.h). "" or one message naming the file.
std::string LoadMeshFile(const std::string& path, sim::MeshShape& mesh);

// `name`: a built-in object, a generated one ("generated:[FAMILY:]SEED"), a profile CSV or a
// mesh file (STL, OBJ, PLY, glTF: by its extension). Sets `shape`
// (into `store`); "" or one message (an unknown name lists the built-in ones).
std::string ResolveObject(const std::string& name, ObjectStore& store, const sim::Shape*& shape);

}  // namespace tactus::host
