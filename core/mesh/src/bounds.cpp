#include "glint/mesh/bounds.hpp"

#include <limits>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace glint {

float BoundingBox::diagonal() const {
  return glm::length(max - min);
}

BoundingBox bounding_box(const TriangleMesh& mesh) {
  return bounding_box(mesh, mesh.positions);
}

BoundingBox bounding_box(const TriangleMesh& mesh, const Array<glm::vec3>& positions) {
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
  for (const glm::uvec3& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      lo = glm::min(lo, positions[t[k]]);
      hi = glm::max(hi, positions[t[k]]);
    }
  if (mesh.triangles.empty()) return {};
  return {lo, hi};
}

double mean_edge_length(const TriangleMesh& mesh, const MeshTopology& topology) {
  if (topology.edges.empty()) return 0.0;
  double sum = 0.0;
  for (const glm::uvec2& e : topology.edges)
    sum += glm::length(glm::dvec3(mesh.positions[e.x]) - glm::dvec3(mesh.positions[e.y]));
  return sum / static_cast<double>(topology.edges.size());
}

}  // namespace glint
