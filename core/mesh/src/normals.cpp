#include "glint/mesh/normals.hpp"

#include <cmath>

#include <glm/geometric.hpp>

#include "glint/mesh/parallel.hpp"

namespace glint {

void compute_face_normals(const TriangleMesh& mesh, Array<glm::vec3>& normals) {
  normals.resize(mesh.face_count());
  const auto n = static_cast<std::ptrdiff_t>(mesh.face_count());
#pragma omp parallel for schedule(static) if (n > kParallelFrom)
  for (std::ptrdiff_t f = 0; f < n; ++f) {
    const glm::uvec3& t = mesh.triangles[f];
    const glm::vec3 c = glm::cross(mesh.positions[t.y] - mesh.positions[t.x],
                                   mesh.positions[t.z] - mesh.positions[t.x]);
    const float length = glm::length(c);
    normals[f] = length > 0.f ? c / length : glm::vec3(0.f);
  }
}

namespace {

float corner_angle(const glm::vec3& at, const glm::vec3& a, const glm::vec3& b) {
  const glm::vec3 u = a - at, v = b - at;
  return std::atan2(glm::length(glm::cross(u, v)), glm::dot(u, v));
}

}  // namespace

void compute_vertex_normals(const TriangleMesh& mesh, const MeshTopology& topology,
                            const Array<glm::vec3>& face_normals, Array<glm::vec3>& normals) {
  normals.resize(mesh.vertex_count());
  // Each face's three corner angles first, in face order (streaming through the positions);
  // then each vertex gathers its faces' angle-weighted normals, which needs no atomics.
  thread_local Array<glm::vec3> kept_angles;  // kept for its pages; named through a reference,
  Array<glm::vec3>& angles = kept_angles;     // as workers would see their own copy
  angles.resize(mesh.face_count());
  const auto nf = static_cast<std::ptrdiff_t>(mesh.face_count());
#pragma omp parallel for schedule(static) if (nf > kParallelFrom)
  for (std::ptrdiff_t f = 0; f < nf; ++f) {
    const glm::uvec3& t = mesh.triangles[f];
    const glm::vec3 &a = mesh.positions[t.x], &b = mesh.positions[t.y], &c = mesh.positions[t.z];
    angles[f] = {corner_angle(a, b, c), corner_angle(b, c, a), corner_angle(c, a, b)};
  }
  const auto nv = static_cast<std::ptrdiff_t>(mesh.vertex_count());
#pragma omp parallel for schedule(static) if (nv > kParallelFrom)
  for (std::ptrdiff_t v = 0; v < nv; ++v) {
    glm::vec3 sum(0.f);
    for (Index i = topology.vertex_face_offsets[v]; i < topology.vertex_face_offsets[v + 1]; ++i) {
      const Index f = topology.vertex_faces[i];
      const glm::uvec3& t = mesh.triangles[f];
      const int k = t.x == Index(v) ? 0 : (t.y == Index(v) ? 1 : 2);
      sum += angles[f][k] * face_normals[f];
    }
    const float length = glm::length(sum);
    normals[v] = length > 0.f ? sum / length : glm::vec3(0.f);
  }
}

}  // namespace glint
