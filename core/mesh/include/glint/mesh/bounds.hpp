#pragma once
// The size of a mesh: its bounding box (of the vertices that faces use) and mean edge length.

#include <glm/vec3.hpp>

#include "glint/mesh/mesh_topology.hpp"
#include "glint/mesh/triangle_mesh.hpp"

namespace glint {

struct BoundingBox {
  glm::vec3 min{0.f};
  glm::vec3 max{0.f};
  float diagonal() const;
};

BoundingBox bounding_box(const TriangleMesh& mesh);  // of the vertices that faces use
// The same for the mesh's triangles with its vertices at `positions` (another pose).
BoundingBox bounding_box(const TriangleMesh& mesh, const Array<glm::vec3>& positions);
double mean_edge_length(const TriangleMesh& mesh, const MeshTopology& topology);

}  // namespace glint
