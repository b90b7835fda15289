#include "glint/highlights/silhouette_edges.hpp"

#include <cmath>
#include <cstdint>
#include <omp.h>

#include <glm/geometric.hpp>

namespace glint {

SilhouetteExtractor::SilhouetteExtractor(const TriangleMesh& mesh, const MeshTopology& topology,
                                         const Array<glm::vec3>& face_normals,
                                         const SilhouetteOptions& options)
    : mesh_(mesh), face_normals_(face_normals) {
  const float crease_cos = std::cos(options.crease_angle_degrees * 3.14159265358979f / 180.f);
  for (std::size_t e = 0; e < topology.edges.size(); ++e) {
    const glm::uvec2 faces = topology.edge_faces[e];
    if (topology.is_manifold(e)) {
      manifold_edges_.push_back(topology.edges[e]);
      manifold_faces_.push_back(faces);
      if (options.crease_angle_degrees > 0.f
          && glm::dot(face_normals[faces.x], face_normals[faces.y]) < crease_cos)
        fixed_edges_.push_back(topology.edges[e]);
    } else if (options.border_edges && topology.is_boundary(e)) {
      fixed_edges_.push_back(topology.edges[e]);
    }
  }
  facing_.resize(mesh.face_count());
}

bool SilhouetteExtractor::facing_in_double(Index face, const glm::dvec3& view, bool perspective,
                                           const glm::dvec3& midpoint) const {
  const glm::uvec3& t = mesh_.triangles[face];
  const glm::dvec3 a = mesh_.positions[t.x], b = mesh_.positions[t.y], c = mesh_.positions[t.z];
  const glm::dvec3 n = glm::cross(b - a, c - a);
  const glm::dvec3 towards = perspective ? view - midpoint : view;
  return glm::dot(towards, n) > 0.0;
}

const Array<glm::uvec2>& SilhouetteExtractor::extract(const Viewer& viewer) {
  const bool perspective = viewer.kind == Viewer::Kind::Perspective;
  const glm::vec3 v = viewer.vector;
  const float scale = perspective ? 0.f : glm::length(v);
  const auto nf = static_cast<std::ptrdiff_t>(mesh_.face_count());
  // Each face's facing as +1 / −1, or 0 when the value is so close to zero that rounding may
  // have decided its sign; those are re-checked per edge in double precision.
#pragma omp parallel for schedule(static) if (nf > 65536)
  for (std::ptrdiff_t f = 0; f < nf; ++f) {
    const glm::vec3 towards = perspective ? v - mesh_.positions[mesh_.triangles[f].x] : v;
    const float value = glm::dot(towards, face_normals_[f]);
    const float limit =
        perspective ? 1e-4f * (std::abs(towards.x) + std::abs(towards.y) + std::abs(towards.z))
                    : 1e-4f * scale;
    facing_[f] = value > limit ? 1 : (value < -limit ? -1 : 0);
  }
  const glm::dvec3 view = glm::dvec3(v);
  const auto ne = static_cast<std::ptrdiff_t>(manifold_edges_.size());
  const int threads = ne > 131072 ? omp_get_max_threads() : 1;
  thread_results_.resize(std::size_t(threads));
#pragma omp parallel num_threads(threads)
  {
    Array<glm::uvec2>& mine = thread_results_[std::size_t(omp_get_thread_num())];
    mine.clear();
#pragma omp for schedule(static)
    for (std::ptrdiff_t e = 0; e < ne; ++e) {
      const glm::uvec2 faces = manifold_faces_[e];
      const std::int8_t a = facing_[faces.x], b = facing_[faces.y];
      bool silhouette;
      if (a != 0 && b != 0) {
        silhouette = a != b;
      } else {
        const glm::uvec2 ab = manifold_edges_[e];
        const glm::dvec3 m =
            0.5 * (glm::dvec3(mesh_.positions[ab.x]) + glm::dvec3(mesh_.positions[ab.y]));
        silhouette = facing_in_double(faces.x, view, perspective, m)
                     != facing_in_double(faces.y, view, perspective, m);
      }
      if (silhouette) mine.push_back(manifold_edges_[e]);
    }
  }
  // Concatenated in edge order (static schedule), the same for any thread count.
  result_.assign(fixed_edges_.begin(), fixed_edges_.end());
  for (const Array<glm::uvec2>& part : thread_results_)
    result_.insert(result_.end(), part.begin(), part.end());
  return result_;
}

}  // namespace glint
