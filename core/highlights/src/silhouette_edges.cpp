#include "glint/highlights/silhouette_edges.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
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
  // Plane offsets from the middle of the mesh's box, so that a mesh far from the origin keeps
  // its precision and its limits.
  glm::vec3 lo(std::numeric_limits<float>::infinity()), hi(-lo);
  for (const glm::vec3& p : mesh.positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  origin_ = mesh.positions.empty() ? glm::vec3(0.f) : 0.5f * (lo + hi);
  planes_.resize(mesh.face_count());
  const auto nf = static_cast<std::ptrdiff_t>(mesh.face_count());
#pragma omp parallel for schedule(static) if (nf > 65536)
  for (std::ptrdiff_t f = 0; f < nf; ++f) {
    const glm::vec3 p = mesh.positions[mesh.triangles[f].x] - origin_;
    planes_[f] = {glm::dot(p, face_normals[f]),
                  1e-4f * (std::abs(p.x) + std::abs(p.y) + std::abs(p.z))};
  }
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
  const auto nf = static_cast<std::ptrdiff_t>(mesh_.face_count());
  // Each face's facing as +1 / −1, or 0 when the value is so close to zero that rounding may
  // have decided its sign; those are re-checked per edge in double precision. In perspective
  // (e − p)·n = (e − o)·n − (p − o)·n with the plane offsets found once; the limit
  // 1e-4 (|e − o|₁ + |p − o|₁) is at least the per-face 1e-4 |e − p|₁ of the check it stands for.
  if (perspective) {
    const glm::vec3 eye = v - origin_;
    const float eye_limit = 1e-4f * (std::abs(eye.x) + std::abs(eye.y) + std::abs(eye.z));
#pragma omp parallel for schedule(static) if (nf > 65536)
    for (std::ptrdiff_t f = 0; f < nf; ++f) {
      const FacePlane& plane = planes_[f];
      const float value = glm::dot(eye, face_normals_[f]) - plane.offset;
      const float limit = eye_limit + plane.limit;
      facing_[f] = value > limit ? 1 : (value < -limit ? -1 : 0);
    }
  } else {
    const float limit = 1e-4f * glm::length(v);
#pragma omp parallel for schedule(static) if (nf > 65536)
    for (std::ptrdiff_t f = 0; f < nf; ++f) {
      const float value = glm::dot(v, face_normals_[f]);
      facing_[f] = value > limit ? 1 : (value < -limit ? -1 : 0);
    }
  }
  const glm::dvec3 view = glm::dvec3(v);
  const auto ne = static_cast<std::ptrdiff_t>(manifold_edges_.size());
  const int threads = ne > 131072 ? omp_get_max_threads() : 1;
  thread_results_.resize(std::size_t(threads));
#pragma omp parallel num_threads(threads)
  {
    // Each thread its own run of edges, in order. Every edge's index is written and the count
    // moves on only for a silhouette edge: about one edge in eight is one on a raw scan, at
    // random, which a branch would mispredict.
    const int t = omp_get_thread_num(), team = omp_get_num_threads();
    const std::ptrdiff_t begin = ne * t / team, end = ne * (t + 1) / team;
    ThreadEdges& mine = thread_results_[std::size_t(t)];
    mine.edges.resize(std::size_t(end - begin));
    std::size_t count = 0;
    for (std::ptrdiff_t e = begin; e < end; ++e) {
      const glm::uvec2 faces = manifold_faces_[e];
      const std::int8_t a = facing_[faces.x], b = facing_[faces.y];
      bool silhouette;
      if (a != 0 && b != 0) [[likely]] {
        silhouette = a != b;
      } else {
        const glm::uvec2 ab = manifold_edges_[e];
        const glm::dvec3 m =
            0.5 * (glm::dvec3(mesh_.positions[ab.x]) + glm::dvec3(mesh_.positions[ab.y]));
        silhouette = facing_in_double(faces.x, view, perspective, m)
                     != facing_in_double(faces.y, view, perspective, m);
      }
      mine.edges[count] = Index(e);
      count += silhouette;
    }
    mine.count = count;
  }
  // Concatenated in edge order, the same for any thread count.
  result_.assign(fixed_edges_.begin(), fixed_edges_.end());
  for (const ThreadEdges& part : thread_results_)
    for (std::size_t k = 0; k < part.count; ++k)
      result_.push_back(manifold_edges_[part.edges[k]]);
  return result_;
}

}  // namespace glint
