#include "glint/highlights/silhouette_edges.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <omp.h>

#include <glm/geometric.hpp>

namespace glint {

struct SilhouetteExtractor::Layout {
  std::uint64_t order = 0;  // the clusters' order (FaceClusters::order), or 0: the mesh's
  std::size_t face_count = 0, vertex_count = 0;
  Array<glm::uvec2> manifold_edges;  // vertex pairs
  Array<glm::uvec2> manifold_faces;  // their two faces
  Array<glm::uvec2> border_edges;

  Layout(const TriangleMesh& mesh, const MeshTopology& topology, const FaceClusters* clusters)
      : order(clusters ? clusters->order : 0),
        face_count(mesh.face_count()),
        vertex_count(mesh.vertex_count()) {
    // With clusters, faces by their place in cluster order and vertices by the clusters' numbers.
    Array<Index> face_at, vertex_at;
    if (clusters) {
      face_at.resize(mesh.face_count());
      for (std::size_t i = 0; i < clusters->faces.size(); ++i)
        face_at[clusters->faces[i]] = Index(i);
      vertex_at.resize(mesh.vertex_count());
      for (std::size_t i = 0; i < clusters->vertices.size(); ++i)
        vertex_at[clusters->vertices[i]] = Index(i);
    }
    auto edge = [&](std::size_t e) {
      const glm::uvec2 ab = topology.edges[e];
      if (!clusters) return ab;
      const Index a = vertex_at[ab.x], b = vertex_at[ab.y];
      return glm::uvec2(std::min(a, b), std::max(a, b));
    };
    // Where each manifold edge goes: in topology order, or with clusters sorted (counting sort)
    // on its smaller vertex, which the clusters number along the surface, so that the edges,
    // their faces and the silhouettes found follow it too.
    const std::size_t ne = topology.edges.size();
    std::vector<Index> start(clusters ? vertex_count + 1 : 0, 0);
    std::size_t manifold = 0;
    for (std::size_t e = 0; e < ne; ++e) {
      if (topology.is_manifold(e)) {
        ++manifold;
        if (clusters) ++start[edge(e).x + 1];
      } else if (topology.is_boundary(e)) {
        border_edges.push_back(edge(e));
      }
    }
    for (std::size_t v = 0; v + 1 < start.size(); ++v)
      start[v + 1] += start[v];
    manifold_edges.resize(manifold);
    manifold_faces.resize(manifold);
    Index next = 0;
    for (std::size_t e = 0; e < ne; ++e) {
      if (!topology.is_manifold(e)) continue;
      const glm::uvec2 ab = edge(e);
      const Index at = clusters ? start[ab.x]++ : next++;
      const glm::uvec2 faces = topology.edge_faces[e];
      manifold_edges[at] = ab;
      manifold_faces[at] = clusters ? glm::uvec2(face_at[faces.x], face_at[faces.y]) : faces;
    }
  }

  bool fits(const TriangleMesh& mesh, const FaceClusters* clusters) const {
    return order == (clusters ? clusters->order : 0) && face_count == mesh.face_count()
           && vertex_count == mesh.vertex_count();
  }
};

SilhouetteExtractor::SilhouetteExtractor(const TriangleMesh& mesh, const MeshTopology& topology,
                                         const Array<glm::vec3>& face_normals,
                                         const SilhouetteOptions& options,
                                         const FaceClusters* clusters,
                                         std::shared_ptr<const Layout> layout)
    : positions_(clusters ? clusters->positions : mesh.positions),
      triangles_(clusters ? clusters->corners : mesh.triangles),
      face_normals_(clusters ? clusters->face_normals : face_normals),
      vertices_(clusters ? &clusters->vertices : nullptr),
      layout_(layout && layout->fits(mesh, clusters)
                  ? std::move(layout)
                  : std::make_shared<const Layout>(mesh, topology, clusters)) {
  if (options.border_edges) fixed_edges_ = layout_->border_edges;
  if (options.crease_angle_degrees > 0.f) {
    const float crease_cos = std::cos(options.crease_angle_degrees * 3.14159265358979f / 180.f);
    for (std::size_t e = 0; e < layout_->manifold_edges.size(); ++e) {
      const glm::uvec2 faces = layout_->manifold_faces[e];
      if (glm::dot(face_normals_[faces.x], face_normals_[faces.y]) < crease_cos)
        fixed_edges_.push_back(layout_->manifold_edges[e]);
    }
  }
  facing_.resize(mesh.face_count());
  // Plane offsets from the middle of the mesh's box, so that a mesh far from the origin keeps
  // its precision and its limits.
  glm::vec3 lo(std::numeric_limits<float>::infinity()), hi(-lo);
  for (const glm::vec3& p : positions_) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  origin_ = positions_.empty() ? glm::vec3(0.f) : 0.5f * (lo + hi);
  planes_.resize(mesh.face_count());
  const auto nf = static_cast<std::ptrdiff_t>(mesh.face_count());
#pragma omp parallel for schedule(static) if (nf > 65536)
  for (std::ptrdiff_t f = 0; f < nf; ++f) {
    const glm::vec3 p = positions_[triangles_[f].x] - origin_;
    planes_[f] = {glm::dot(p, face_normals_[f]),
                  1e-4f * (std::abs(p.x) + std::abs(p.y) + std::abs(p.z))};
  }
}

SilhouetteExtractor::~SilhouetteExtractor() = default;

bool SilhouetteExtractor::facing_in_double(Index face, const glm::dvec3& view, bool perspective,
                                           const glm::dvec3& midpoint) const {
  const glm::uvec3& t = triangles_[face];
  const glm::dvec3 a = positions_[t.x], b = positions_[t.y], c = positions_[t.z];
  const glm::dvec3 n = glm::cross(b - a, c - a);
  const glm::dvec3 towards = perspective ? view - midpoint : view;
  return glm::dot(towards, n) > 0.0;
}

const Array<glm::uvec2>& SilhouetteExtractor::extract(const Viewer& viewer) {
  const bool perspective = viewer.kind == Viewer::Kind::Perspective;
  const glm::vec3 v = viewer.vector;
  const auto nf = static_cast<std::ptrdiff_t>(triangles_.size());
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
  const Array<glm::uvec2>& manifold_edges = layout_->manifold_edges;
  const Array<glm::uvec2>& manifold_faces = layout_->manifold_faces;
  const auto ne = static_cast<std::ptrdiff_t>(manifold_edges.size());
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
      const glm::uvec2 faces = manifold_faces[e];
      const std::int8_t a = facing_[faces.x], b = facing_[faces.y];
      bool silhouette;
      if (a != 0 && b != 0) [[likely]] {
        silhouette = a != b;
      } else {
        const glm::uvec2 ab = manifold_edges[e];
        const glm::dvec3 m = 0.5 * (glm::dvec3(positions_[ab.x]) + glm::dvec3(positions_[ab.y]));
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
      result_.push_back(manifold_edges[part.edges[k]]);
  return result_;
}

}  // namespace glint
