#include "host/object_files.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include "host/mesh_import.h"

namespace tactus::host {
namespace {

// The file name's extension, lower case ("" without one).
std::string LowerExtension(const std::string& name) {
  const std::size_t dot = name.find_last_of('.');
  const std::size_t slash = name.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string e = name.substr(dot);
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

bool ParseNumber(const std::string& text, double& value) {
  const char* begin = text.c_str();
  while (*begin == ' ' || *begin == '\t') ++begin;
  char* end = nullptr;
  errno = 0;
  value = std::strtod(begin, &end);
  while (*end == ' ' || *end == '\t' || *end == '\r') ++end;
  return end != begin && *end == '\0' && errno == 0 && std::isfinite(value);
}

constexpr double kMaxMm = 10000.0;  // the largest |z| and r a profile may have

}  // namespace

std::string LoadProfileCsv(const std::string& path, sim::ProfileShape& shape) {
  std::ifstream in(path);
  if (!in) return "cannot open '" + path + "'";
  return ParseProfileCsv(in, path, shape);
}

std::string ParseProfileCsv(std::istream& in, const std::string& path, sim::ProfileShape& shape) {
  std::vector<sim::ProfilePoint> points;
  std::vector<long> lines;
  std::string line;
  long number = 0;
  bool header_allowed = true;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    const std::size_t comma = line.find(',');
    double z = 0.0, r = 0.0;
    const bool numbers =
        comma != std::string::npos && line.find(',', comma + 1) == std::string::npos &&
        ParseNumber(line.substr(0, comma), z) && ParseNumber(line.substr(comma + 1), r);
    if (!numbers) {
      if (header_allowed && points.empty()) {
        header_allowed = false;
        continue;
      }
      std::string message = path + ":" + std::to_string(number);
      message += ": expected two numbers 'z_mm,r_mm', found '";
      message += line;
      message += "'";
      return message;
    }
    header_allowed = false;
    // An object for a desk-top arm: anything beyond 10 m is a typo (and overflows the
    // shape's volume; found by fuzzing).
    if (std::abs(z) > kMaxMm || r > kMaxMm) {
      std::string message = path + ":" + std::to_string(number);
      message += ": beyond ";
      message += std::to_string(static_cast<int>(kMaxMm));
      message += " mm: ";
      message += line;
      return message;
    }
    if (r < 0.0)
      return path + ":" + std::to_string(number) + ": negative radius " + line.substr(comma + 1);
    if (!points.empty() && !(z * 1e-3 > points.back().z)) {
      return path + ":" + std::to_string(number) + ": z must increase from row to row (" +
             line.substr(0, comma) + " mm after " + std::to_string(points.back().z * 1e3) + " mm)";
    }
    if (points.size() >= sim::ProfileShape::kMaxPoints) {
      return path + ":" + std::to_string(number) + ": more than " +
             std::to_string(sim::ProfileShape::kMaxPoints) + " profile points";
    }
    points.push_back({z * 1e-3, r * 1e-3});
    lines.push_back(number);
  }
  if (points.size() < 2) return path + ": a profile needs at least two 'z_mm,r_mm' rows";
  if (std::abs(points.front().z) > 1e-9) {
    return path + ":" + std::to_string(lines.front()) + ": the profile's base must be at z = 0";
  }
  std::size_t bad = 0;
  if (shape.Set(points.data(), points.size(), &bad) != Status::kOk) {
    const long at = bad < lines.size() ? lines[bad] : lines.back();
    return path + ":" + std::to_string(at) + ": not a valid profile (every radius zero?)";
  }
  return "";
}

std::vector<std::array<Vec3, 3>> RevolveProfile(const sim::ProfileShape& shape, int segments) {
  std::vector<std::array<Vec3, 3>> out;
  const std::size_t n = shape.size();
  auto at = [&](std::size_t i, int k) {
    const double a = 2.0 * 3.14159265358979323846 * k / segments;
    const sim::ProfilePoint& p = shape.point(i);
    return Vec3(p.r * std::cos(a), p.r * std::sin(a), p.z);
  };
  for (int k = 0; k < segments; ++k) {
    const int k1 = (k + 1) % segments;
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const Vec3 a = at(i, k), b = at(i, k1), c = at(i + 1, k1), d = at(i + 1, k);
      if (shape.point(i).r > 0.0) out.push_back({a, b, c});
      if (shape.point(i + 1).r > 0.0) out.push_back({a, c, d});
    }
    const Vec3 base(0.0, 0.0, shape.point(0).z);
    const Vec3 top(0.0, 0.0, shape.point(n - 1).z);
    if (shape.point(0).r > 0.0) out.push_back({base, at(0, k1), at(0, k)});
    if (shape.point(n - 1).r > 0.0) out.push_back({top, at(n - 1, k), at(n - 1, k1)});
  }
  return out;
}

