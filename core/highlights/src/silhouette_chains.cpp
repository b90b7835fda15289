#include "glint/highlights/silhouette_chains.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <omp.h>

#include <glm/geometric.hpp>

namespace glint {
namespace {

// Whether every point strictly between a and b lies within `tolerance` of the segment a–b.
bool run_fits(const glm::dvec3* points, std::size_t a, std::size_t b, double tolerance) {
  const glm::dvec3 ab = points[b] - points[a];
  const double length2 = glm::dot(ab, ab);
  const double tolerance2 = tolerance * tolerance;
  for (std::size_t i = a + 1; i < b; ++i) {
    const glm::dvec3 aq = points[i] - points[a];
    const double t = length2 > 0.0 ? std::clamp(glm::dot(aq, ab) / length2, 0.0, 1.0) : 0.0;
    const glm::dvec3 off = aq - t * ab;
    if (glm::dot(off, off) > tolerance2) return false;
  }
  return true;
}

// One chain (silhouette vertex numbers) simplified into `out`. `eye` holds the eye-space
// positions; `screen` is scratch.
void simplify_chain(const Index* chain, std::size_t n, const std::vector<glm::dvec3>& eye,
                    const ScreenMapping& mapping, const ChainSimplification& options,
                    std::vector<glm::dvec3>& screen, std::vector<glm::uvec2>& out) {
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i)
    nearest = std::min(nearest, -eye[chain[i]].z);
  if (mapping.perspective && !(nearest > 0.0)) {
    // Part of the chain is at or behind the eye: it has no place on screen to simplify in.
    for (std::size_t i = 0; i + 1 < n; ++i)
      out.push_back({chain[i], chain[i + 1]});
    return;
  }
  // Depth in pixels at the chain's nearest point (the strictest scale along it), scaled so that
  // one distance test holds both tolerances.
  const double depth_scale =
      options.tolerance_px / std::max(options.depth_tolerance_px, options.tolerance_px);
  const double depth_pixels =
      (mapping.perspective ? mapping.pixels_per_unit / nearest : mapping.pixels_per_unit)
      * depth_scale;
  screen.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec3& p = eye[chain[i]];
    const double s = mapping.perspective ? mapping.pixels_per_unit / -p.z : mapping.pixels_per_unit;
    screen[i] = glm::dvec3(p.x * s, p.y * s, p.z * depth_pixels);
  }
  // Greedy: from each kept vertex, the farthest vertex along the chain whose segment passes
  // within the tolerance of every vertex between.
  std::size_t a = 0;
  while (a + 1 < n) {
    std::size_t b = a + 1;
    while (b + 1 < n && b + 1 - a <= std::size_t(options.max_run)
           && run_fits(screen.data(), a, b + 1, options.tolerance_px))
      ++b;
    out.push_back({chain[a], chain[b]});
    a = b;
  }
}

}  // namespace

const Array<glm::uvec2>& SilhouetteChains::simplify(const Array<glm::uvec2>& edges,
                                                    const Array<glm::vec3>& positions,
                                                    const ScreenMapping& mapping,
                                                    const ChainSimplification& options) {
  result_.clear();
  // The silhouette's vertices numbered in order of appearance, with their eye positions.
  numbering_.start(positions.size());
  edges_.resize(edges.size());
  for (std::size_t e = 0; e < edges.size(); ++e)
    edges_[e] = {numbering_(edges[e].x), numbering_(edges[e].y)};
  const std::vector<Index>& global = numbering_.vertices();
  const std::size_t nv = global.size();
  eye_.resize(nv);
  degree_.assign(nv, 0);
  incident_.resize(nv);
  const auto nv_signed = static_cast<std::ptrdiff_t>(nv);
#pragma omp parallel for schedule(static) if (nv > 16384)
  for (std::ptrdiff_t v = 0; v < nv_signed; ++v)
    eye_[std::size_t(v)] = glm::dvec3(
        mapping.world_to_eye * glm::dvec4(glm::dvec3(positions[global[std::size_t(v)]]), 1.0));
  for (std::size_t e = 0; e < edges_.size(); ++e)
    for (const Index v : {edges_[e].x, edges_[e].y})
      if (degree_[v]++ < 2) incident_[v][degree_[v] - 1] = Index(e);

  // Chains: from an edge, on through vertices with exactly two edges. A walk meets no edge of
  // an earlier chain (those end only at vertices without two edges); it stops at its own first
  // edge when the chain is closed.
  visited_.assign(edges_.size(), 0);
  chains_.clear();
  chain_starts_.clear();
  auto walk = [&](Index v, Index edge, Index first, auto&& push) {
    while (degree_[v] == 2) {
      const Index next = incident_[v].x == edge ? incident_[v].y : incident_[v].x;
      if (next == first) return true;
      visited_[next] = 1;
      const glm::uvec2& e = edges_[next];
      v = e.x == v ? e.y : e.x;
      push(v);
      edge = next;
    }
    return false;
  };
  for (std::size_t e = 0; e < edges_.size(); ++e) {
    if (visited_[e]) continue;
    visited_[e] = 1;
    const Index first = Index(e);
    forward_.assign({edges_[e].x, edges_[e].y});
    backward_.clear();
    const bool closed = walk(edges_[e].y, first, first, [&](Index v) { forward_.push_back(v); });
    if (!closed) walk(edges_[e].x, first, first, [&](Index v) { backward_.push_back(v); });
    chain_starts_.push_back(chains_.size());
    chains_.insert(chains_.end(), backward_.rbegin(), backward_.rend());
    chains_.insert(chains_.end(), forward_.begin(), forward_.end());
  }
  chain_starts_.push_back(chains_.size());

  // Each chain on its own: in parallel, then in chain order.
  const auto count = static_cast<std::ptrdiff_t>(chain_starts_.size() - 1);
  const int threads = edges_.size() > 16384 ? omp_get_max_threads() : 1;
  thread_results_.resize(std::size_t(threads));
#pragma omp parallel num_threads(threads)
  {
    std::vector<glm::uvec2>& mine = thread_results_[std::size_t(omp_get_thread_num())];
    mine.clear();
    std::vector<glm::dvec3> screen;
#pragma omp for schedule(static)
    for (std::ptrdiff_t c = 0; c < count; ++c) {
      const std::size_t begin = chain_starts_[std::size_t(c)];
      simplify_chain(chains_.data() + begin, chain_starts_[std::size_t(c) + 1] - begin, eye_,
                     mapping, options, screen, mine);
    }
  }
  for (const std::vector<glm::uvec2>& part : thread_results_)
    for (const glm::uvec2& s : part)
      result_.push_back({global[s.x], global[s.y]});
  return result_;
}

}  // namespace glint
