#include "glint/highlights/maximal_intensity.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <omp.h>
#include <tuple>

#include <glm/geometric.hpp>

#include "glint/mesh/elapsed.hpp"
#include "glint/mesh/parallel_chunks.hpp"

namespace glint {

namespace {

using Clock = std::chrono::steady_clock;

bool in_mask(const MaximaOptions& o, Index f) {
  return !o.face_mask || (*o.face_mask)[f] != 0;
}

// The cluster's bounding sphere lies wholly outside the search ball (with a margin for rounding,
// so that a face touching the ball is never skipped).
bool outside_ball(const MaximaOptions& o, const FaceCluster& cluster) {
  if (!o.within) return false;
  const double reach = double(cluster.radius) + o.within->radius;
  return glm::length(glm::dvec3(cluster.centre) - o.within->centre) > reach * (1 + 1e-6);
}

// The halfway vectors of a cluster's vertices all lie in this cone (cos_half = −1: unbounded).
NormalCone halfway_cone(const Illumination& illumination, const FaceCluster& cluster) {
  NormalCone cone;
  if (illumination.uniform_halfway()) {
    cone.axis = halfway_vector(illumination, cluster.centre);
    if (glm::length(cone.axis) > 0.f) cone.cos_half = 1.f;
    return cone;
  }
  // Directions from points of the bounding sphere towards a point lie within asin(ρ/d).
  auto direction_cone = [&](bool at_point, const glm::vec3& v, glm::vec3& axis, float& sin_half) {
    if (!at_point) {
      axis = v;
      sin_half = 0.f;
      return true;
    }
    const glm::vec3 d = v - cluster.centre;
    const float distance = glm::length(d);
    if (!(distance > cluster.radius * 1.01f)) return false;
    axis = d / distance;
    sin_half = cluster.radius / distance;
    return true;
  };
  glm::vec3 al, av;
  float sl, sv;
  if (!direction_cone(illumination.light.kind == Light::Kind::Point, illumination.light.vector, al,
                      sl)
      || !direction_cone(illumination.viewer.kind == Viewer::Kind::Perspective,
                         illumination.viewer.vector, av, sv))
    return cone;
  // |L − aL| ≤ 2 sin(θL/2) and likewise for V, so L + V stays within e of aL + aV.
  auto chord = [](float s) {
    return std::sqrt(std::max(0.f, 2.f * (1.f - std::sqrt(1.f - s * s))));
  };
  const float e = chord(sl) + chord(sv);
  const glm::vec3 u0 = al + av;
  const float m = glm::length(u0);
  if (!(e < 0.99f * m)) return cone;
  cone.axis = u0 / m;
  cone.sin_half = std::min(1.f, e / m * (1.f + 1e-5f) + 1e-6f);
  cone.cos_half = std::sqrt(1.f - cone.sin_half * cone.sin_half);
  return cone;
}

// Largest distance between the cone's axis and a unit vector inside it: 2 sin(θ/2).
float cone_chord(const NormalCone& cone) {
  return std::sqrt(std::max(0.f, 2.f * (1.f - cone.cos_half))) * (1.f + 1e-5f) + 1e-7f;
}

enum class Facing { AllBack, AllFront, Mixed };

Facing classify_facing(const NormalCone& faces, const NormalCone& halfway) {
  if (faces.cos_half <= 0.f || halfway.cos_half <= 0.f) return Facing::Mixed;
  // θ = θF + θH; every face is back-facing when the axes are more than 90° + θ apart and
  // front-facing when they are less than 90° − θ apart.
  const float cos_sum = faces.cos_half * halfway.cos_half - faces.sin_half * halfway.sin_half;
  if (cos_sum <= 0.f) return Facing::Mixed;
  const float sin_sum = faces.sin_half * halfway.cos_half + faces.cos_half * halfway.sin_half;
  const float c = glm::dot(faces.axis, halfway.axis);
  if (c < -sin_sum - 1e-6f) return Facing::AllBack;
  if (c >= sin_sum + 1e-6f) return Facing::AllFront;
  return Facing::Mixed;
}

// True when no point of the set can satisfy the acceptance. The interpolated normals stay in
// their cone (θN) up to the barycentric slack, the halfway vectors in theirs (θH), and cones an
// angle φ apart keep N(x) and H(x) at least cos θN · sin φ − 4·slack apart; the slack is the
// tolerance itself, so the set is culled when cos θN · sin φ > 5·tolerance, i.e. when the axes are
// more than α + θH apart with α = θN + asin(5·tolerance / cos θN) precomputed per pose. Moving
// halfway vectors (θH > 0) add up to 2 sin²θH to the tolerance, which widens θH a little.
bool bounds_direction_cull(const NormalBounds& bounds, const NormalCone& halfway) {
  if (bounds.direction_cos < -1.f || halfway.cos_half <= 0.f) return false;
  const float c = glm::dot(bounds.vertex_normals.axis, halfway.axis);
  constexpr float kRounding = 1e-6f;  // float error of the dot products and the precomputed cosine
  if (halfway.sin_half == 0.f) return c < bounds.direction_cos - kRounding;
  const float s2 = halfway.sin_half * halfway.sin_half;
  const float extra_q = 5.f * 2.f * s2 / bounds.vertex_normals.cos_half;
  if (extra_q > 0.1f) return false;
  // asin grows at most 1.25× faster than its argument below 0.6 (q < 0.5 before widening).
  const float sin_beta = std::min(1.f, halfway.sin_half + 1.25f * extra_q);
  const float cos_beta = std::sqrt(1.f - sin_beta * sin_beta);
  if (bounds.direction_sin * cos_beta + bounds.direction_cos * sin_beta < 0.f
      && bounds.direction_cos * cos_beta - bounds.direction_sin * sin_beta < 0.f)
    return false;  // α + β beyond π
  return c < bounds.direction_cos * cos_beta - bounds.direction_sin * sin_beta - kRounding;
}

}  // namespace

// The arrays one frame reads, fetched from the surface once (its accessors lock).
struct detail::MaximaFrame {
  const TriangleMesh& mesh;
  const Array<glm::vec3>& vertex_normals;
  const Array<glm::vec3>& face_normals;
  const Illumination& illumination;
  const Array<glm::vec3>* halfway;  // per vertex, or evaluated on the fly when null

