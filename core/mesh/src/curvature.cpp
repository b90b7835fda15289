#include "glint/mesh/curvature.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <omp.h>
#include <span>
#include <stdexcept>
#include <vector>

#include <glm/geometric.hpp>

#include "glint/mesh/error.hpp"
#include "glint/mesh/parallel.hpp"

#include "morton_order.hpp"

namespace glint {

double resolve_curvature_radius(const CurvatureOptions& options, double mean_edge_length) {
  return options.radius > 0.0 ? options.radius : kDefaultRadiusFactor * mean_edge_length;
}

namespace {

// Orthonormal tangent basis for a unit normal (Duff et al. 2017), right-handed: t1 × t2 = n.
void tangent_basis(const glm::vec3& n, glm::vec3& t1, glm::vec3& t2) {
  const float sign = std::copysign(1.0f, n.z);
  const float a = -1.0f / (sign + n.z);
  const float b = n.x * n.y * a;
  t1 = glm::vec3(1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x);
  t2 = glm::vec3(b, sign + n.y * n.y * a, -n.y);
}

float quadratic_form(const SymmetricTensor& t, const glm::vec3& u, const glm::vec3& v) {
  return u.x * (t.xx * v.x + t.xy * v.y + t.xz * v.z) + u.y * (t.xy * v.x + t.yy * v.y + t.yz * v.z)
         + u.z * (t.xz * v.x + t.yz * v.y + t.zz * v.z);
}

// Makes the largest-magnitude component positive, so results do not depend on the solver's sign.
glm::vec3 canonical_sign(const glm::vec3& d) {
  const glm::vec3 a = glm::abs(d);
  const float lead = a.x >= a.y && a.x >= a.z ? d.x : (a.y >= a.z ? d.y : d.z);
  return lead < 0.f ? -d : d;
}

// An edge's terms in eq. 11's sums, computed once per pose: (β/|e|)·e eᵀ (e the edge's vector;
// β the dihedral angle, signed or not; 0 at boundary, non-manifold and zero-length edges) and a
// third of its faces' areas. A ball weighs them by the share of the edge inside it:
// β·|e ∩ B|·ē ēᵀ = (|e ∩ B|/|e|)·(β/|e|)·e eᵀ, and the area share scales with |e ∩ B|/|e|.
struct EdgeTerm {
  float xx, xy, xz, yy, yz, zz;
  float area;
};

float face_area(const TriangleMesh& mesh, Index f) {
  const glm::uvec3& t = mesh.triangles[f];
  return 0.5f
         * glm::length(glm::cross(mesh.positions[t.y] - mesh.positions[t.x],
                                  mesh.positions[t.z] - mesh.positions[t.x]));
}

float dihedral_angle(const TriangleMesh& mesh, const MeshTopology& topo,
                     const Array<glm::vec3>& face_normals, std::size_t e, bool signed_angles) {
  if (!topo.is_manifold(e)) return 0.f;
  const glm::uvec2 faces = topo.edge_faces[e];
  const glm::vec3& n1 = face_normals[faces.x];
  const glm::vec3& n2 = face_normals[faces.y];
  const float angle = std::atan2(glm::length(glm::cross(n1, n2)), glm::dot(n1, n2));
  if (!signed_angles) return angle;
  // Convex when the second face's far corner lies below the first face's plane.
  const glm::uvec3& t = mesh.triangles[faces.y];
  const glm::uvec2 ab = topo.edges[e];
  const Index far = t.x != ab.x && t.x != ab.y ? t.x : (t.y != ab.x && t.y != ab.y ? t.y : t.z);
  const float side = glm::dot(mesh.positions[far] - mesh.positions[ab.x], n1);
  return side <= 0.f ? angle : -angle;
}

EdgeTerm edge_term(const TriangleMesh& mesh, const MeshTopology& topo,
                   const Array<glm::vec3>& face_normals, std::size_t e, bool signed_angles) {
  const glm::uvec2 faces = topo.edge_faces[e];
  float area = face_area(mesh, faces.x);
  if (faces.y != kNoIndex) area += face_area(mesh, faces.y);
  const glm::uvec2 ab = topo.edges[e];
  const glm::vec3 d = mesh.positions[ab.y] - mesh.positions[ab.x];
  const float length = glm::length(d);
  const float beta = dihedral_angle(mesh, topo, face_normals, e, signed_angles);
  const float w = length > 0.f ? beta / length : 0.f;
  return {w * d.x * d.x, w * d.x * d.y, w * d.x * d.z, w * d.y * d.y,
          w * d.y * d.z, w * d.z * d.z, area / 3.f};
}

void edge_terms(const TriangleMesh& mesh, const MeshTopology& topo,
                const Array<glm::vec3>& face_normals, bool signed_angles, Array<EdgeTerm>& terms) {
  terms.resize(topo.edges.size());
  const auto ne = static_cast<std::ptrdiff_t>(topo.edges.size());
#pragma omp parallel for schedule(static) if (ne > kParallelFrom)
  for (std::ptrdiff_t e = 0; e < ne; ++e)
    terms[e] = edge_term(mesh, topo, face_normals, std::size_t(e), signed_angles);
}

// Eq. 11's running sums over a ball: the tensor's six entries and the area.
struct TensorSums {
  float xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0, area = 0;

