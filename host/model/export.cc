#include "host/model/export.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <array>
#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <map>
#include <memory>

namespace tactus::host::model {
namespace {

const char* AssimpId(MeshFormat format) {
  switch (format) {
    case MeshFormat::kStl:
      return "stlb";
    case MeshFormat::kObj:
      return "objnomtl";
    case MeshFormat::kPly:
      return "plyb";
    case MeshFormat::kGlb:
      return "glb2";
  }
  return "stlb";
}

aiVector3D Ai(const Vec3& v) {
  return aiVector3D(static_cast<ai_real>(v.x()), static_cast<ai_real>(v.y()),
                    static_cast<ai_real>(v.z()));
}

// An aiScene of one mesh under the root node, in millimetres. aiScene's destructor frees
// what it owns, so every array is allocated with new[] as it expects. `flat`: every face
// with its own three vertices carrying the face's normal (STL stores one normal per facet,
// and Assimp's STL exporter writes the mean of the vertex normals there).
std::unique_ptr<aiScene> MakeScene(const TriMesh& mesh, bool flat) {
  auto scene = std::make_unique<aiScene>();
  scene->mRootNode = new aiNode("tactus_model");
  scene->mRootNode->mNumMeshes = 1;
  scene->mRootNode->mMeshes = new unsigned int[1]{0};
  scene->mNumMaterials = 1;
  scene->mMaterials = new aiMaterial* [1] { new aiMaterial() };
  scene->mNumMeshes = 1;
  auto* m = new aiMesh();
  scene->mMeshes = new aiMesh* [1] { m };
  m->mName = "tactus_model";
  m->mMaterialIndex = 0;
  m->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  const auto nf = static_cast<unsigned int>(mesh.faces.size());
  const auto nv = flat ? 3 * nf : static_cast<unsigned int>(mesh.vertices.size());
  m->mNumVertices = nv;
  m->mVertices = new aiVector3D[nv];
  m->mNormals = new aiVector3D[nv];
  m->mNumFaces = nf;
  m->mFaces = new aiFace[nf];
  if (flat) {
    for (unsigned int f = 0; f < nf; ++f) {
      const auto t = mesh.Triangle(f);
      const Vec3 n = (t[1] - t[0]).cross(t[2] - t[0]).normalized();
      for (unsigned int k = 0; k < 3; ++k) {
        m->mVertices[3 * f + k] = Ai(t[k] * 1e3);
        m->mNormals[3 * f + k] = Ai(n);
      }
      m->mFaces[f].mNumIndices = 3;
      m->mFaces[f].mIndices = new unsigned int[3]{3 * f, 3 * f + 1, 3 * f + 2};
    }
    return scene;
  }
  const std::vector<Vec3> normals = mesh.VertexNormals();
  for (unsigned int i = 0; i < nv; ++i) {
    m->mVertices[i] = Ai(mesh.vertices[i] * 1e3);
    m->mNormals[i] = Ai(normals[i]);
  }
  for (unsigned int f = 0; f < nf; ++f) {
    m->mFaces[f].mNumIndices = 3;
    m->mFaces[f].mIndices =
        new unsigned int[3]{mesh.faces[f][0], mesh.faces[f][1], mesh.faces[f][2]};
  }
  return scene;
}

}  // namespace

const char* Extension(MeshFormat format) {
  switch (format) {
    case MeshFormat::kStl:
      return ".stl";
    case MeshFormat::kObj:
      return ".obj";
    case MeshFormat::kPly:
      return ".ply";
    case MeshFormat::kGlb:
      return ".glb";
  }
  return "";
}

bool ParseMeshFormat(const std::string& name, MeshFormat& format) {
  if (name == "stl") {
    format = MeshFormat::kStl;
  } else if (name == "obj") {
    format = MeshFormat::kObj;
  } else if (name == "ply") {
    format = MeshFormat::kPly;
  } else if (name == "glb" || name == "gltf") {
    format = MeshFormat::kGlb;
  } else {
    return false;
  }
  return true;
}

std::string ExportMesh(const TriMesh& mesh, MeshFormat format, std::string& bytes) {
  if (mesh.faces.empty()) return "the mesh is empty";
  const std::unique_ptr<aiScene> scene = MakeScene(mesh, format == MeshFormat::kStl);
  Assimp::Exporter exporter;
  const aiExportDataBlob* blob = exporter.ExportToBlob(scene.get(), AssimpId(format));
  if (blob == nullptr) {
    return std::string("Assimp could not export ") + AssimpId(format) + ": " +
           exporter.GetErrorString();
  }
  bytes.assign(static_cast<const char*>(blob->data), blob->size);
  return "";
}

std::string ImportMesh(const std::string& path, TriMesh& mesh) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate);
  if (scene == nullptr) return path + ": " + importer.GetErrorString();
  // Vertices are merged by position here (Assimp's join also compares normals, and an
  // STL's facets each carry their own).
  mesh = TriMesh{};
  std::map<std::array<float, 3>, std::uint32_t> index;
  for (unsigned int k = 0; k < scene->mNumMeshes; ++k) {
    const aiMesh* m = scene->mMeshes[k];
    std::vector<std::uint32_t> merged(m->mNumVertices);
    for (unsigned int i = 0; i < m->mNumVertices; ++i) {
      const aiVector3D& v = m->mVertices[i];
      const auto [it, added] = index.emplace(std::array<float, 3>{v.x, v.y, v.z},
                                             static_cast<std::uint32_t>(mesh.vertices.size()));
      if (added) {
        mesh.vertices.emplace_back(static_cast<double>(v.x), static_cast<double>(v.y),
                                   static_cast<double>(v.z));
      }
      merged[i] = it->second;
    }
    for (unsigned int f = 0; f < m->mNumFaces; ++f) {
      const aiFace& face = m->mFaces[f];
      if (face.mNumIndices != 3) continue;
      mesh.faces.push_back(
          {merged[face.mIndices[0]], merged[face.mIndices[1]], merged[face.mIndices[2]]});
    }
  }
  return "";
}

}  // namespace tactus::host::model