  FaceSample sample(Index f) const {
    const glm::uvec3& t = mesh.triangles[f];
    FaceSample s;
    for (int k = 0; k < 3; ++k) {
      s.p[k] = mesh.positions[t[k]];
      s.n[k] = vertex_normals[t[k]];
      s.h[k] = halfway ? (*halfway)[t[k]] : halfway_vector(illumination, mesh.positions[t[k]]);
    }
    s.face_normal = face_normals[f];
    return s;
  }
  // The same for the face at `i` in cluster order, from the clusters' copies of the pose.
  FaceSample sample(const FaceClusters& fc, Index i) const {
    const glm::uvec3& t = fc.corners[i];
    FaceSample s;
    for (int k = 0; k < 3; ++k) {
      s.p[k] = fc.positions[t[k]];
      s.n[k] = fc.vertex_normals[t[k]];
      s.h[k] = halfway_vector(illumination, fc.positions[t[k]]);
    }
    s.face_normal = fc.face_normals[i];
    return s;
  }
};

namespace {

struct CullCounts {
  std::size_t faces = 0, after_facing = 0, after_direction = 0;
};

// The per-face tests for faces [first, last) of the cluster order whose group the bounds could
// not decide. `facing` is the group's class; `direction_culled` whether its cone already culls.
void scan_faces(const detail::MaximaFrame& frame, const FaceClusters& fc,
                const MaximaOptions& options, const NormalCone& cone, bool uniform,
                const glm::vec3& uniform_h, Index first, Index last, Facing facing,
                bool direction_culled, CullCounts& counts, Array<Index>& survivors) {
  // `survivors` gets positions in cluster order.
  for (Index i = first; i < last; ++i) {
    const Index f = fc.faces[i];
    if (!in_mask(options, f)) continue;
    const glm::uvec3 t = fc.corners[i];  // into the cluster-order copies of the pose
    FaceCorners<float> corners;
    corners.face_normal = fc.face_normals[i];
    bool have_halfway = false;
    auto load_halfway = [&] {
      for (int k = 0; k < 3; ++k)
        corners.h[k] = uniform ? uniform_h : halfway_vector(frame.illumination, fc.positions[t[k]]);
      have_halfway = true;
    };
    if (facing == Facing::Mixed) {
      // Against the cluster's halfway cone first; the corners' own vectors only when it cannot
      // decide (a face within θH of edge-on).
      const float s = glm::dot(corners.face_normal, cone.axis);
      const float margin = cone.sin_half + 1e-5f;
      if (cone.cos_half <= 0.f || (s < margin && s >= -margin)) {
        load_halfway();
        if (facing_test_culls(corners)) continue;
      } else if (s < -margin) {
        continue;
      }
    }
    ++counts.after_facing;
    if (direction_culled) continue;
    for (int k = 0; k < 3; ++k)
      corners.n[k] = fc.vertex_normals[t[k]];
    if (!have_halfway) {
      // The cone's axis stands in for the corners' vectors; only undecided faces pay for
      // evaluating them.
      for (int k = 0; k < 3; ++k)
        corners.h[k] = cone.axis;
      if (uniform) {
        have_halfway = true;
      } else if (cone.cos_half > 0.f && direction_test_culls(corners, cone_chord(cone))) {
        continue;
      }
    }
    if (!have_halfway) load_halfway();
    if (direction_test_culls(corners)) continue;
    ++counts.after_direction;
    survivors.push_back(i);
  }
}

}  // namespace

void MaximaFinder::cull(const detail::MaximaFrame& frame, const FaceClusters& fc,
                        const MaximaOptions& options) {
  const Illumination& illumination = frame.illumination;
  const bool uniform = illumination.uniform_halfway();
  const glm::vec3 uniform_h = halfway_vector(illumination, glm::vec3(0.f));
  const auto start = Clock::now();
  cones_.resize(fc.clusters.size());
  const int threads = fc.clusters.size() > 4096 ? omp_get_max_threads() : 1;
  const auto n = static_cast<std::ptrdiff_t>(fc.clusters.size());
  if (!uniform) {
#pragma omp parallel for schedule(static) num_threads(threads)
    for (std::ptrdiff_t c = 0; c < n; ++c)
      if (!outside_ball(options, fc.clusters[c]))
        cones_[c] = halfway_cone(illumination, fc.clusters[c]);
  }
  stats_.halfway_ms = ms_since(start);

  const auto cull_start = Clock::now();
  NormalCone uniform_cone;
  uniform_cone.axis = uniform_h;
  if (glm::length(uniform_h) > 0.f) uniform_cone.cos_half = 1.f;
  // Chunks of clusters, taken by whichever thread is free (their costs differ widely); each
  // chunk keeps its own survivors, joined in chunk order below, so who culled what does not show.
  constexpr std::size_t kClustersPerChunk = 64;
  const std::size_t chunks = (std::size_t(n) + kClustersPerChunk - 1) / kClustersPerChunk;
  if (chunk_survivors_.size() < chunks) chunk_survivors_.resize(chunks);
  std::vector<CullCounts> worker_counts(static_cast<std::size_t>(chunk_workers(threads)));
  auto cull_chunk = [&](std::size_t chunk, int worker) {
    Array<Index>& mine = chunk_survivors_[chunk];
    mine.clear();
    CullCounts& counts = worker_counts[std::size_t(worker)];
    const auto end = std::min(n, std::ptrdiff_t((chunk + 1) * kClustersPerChunk));
    for (auto c = std::ptrdiff_t(chunk * kClustersPerChunk); c < end; ++c) {
      const FaceCluster& cluster = fc.clusters[c];
      if (outside_ball(options, cluster)) continue;
      const NormalCone& cone = uniform ? uniform_cone : cones_[c];
      std::size_t size = cluster.last - cluster.first;
      if (options.face_mask) {
        size = 0;
        for (Index i = cluster.first; i < cluster.last; ++i)
          size += in_mask(options, fc.faces[i]);
        if (size == 0) continue;
      }
      counts.faces += size;
      const Facing facing = classify_facing(cluster.bounds.face_normals, cone);
      if (facing == Facing::AllBack) continue;
      const bool direction_culled = bounds_direction_cull(cluster.bounds, cone);
      if (facing == Facing::AllFront && direction_culled) {
        counts.after_facing += size;
        continue;
      }
      // The cluster is undecided: try its groups, then their faces.
      for (Index g_first = cluster.first; g_first < cluster.last;
           g_first += Index(kFacesPerGroup)) {
        const Index g_last = std::min(cluster.last, g_first + Index(kFacesPerGroup));
        const NormalBounds& group = fc.groups[g_first / kFacesPerGroup];
        const Facing group_facing =
            facing == Facing::Mixed ? classify_facing(group.face_normals, cone) : facing;
        if (group_facing == Facing::AllBack) continue;
        const bool group_culled = direction_culled || bounds_direction_cull(group, cone);
        if (group_facing == Facing::AllFront && group_culled) {
          for (Index i = g_first; i < g_last; ++i)
            counts.after_facing += in_mask(options, fc.faces[i]);
          continue;
        }
        scan_faces(frame, fc, options, cone, uniform, uniform_h, g_first, g_last, group_facing,
                   group_culled, counts, mine);
      }
    }
  };
  for_each_chunk(chunks, threads, cull_chunk);
  CullCounts total;
  for (const CullCounts& counts : worker_counts) {
    total.faces += counts.faces;
    total.after_facing += counts.after_facing;
    total.after_direction += counts.after_direction;
  }
  // Chunk after chunk: in cluster order, whoever culled what.
  survivors_.clear();
  for (std::size_t chunk = 0; chunk < chunks; ++chunk)
    survivors_.insert(survivors_.end(), chunk_survivors_[chunk].begin(),
                      chunk_survivors_[chunk].end());
  survivor_clusters_ = &fc;
  stats_.faces = total.faces;
  stats_.after_facing_test = total.after_facing;
  stats_.after_direction_test = total.after_direction;
  stats_.cull_ms = ms_since(cull_start);
}

void MaximaFinder::solve(const detail::MaximaFrame& frame, const MaximaOptions& options) {
  const auto start = Clock::now();
  const auto n = static_cast<std::ptrdiff_t>(survivors_.size());
  const int threads = n > 4096 ? omp_get_max_threads() : 1;
  // In chunks of faces, joined in chunk order: the candidates' order is the survivors' whoever
  // solved them.
  constexpr std::size_t kFacesPerChunk = 512;
  const std::size_t chunks = (std::size_t(n) + kFacesPerChunk - 1) / kFacesPerChunk;
  if (chunk_found_.size() < chunks) chunk_found_.resize(chunks);
  auto solve_chunk = [&](std::size_t chunk, int) {
    std::vector<IntensityMaximum>& mine = chunk_found_[chunk];
    mine.clear();
    const std::size_t end = std::min(std::size_t(n), (chunk + 1) * kFacesPerChunk);
    for (std::size_t i = chunk * kFacesPerChunk; i < end; ++i) {
      const Index at = survivors_[i];
      const Index f = survivor_clusters_ ? survivor_clusters_->faces[at] : at;
      if (auto m = solve_face(
              survivor_clusters_ ? frame.sample(*survivor_clusters_, at) : frame.sample(f), f,
              options.exact);
          m && lit_and_seen(frame.illumination, *m))
        mine.push_back(*m);
    }
  };
  for_each_chunk(chunks, threads, solve_chunk);
  candidates_.clear();
  for (std::size_t chunk = 0; chunk < chunks; ++chunk)
    candidates_.insert(candidates_.end(), chunk_found_[chunk].begin(), chunk_found_[chunk].end());
  stats_.solved = survivors_.size();
  stats_.accepted = candidates_.size();
  stats_.solve_ms = ms_since(start);
}

const Array<Index>& MaximaFinder::solved_faces() const {
  if (!survivor_clusters_) return survivors_;
  if (solved_faces_.size() != survivors_.size()) {
    solved_faces_.resize(survivors_.size());
    for (std::size_t i = 0; i < survivors_.size(); ++i)
      solved_faces_[i] = survivor_clusters_->faces[survivors_[i]];
    std::sort(solved_faces_.begin(), solved_faces_.end());
  }
  return solved_faces_;
}

void MaximaFinder::merge_adjacent(const TriangleMesh& mesh) {
  // Candidates whose faces share a vertex are one maximum: keep the smallest residual.
  const std::size_t k = candidates_.size();
  std::vector<std::pair<Index, Index>> corners;  // (vertex, candidate)
  corners.reserve(3 * k);
  for (std::size_t i = 0; i < k; ++i)
    for (int c = 0; c < 3; ++c)
      corners.emplace_back(mesh.triangles[candidates_[i].face][c], Index(i));
  std::sort(corners.begin(), corners.end());
  Array<Index> parent(k);
  std::iota(parent.begin(), parent.end(), Index{0});
  auto root = [&](Index x) {
    while (parent[x] != x)
      x = parent[x] = parent[parent[x]];
    return x;
  };
  for (std::size_t i = 1; i < corners.size(); ++i)
    if (corners[i].first == corners[i - 1].first) {
      const Index a = root(corners[i].second), b = root(corners[i - 1].second);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  auto better = [](const IntensityMaximum& x, const IntensityMaximum& y) {
    return x.residual != y.residual ? x.residual < y.residual : x.face < y.face;
  };
  Array<Index> best(k, kNoIndex);
  group_.resize(k);
  for (std::size_t i = 0; i < k; ++i) {
    const Index r = group_[i] = root(Index(i));
    if (best[r] == kNoIndex || better(candidates_[i], candidates_[best[r]])) best[r] = Index(i);
  }
  std::vector<Index> order;
  for (std::size_t i = 0; i < k; ++i)
    if (best[i] != kNoIndex) order.push_back(Index(i));
  std::sort(order.begin(), order.end(),
            [&](Index a, Index b) { return better(candidates_[best[a]], candidates_[best[b]]); });
  maxima_.clear();
  maximum_group_.clear();
  for (const Index r : order) {
    maxima_.push_back(candidates_[best[r]]);
    maximum_group_.push_back(r);
  }
}

std::optional<IntensityMaximum> MaximaFinder::nearest(const Surface& surface,
                                                      const Illumination& illumination,
                                                      const glm::dvec3& target, double radius,
                                                      MaximaOptions options) {
  auto key = [&](const IntensityMaximum& m) {
    return std::tuple(glm::length(m.position - target), m.residual, m.face);
  };
  MaximaStats total;
  auto add = [&] {
    total.faces += stats_.faces;
    total.after_facing_test += stats_.after_facing_test;
    total.after_direction_test += stats_.after_direction_test;
    total.solved += stats_.solved;
    total.accepted += stats_.accepted;
    total.halfway_ms += stats_.halfway_ms;
    total.cull_ms += stats_.cull_ms;
    total.solve_ms += stats_.solve_ms;
    total.total_ms += stats_.total_ms;
  };
  std::optional<IntensityMaximum> best;
  const TriangleMesh& mesh = surface.mesh();
  for (int attempt = 0; options.cull && radius > 0 && attempt < 3; ++attempt, radius *= 4) {
    options.within = SearchBall{target, radius};
    find(surface, illumination, options);
    add();
    // A group with a corner outside the ball may go on through faces that were not searched.
    Array<std::uint8_t> open(candidates_.size(), 0);
    for (std::size_t i = 0; i < candidates_.size(); ++i)
      for (int c = 0; c < 3; ++c)
        if (glm::length(glm::dvec3(mesh.positions[mesh.triangles[candidates_[i].face][c]]) - target)
            > radius)
          open[group_[i]] = 1;
    double open_distance = radius;  // nothing not searched lies nearer
    for (std::size_t i = 0; i < candidates_.size(); ++i)
      if (open[group_[i]])
        open_distance = std::min(open_distance, glm::length(candidates_[i].position - target));
    best.reset();
    for (std::size_t j = 0; j < maxima_.size(); ++j)
      if (!open[maximum_group_[j]] && (!best || key(maxima_[j]) < key(*best))) best = maxima_[j];
    if (best && glm::length(best->position - target) < open_distance) {
      stats_ = total;
      return best;
    }
  }
  options.within.reset();
  find(surface, illumination, options);
  add();
  best.reset();
  for (const IntensityMaximum& m : maxima_)
    if (!best || key(m) < key(*best)) best = m;
  stats_ = total;
  return best;
}

const std::vector<IntensityMaximum>& MaximaFinder::find(const Surface& surface,
                                                        const Illumination& illumination,
                                                        const MaximaOptions& options) {
  // Derived data is fetched before timing starts: it belongs to the pose, not the frame.
  const detail::MaximaFrame frame{surface.mesh(), surface.vertex_normals(), surface.face_normals(),
                                  illumination, options.cull ? nullptr : &halfway_};
  const FaceClusters* clusters = options.cull ? &surface.clusters() : nullptr;
  const auto start = Clock::now();
  stats_ = {};
  survivor_clusters_ = nullptr;
  solved_faces_.clear();
  if (clusters) {
    cull(frame, *clusters, options);
  } else {
    const auto halfway_start = Clock::now();
    compute_halfway_vectors(illumination, surface.mesh().positions, halfway_);
    stats_.halfway_ms = ms_since(halfway_start);
    survivors_.clear();
    for (Index f = 0; f < surface.mesh().face_count(); ++f)
      if (in_mask(options, f)) survivors_.push_back(f);
    stats_.faces = stats_.after_facing_test = stats_.after_direction_test = survivors_.size();
  }
  solve(frame, options);
  merge_adjacent(surface.mesh());
  stats_.total_ms = ms_since(start);
  return maxima_;
}

}  // namespace glint
