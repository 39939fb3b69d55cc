#include "host/mesh_import.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <assimp/Importer.hpp>
#include <cerrno>
#include <cstdint>
#include <cstring>

namespace tactus::host {
namespace {

// Polygons into triangles and the nodes' transforms into the vertices; nothing that changes
// the surface (no joining, no repair: the mesh's own checks and repair follow).
constexpr unsigned int kImportSteps = aiProcess_Triangulate | aiProcess_PreTransformVertices;

// The child's answer on the pipe: a status byte, then either the message (status 1) or a
// uint64 count and 9 doubles a triangle (status 0).
constexpr char kTriangles = 0, kProblem = 1;

bool WriteAll(int fd, const void* data, std::size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

// In the child: reads the file and writes the answer.
void Child(const MeshSource& source, int fd) {
  Assimp::Importer importer;
  const aiScene* scene = source.path.empty()
                             ? importer.ReadFileFromMemory(source.bytes.data(), source.bytes.size(),
                                                           kImportSteps, source.extension.c_str())
                             : importer.ReadFile(source.path, kImportSteps);
  std::string out;
  if (scene == nullptr) {
    out.push_back(kProblem);
    out += importer.GetErrorString();
    WriteAll(fd, out.data(), out.size());
    return;
  }
  std::vector<double> values;
  for (unsigned int k = 0; k < scene->mNumMeshes; ++k) {
    const aiMesh* m = scene->mMeshes[k];
    for (unsigned int f = 0; f < m->mNumFaces; ++f) {
      const aiFace& face = m->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines bound no volume
      for (unsigned int c = 0; c < 3; ++c) {
        if (face.mIndices[c] >= m->mNumVertices) {
          out.push_back(kProblem);
          out += "a face refers to vertex " + std::to_string(face.mIndices[c]) + " of " +
                 std::to_string(m->mNumVertices);
          WriteAll(fd, out.data(), out.size());
          return;
        }
        const aiVector3D& v = m->mVertices[face.mIndices[c]];
        for (float x : {v.x, v.y, v.z}) values.push_back(static_cast<double>(x) * 1e-3);
      }
    }
  }
  out.push_back(kTriangles);
  const std::uint64_t count = values.size() / 9;
  out.append(reinterpret_cast<const char*>(&count), sizeof count);
  WriteAll(fd, out.data(), out.size());
  WriteAll(fd, values.data(), values.size() * sizeof(double));
}

}  // namespace

std::string ImportMesh(const MeshSource& source, const std::string& name,
                       std::vector<std::array<Vec3, 3>>& triangles,
                       std::chrono::milliseconds limit) {
  triangles.clear();
  if (source.path.empty() && source.bytes.empty()) return name + ": empty";
  int fds[2];
  if (::pipe(fds) != 0) return name + ": cannot read it: " + std::strerror(errno);
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return name + ": cannot read it: " + std::strerror(errno);
  }
  if (pid == 0) {
    ::close(fds[0]);
    Child(source, fds[1]);
    ::_exit(0);  // no destructors, no exit handlers: the parent's
  }
  ::close(fds[1]);
  std::string answer;
  const auto deadline = std::chrono::steady_clock::now() + limit;
  bool timed_out = false;
  char buffer[1 << 16];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      timed_out = true;
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(left.count()));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) {
      timed_out = ready == 0;
      break;
    }
    const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // the child is done
    answer.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  if (timed_out) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (timed_out)
    return name + ": the mesh reader (Assimp) did not finish within " +
           std::to_string(limit.count() / 1000) + " s: a malformed file?";
  if (WIFSIGNALED(status))
    return name + ": the mesh reader (Assimp) crashed on it (signal " +
           std::to_string(WTERMSIG(status)) + "): a malformed file?";
  if (answer.empty()) return name + ": the mesh reader (Assimp) gave no answer";
  if (answer[0] == kProblem) return name + ": " + answer.substr(1);
  std::uint64_t count = 0;
  if (answer.size() < 1 + sizeof count) return name + ": the mesh reader's answer was cut short";
  std::memcpy(&count, answer.data() + 1, sizeof count);
  if (answer.size() != 1 + sizeof count + count * 9 * sizeof(double))
    return name + ": the mesh reader's answer was cut short";
  const char* at = answer.data() + 1 + sizeof count;
  triangles.resize(count);
  for (std::array<Vec3, 3>& t : triangles) {
    for (Vec3& v : t) {
      double xyz[3];
      std::memcpy(xyz, at, sizeof xyz);
      at += sizeof xyz;
      v = Vec3(xyz[0], xyz[1], xyz[2]);
    }
  }
  if (triangles.empty()) return name + ": no triangles";
  return "";
}

}  // namespace tactus::host