  // One edge, a `share` of it inside the ball.
  void add(const EdgeTerm& t, float share) {
    xx += share * t.xx;
    xy += share * t.xy;
    xz += share * t.xz;
    yy += share * t.yy;
    yz += share * t.yz;
    zz += share * t.zz;
    area += share * t.area;
  }

  SymmetricTensor tensor() const {
    if (!(area > 0.f)) return {};
    const float s = 1.f / area;
    return {xx * s, xy * s, xz * s, yy * s, yz * s, zz * s};
  }
};

// Walks the ball around a point: every edge it reaches, with the share of the edge inside (the
// weight eq. 11 or 12 gives it). One per thread, reused across balls.
class BallWalker {
 public:
  BallWalker(const Array<glm::vec3>& positions, const MeshTopology& topo, float radius,
             CurvatureEstimator estimator)
      : positions_(positions),
        topo_(topo),
        radius_(radius),
        estimator_(estimator),
        stamp_(positions.size(), 0) {}

  // The ball around any point, reached from `seeds` (vertices next to the point, treated as
  // inside even when the ball is smaller than their distance to it). `visit(edge, share)` sees
  // each edge once.
  template <typename Visit>
  void walk(const glm::vec3& centre, std::span<const Index> seeds, Visit&& visit) {
    const float r2 = radius_ * radius_;
    // Each vertex met is classified once per ball: stamp 2g marks "inside", 2g + 1 "outside".
    generation_ += 2;
    const std::uint32_t in = generation_, out = generation_ + 1;
    inside_.clear();
    for (const Index seed : seeds) {
      if (stamp_[seed] == in) continue;
      inside_.push_back(seed);
      stamp_[seed] = in;
    }
    // One pass grows the set of vertices in the ball that the surface connects to v (not the far
    // side of a thin part) and visits their edges: an edge with both ends inside is visited from
    // its smaller end, an edge leaving the ball from its inside end.
    for (std::size_t i = 0; i < inside_.size(); ++i) {
      const Index u = inside_[i];
      const glm::vec3 pu = positions_[u];
      for (Index k = topo_.vertex_offsets[u]; k < topo_.vertex_offsets[u + 1]; ++k) {
        const Index w = topo_.vertex_neighbors[k];
        std::uint32_t& stamp = stamp_[w];
        if (stamp != in && stamp != out) {
          const glm::vec3 dc = positions_[w] - centre;
          if (glm::dot(dc, dc) <= r2) {
            stamp = in;
            inside_.push_back(w);
          } else {
            stamp = out;
          }
        }
        const bool w_inside = stamp == in;
        if (w_inside && w < u) continue;  // visited from w
        const glm::vec3 d = positions_[w] - pu;
        visit(topo_.vertex_edges[k], weighted_fraction(pu, d, w_inside, centre));
      }
    }
  }

 private:
  // The weight of an edge from `inside` (in the ball) along d, in both sums: the fraction of it
  // inside the ball (eq. 11), 1 (eq. 12), or the mean of the smooth weight along it.
  float weighted_fraction(const glm::vec3& inside, const glm::vec3& d, bool both_inside,
                          const glm::vec3& centre) const {
    switch (estimator_) {
      case CurvatureEstimator::WholeEdges:
        return 1.f;
      case CurvatureEstimator::ClippedEdges:
        return both_inside ? 1.f : clipped_fraction(inside, d, glm::dot(d, d), centre);
      case CurvatureEstimator::SmoothBall:
        break;
    }
    const float t1 = both_inside ? 1.f : clipped_fraction(inside, d, glm::dot(d, d), centre);
    // w is a polynomial of degree 4 in t on [0, t1]: 3-point Gauss-Legendre is exact.
    constexpr float kNode = 0.387298335f;  // sqrt(3/5) / 2
    const float inv_r2 = 1.f / (radius_ * radius_);
    auto w = [&](float t) {
      const glm::vec3 x = inside + t * d - centre;
      const float q = std::max(0.f, 1.f - glm::dot(x, x) * inv_r2);
      return q * q;
    };
    return t1
           * (5.f / 18.f * (w(t1 * (0.5f - kNode)) + w(t1 * (0.5f + kNode)))
              + 8.f / 18.f * w(0.5f * t1));
  }