std::string WriteBinaryStl(const std::string& path,
                           const std::vector<std::array<Vec3, 3>>& triangles) {
  std::ofstream out(path, std::ios::binary);
  char header[80] = "tactus binary STL, millimetres";
  out.write(header, sizeof header);
  const auto count = static_cast<std::uint32_t>(triangles.size());
  out.write(reinterpret_cast<const char*>(&count), 4);
  for (const auto& t : triangles) {
    const Vec3 n = (t[1] - t[0]).cross(t[2] - t[0]).normalized();
    float values[12] = {static_cast<float>(n.x()), static_cast<float>(n.y()),
                        static_cast<float>(n.z())};
    for (int v = 0; v < 3; ++v) {
      for (int c = 0; c < 3; ++c)
        values[3 + 3 * v + c] = static_cast<float>(t[static_cast<std::size_t>(v)](c) * 1e3);
    }
    out.write(reinterpret_cast<const char*>(values), sizeof values);
    const std::uint16_t attributes = 0;
    out.write(reinterpret_cast<const char*>(&attributes), 2);
  }
  return out ? "" : "cannot write '" + path + "'";
}

bool ParseGeneratedName(const std::string& name, std::uint64_t& seed, bool& has_family,
                        sim::ShapeFamily& family, std::string& problem) {
  static const std::string kPrefix = "generated:";
  if (name.compare(0, kPrefix.size(), kPrefix) != 0) return false;
  std::string rest = name.substr(kPrefix.size());
  has_family = false;
  problem.clear();
  const std::size_t colon = rest.find(':');
  if (colon != std::string::npos) {
    const std::string fam = rest.substr(0, colon);
    if (sim::FamilyFromName(fam.c_str(), family) != Status::kOk) {
      std::string names;
      for (int i = 0; i < static_cast<int>(sim::ShapeFamily::kCount); ++i)
        names += std::string(i ? ", " : "") + sim::FamilyName(static_cast<sim::ShapeFamily>(i));
      problem = "unknown shape family '" + fam + "' (" + names + ")";
      return true;
    }
    has_family = true;
    rest = rest.substr(colon + 1);
  }
  const bool digits = !rest.empty() && rest.size() <= 19 &&
                      rest.find_first_not_of("0123456789") == std::string::npos;
  if (!digits) {
    problem = "'" + name +
              "': a generated object is generated:SEED or generated:FAMILY:SEED, "
              "SEED a whole number";
    return true;
  }
  seed = std::stoull(rest);
  return true;
}

std::string LoadMeshFile(const std::string& path, sim::MeshShape& mesh) {
  std::vector<std::array<Vec3, 3>> triangles;
  const std::string problem = ImportMesh({path, "", ""}, path, triangles);
  return problem.empty() ? mesh.SetTriangles(triangles, path) : problem;
}

std::string ResolveObject(const std::string& name, ObjectStore& store, const sim::Shape*& shape) {
  shape = store.builtins.Find(name.c_str());
  if (shape != nullptr) return "";
  std::uint64_t seed = 0;
  bool has_family = false;
  sim::ShapeFamily family = sim::ShapeFamily::kBlob;
  std::string problem;
  if (ParseGeneratedName(name, seed, has_family, family, problem)) {
    if (!problem.empty()) return problem;
    problem = sim::MakeGeneratedObject(seed, has_family ? &family : nullptr, sim::GeneratorLimits{},
                                       store.generated);
    if (!problem.empty()) return problem;
    shape = &store.generated.truth;
    return "";
  }
  const bool looks_like_file =
      name.find('/') != std::string::npos || name.find('.') != std::string::npos;
  if (!looks_like_file) {
    std::string names;
    for (std::size_t i = 0; sim::BuiltinObjects::Name(i) != nullptr; ++i) {
      names += i ? ", " : "";
      names += sim::BuiltinObjects::Name(i);
    }
    return "unknown object '" + name + "' (built in: " + names +
           "; generated:[FAMILY:]SEED; or a profile CSV, or an STL, OBJ, PLY or glTF mesh)";
  }
  const std::string extension = LowerExtension(name);
  const bool stl = extension == ".stl";
  const bool other_mesh =
      extension == ".obj" || extension == ".ply" || extension == ".gltf" || extension == ".glb";
  if (stl || other_mesh) {
    problem = stl ? store.mesh.LoadStl(name) : LoadMeshFile(name, store.mesh);
    if (!problem.empty()) return problem;
    // A mesh taken after a repair says so, in one line (once: a command that resolves the
    // object again for its metrics does not repeat it).
    static std::string said;
    if (!store.mesh.repair_note().empty() && store.mesh.repair_note() != said) {
      std::fprintf(stderr, "%s\n", store.mesh.repair_note().c_str());
      said = store.mesh.repair_note();
    }
    shape = &store.mesh;
    return "";
  }
  problem = LoadProfileCsv(name, store.profile);
  if (!problem.empty()) return problem;
  shape = &store.profile;
  return "";
}

}  // namespace tactus::host
