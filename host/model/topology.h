// A closed mesh's topology: its connected pieces, Euler characteristic and genus (the
// number of handles: 0 for a sphere, 1 for a mug or a ring). For a closed orientable
// surface of C pieces, V - E + F = 2C - 2g, so g = C - (V - E + F) / 2, summed over the
// pieces. Only a watertight mesh has one (CheckMesh); an open mesh's genus is unknown.
#pragma once

#include <cstddef>

#include "host/model/mesh.h"

namespace tactus::host::model {

struct Topology {
  bool closed = false;         // watertight, every vertex one fan: the figures below mean something
  std::size_t components = 0;  // connected pieces (by shared edges)
  long euler = 0;              // V - E + F over the vertices that faces use
  long genus = -1;             // -1 where not closed
};

Topology MeshTopology(const TriMesh& mesh);

}  // namespace tactus::host::model