  // Fraction of the segment from `inside` (in the ball) along d that lies within the ball:
  // the root t ∈ [0, 1] of |inside + t·d − centre|² = r².
  float clipped_fraction(const glm::vec3& inside, const glm::vec3& d, float length2,
                         const glm::vec3& centre) const {
    if (!(length2 > 0.f)) return 1.f;
    const glm::vec3 m = inside - centre;
    const float b = glm::dot(m, d) / length2;
    const float c = (glm::dot(m, m) - radius_ * radius_) / length2;  // ≤ 0
    const float t = -b + std::sqrt(std::max(0.f, b * b - c));
    return std::clamp(t, 0.f, 1.f);
  }

  const Array<glm::vec3>& positions_;
  const MeshTopology& topo_;
  float radius_;
  CurvatureEstimator estimator_;
  Array<std::uint32_t> stamp_;
  std::uint32_t generation_ = 0;
  Array<Index> inside_;
};

}  // namespace

PrincipalCurvature principal_curvature(const SymmetricTensor& tensor, const glm::vec3& normal) {
  const float length = glm::length(normal);
  if (!(length > 0.f)) return {};
  const glm::vec3 n = normal / length;
  glm::vec3 t1, t2;
  tangent_basis(n, t1, t2);
  const float a = quadratic_form(tensor, t1, t1);
  const float b = quadratic_form(tensor, t1, t2);
  const float c = quadratic_form(tensor, t2, t2);
  const float mean = 0.5f * (a + c);
  const float spread = std::hypot(0.5f * (a - c), b);
  // φ is the angle of the eigenvector of the larger eigenvalue, measured from t1.
  const float phi = 0.5f * std::atan2(2.f * b, a - c);
  const glm::vec3 d1 = std::cos(phi) * t1 + std::sin(phi) * t2;
  PrincipalCurvature p;
  p.kmax = mean + spread;  // curvature across d1, i.e. along the other eigenvector
  p.kmin = mean - spread;  // curvature along d1
  p.emin = canonical_sign(d1);
  p.emax = glm::cross(n, p.emin);
  return p;
}

SymmetricTensor tangent_tensor(const PrincipalCurvature& p) {
  const glm::vec3& a = p.emin;
  const glm::vec3& b = p.emax;
  return {p.kmax * a.x * a.x + p.kmin * b.x * b.x, p.kmax * a.x * a.y + p.kmin * b.x * b.y,
          p.kmax * a.x * a.z + p.kmin * b.x * b.z, p.kmax * a.y * a.y + p.kmin * b.y * b.y,
          p.kmax * a.y * a.z + p.kmin * b.y * b.z, p.kmax * a.z * a.z + p.kmin * b.z * b.z};
}

namespace {

// Runs `work(first, last)` over [0, count) in chunks on every core, with progress after each
// chunk and cancellation by `progress` returning false.
template <typename Work>
void for_chunks(std::size_t count, const Progress& progress, Work&& work) {
  constexpr std::size_t kChunk = 2048;
  const auto chunks = static_cast<std::ptrdiff_t>((count + kChunk - 1) / kChunk);
  std::atomic<std::size_t> done{0};
  std::atomic<bool> cancelled{false};
#pragma omp parallel for schedule(dynamic, 1) if (std::ptrdiff_t(count) > kParallelFrom)
  for (std::ptrdiff_t chunk = 0; chunk < chunks; ++chunk) {
    if (cancelled.load(std::memory_order_relaxed)) continue;
    const std::size_t first = std::size_t(chunk) * kChunk, last = std::min(count, first + kChunk);
    work(std::size_t(chunk), first, last);
    const std::size_t finished = done.fetch_add(last - first) + (last - first);
    if (progress && omp_get_thread_num() == 0 && !progress(double(finished) / double(count)))
      cancelled = true;
  }
  if (cancelled) throw Cancelled();
  if (progress) progress(1.0);
}

// Vertices are visited in a spatial order so that consecutive balls share cached edges and
// positions, whatever the file's vertex order; results still go to each vertex's own slot.
const Array<Index>& spatial_order(const Array<glm::vec3>& positions, const Array<Index>* given,
                                  Array<Index>& own) {
  if (given && given->size() == positions.size()) return *given;
  own = detail::morton_order(positions);
  return own;
}

}  // namespace

CurvatureField compute_curvature(const TriangleMesh& mesh, const MeshTopology& topology,
                                 const Array<glm::vec3>& face_normals,
                                 const Array<glm::vec3>& vertex_normals,
                                 const CurvatureOptions& options, double mean_edge_length,
                                 const Progress& progress, const Array<Index>* visit_order) {
  CurvatureField field;
  field.options = options;
  field.radius = resolve_curvature_radius(options, mean_edge_length);
  Array<EdgeTerm> edges;
  edge_terms(mesh, topology, face_normals, options.signed_angles, edges);
  const std::size_t nv = mesh.vertex_count();
  field.principal.resize(nv);
  Array<Index> own_order;
  const Array<Index>& order = spatial_order(mesh.positions, visit_order, own_order);
  std::vector<std::unique_ptr<BallWalker>> walkers(static_cast<std::size_t>(omp_get_max_threads()));
  for_chunks(nv, progress, [&](std::size_t, std::size_t first, std::size_t last) {
    std::unique_ptr<BallWalker>& walker = walkers[std::size_t(omp_get_thread_num())];
    if (!walker)
      walker = std::make_unique<BallWalker>(mesh.positions, topology, float(field.radius),
                                            options.estimator);
    for (std::size_t i = first; i < last; ++i) {
      const Index v = order[i];
      TensorSums sums;
      const Index seed[1] = {v};
      walker->walk(mesh.positions[v], seed,
                   [&](Index e, float share) { sums.add(edges[e], share); });
      field.principal[v] = principal_curvature(sums.tensor(), vertex_normals[v]);
    }
  });
  return field;
}

CurvatureStencil build_curvature_stencil(const Array<glm::vec3>& positions,
                                         const MeshTopology& topology,
                                         const CurvatureOptions& options, double mean_edge_length,
                                         const Array<Index>* visit_order) {
  CurvatureStencil stencil;
  stencil.options = options;
  stencil.radius = resolve_curvature_radius(options, mean_edge_length);
  const std::size_t nv = positions.size();
  Array<Index> own_order;
  stencil.order = spatial_order(positions, visit_order, own_order);
  // Each chunk of the order records its balls on its own; the chunks are joined in order.
  constexpr std::size_t kChunk = 2048;
  std::vector<std::vector<CurvatureStencil::Entry>> chunk_entries((nv + kChunk - 1) / kChunk);
  std::vector<std::vector<Index>> chunk_counts(chunk_entries.size());
  std::vector<std::unique_ptr<BallWalker>> walkers(static_cast<std::size_t>(omp_get_max_threads()));
  for_chunks(nv, {}, [&](std::size_t chunk, std::size_t first, std::size_t last) {
    std::unique_ptr<BallWalker>& walker = walkers[std::size_t(omp_get_thread_num())];
    if (!walker)
      walker = std::make_unique<BallWalker>(positions, topology, float(stencil.radius),
                                            options.estimator);
    std::vector<CurvatureStencil::Entry>& entries = chunk_entries[chunk];
    std::vector<Index>& counts = chunk_counts[chunk];
    for (std::size_t i = first; i < last; ++i) {
      const std::size_t before = entries.size();
      const Index seed[1] = {stencil.order[i]};
      walker->walk(positions[seed[0]], seed, [&](Index e, float share) {
        entries.push_back({e, share});
      });
      counts.push_back(Index(entries.size() - before));
    }
  });
  stencil.position.resize(nv);
  for (std::size_t i = 0; i < nv; ++i)
    stencil.position[stencil.order[i]] = Index(i);
  stencil.offsets.reserve(nv + 1);
  stencil.offsets.push_back(0);
  std::size_t total = 0;
  for (const auto& e : chunk_entries)
    total += e.size();
  stencil.entries.reserve(total);
  for (std::size_t c = 0; c < chunk_entries.size(); ++c) {
    stencil.entries.insert(stencil.entries.end(), chunk_entries[c].begin(), chunk_entries[c].end());
    for (const Index n : chunk_counts[c])
      stencil.offsets.push_back(stencil.offsets.back() + n);
    std::vector<CurvatureStencil::Entry>().swap(chunk_entries[c]);
  }
  return stencil;
}

void evaluate_curvature(const CurvatureStencil& stencil, const TriangleMesh& mesh,
                        const MeshTopology& topology, const Array<glm::vec3>& face_normals,
                        const Array<glm::vec3>& vertex_normals, CurvatureField& field,
                        const Progress& progress) {
  const std::size_t nv = mesh.vertex_count();
  if (stencil.order.size() != nv || stencil.offsets.size() != nv + 1)
    throw std::invalid_argument("the curvature stencil belongs to another mesh");
  field.options = stencil.options;
  field.radius = stencil.radius;
  field.on_demand.reset();
  // The calling thread's, kept from pose to pose for its pages. (Named through a reference:
  // inside the parallel loop the thread_local's own name would mean each worker's copy.)
  thread_local Array<EdgeTerm> kept_edges;
  Array<EdgeTerm>& edges = kept_edges;
  edge_terms(mesh, topology, face_normals, stencil.options.signed_angles, edges);
  field.principal.resize(nv);
  for_chunks(nv, progress, [&](std::size_t, std::size_t first, std::size_t last) {
    for (std::size_t i = first; i < last; ++i) {
      TensorSums sums;
      for (Index k = stencil.offsets[i]; k < stencil.offsets[i + 1]; ++k) {
        const CurvatureStencil::Entry& entry = stencil.entries[k];
        sums.add(edges[entry.edge], entry.share);
      }
      const Index v = stencil.order[i];
      field.principal[v] = principal_curvature(sums.tensor(), vertex_normals[v]);
    }
  });
}

namespace detail {

struct OnDemandCurvature {
  const CurvatureStencil* stencil;  // a pose's balls; none: walked on the mesh itself
  const TriangleMesh& mesh;
  const MeshTopology& topology;
  const Array<glm::vec3>& face_normals;
  const Array<glm::vec3>& vertex_normals;
  Array<std::uint8_t> done;  // per vertex
  // Without a stencil: what compute_curvature() is given, and a walker made at the first read.
  double mean_edge_length = 0;
  const Array<Index>* visit_order = nullptr;
  std::unique_ptr<BallWalker> walker;
};

}  // namespace detail

CurvatureField curvature_on_demand(const CurvatureStencil& stencil, const TriangleMesh& mesh,
                                   const MeshTopology& topology,
                                   const Array<glm::vec3>& face_normals,
                                   const Array<glm::vec3>& vertex_normals,
                                   Array<PrincipalCurvature> storage) {
  const std::size_t nv = mesh.vertex_count();
  if (stencil.order.size() != nv || stencil.position.size() != nv)
    throw std::invalid_argument("the curvature stencil belongs to another mesh");
  CurvatureField field;
  field.options = stencil.options;
  field.radius = stencil.radius;
  field.principal = std::move(storage);
  field.principal.resize(nv);
  field.on_demand = std::make_shared<detail::OnDemandCurvature>(
      detail::OnDemandCurvature{&stencil,
                                mesh,
                                topology,
                                face_normals,
                                vertex_normals,
                                Array<std::uint8_t>(nv, 0),
                                0,
                                nullptr,
                                {}});
  return field;
}

CurvatureField curvature_on_demand(const TriangleMesh& mesh, const MeshTopology& topology,
                                   const Array<glm::vec3>& face_normals,
                                   const Array<glm::vec3>& vertex_normals,
                                   const CurvatureOptions& options, double mean_edge_length,
                                   const Array<Index>* visit_order) {
  const std::size_t nv = mesh.vertex_count();
  CurvatureField field;
  field.options = options;
  field.radius = resolve_curvature_radius(options, mean_edge_length);
  field.principal.resize(nv);
  field.on_demand = std::make_shared<detail::OnDemandCurvature>(
      detail::OnDemandCurvature{nullptr,
                                mesh,
                                topology,
                                face_normals,
                                vertex_normals,
                                Array<std::uint8_t>(nv, 0),
                                mean_edge_length,
                                visit_order,
                                {}});
  return field;
}

const PrincipalCurvature& CurvatureField::at(Index v) const {
  if (on_demand && !on_demand->done[v]) {
    detail::OnDemandCurvature& d = *on_demand;
    TensorSums sums;
    // The edge terms the whole field computes once, here for this ball's edges: the same bits.
    const auto add = [&](std::size_t edge, float share) {
      sums.add(edge_term(d.mesh, d.topology, d.face_normals, edge, options.signed_angles), share);
    };
    if (d.stencil) {
      const Index i = d.stencil->position[v];
      for (Index k = d.stencil->offsets[i]; k < d.stencil->offsets[i + 1]; ++k)
        add(d.stencil->entries[k].edge, d.stencil->entries[k].share);
    } else {
      if (!d.walker)
        d.walker = std::make_unique<BallWalker>(d.mesh.positions, d.topology, float(radius),
                                                options.estimator);
      const Index seed[1] = {v};
      d.walker->walk(d.mesh.positions[v], seed, add);
    }
    principal[v] = principal_curvature(sums.tensor(), d.vertex_normals[v]);
    on_demand->done[v] = 1;
  }
  return principal[v];
}

void CurvatureField::complete() const {
  if (!on_demand) return;
  const detail::OnDemandCurvature& d = *on_demand;
  CurvatureField whole;
  // Vertices already evaluated come out the same.
  if (d.stencil) {
    whole.principal = std::move(principal);
    evaluate_curvature(*d.stencil, d.mesh, d.topology, d.face_normals, d.vertex_normals, whole);
  } else {
    whole = compute_curvature(d.mesh, d.topology, d.face_normals, d.vertex_normals, options,
                              d.mean_edge_length, {}, d.visit_order);
  }
  principal = std::move(whole.principal);
  on_demand.reset();
}

CurvatureField::CurvatureField(const CurvatureField& other)
    : options(other.options), radius(other.radius) {
  other.complete();
  principal = other.principal;
}

CurvatureField& CurvatureField::operator=(const CurvatureField& other) {
  if (this != &other) {
    other.complete();
    options = other.options;
    radius = other.radius;
    principal = other.principal;
    on_demand.reset();
  }
  return *this;
}

PrincipalCurvature principal_curvature_at(const CurvatureField& field, const TriangleMesh& mesh,
                                          const Array<glm::vec3>& vertex_normals, Index face,
                                          double alpha, double beta) {
  const glm::uvec3& t = mesh.triangles[face];
  const float w[3] = {float(1.0 - alpha - beta), float(alpha), float(beta)};
  SymmetricTensor s;
  glm::vec3 n(0.f);
  for (int k = 0; k < 3; ++k) {
    const SymmetricTensor q = tangent_tensor(field.at(t[k]));
    s.xx += w[k] * q.xx;
    s.xy += w[k] * q.xy;
    s.xz += w[k] * q.xz;
    s.yy += w[k] * q.yy;
    s.yz += w[k] * q.yz;
    s.zz += w[k] * q.zz;
    n += w[k] * vertex_normals[t[k]];
  }
  return principal_curvature(s, n);
}

struct CurvatureProbe::Scratch {
  BallWalker walker;
};

CurvatureProbe::CurvatureProbe(const TriangleMesh& mesh, const MeshTopology& topology,
                               const Array<glm::vec3>& face_normals)
    : mesh_(mesh), topology_(topology), face_normals_(face_normals) {}

CurvatureProbe::~CurvatureProbe() = default;

PrincipalCurvature CurvatureProbe::at(Index face, const glm::vec3& point, const glm::vec3& normal,
                                      const CurvatureOptions& options) {
  const float radius = float(options.radius);
  const CurvatureEstimator estimator = options.estimator;
  if (!scratch_ || scratch_radius_ != radius || scratch_estimator_ != estimator) {
    scratch_ = std::make_unique<Scratch>(
        Scratch{BallWalker(mesh_.positions, topology_, radius, estimator)});
    scratch_radius_ = radius;
    scratch_estimator_ = estimator;
  }
  const glm::uvec3& t = mesh_.triangles[face];
  const Index seeds[3] = {t.x, t.y, t.z};
  // Dihedral angles only for the edges this ball reaches, each visited once.
  TensorSums sums;
  scratch_->walker.walk(point, seeds, [&](Index e, float share) {
    sums.add(edge_term(mesh_, topology_, face_normals_, e, options.signed_angles), share);
  });
  return principal_curvature(sums.tensor(), normal);
}

}  // namespace glint
