#include "polygon_triangulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace glint::detail {

namespace {

glm::dvec3 newell_normal(std::span<const Index> polygon, const Array<glm::vec3>& positions) {
  glm::dvec3 n(0.0);
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const glm::dvec3 a = positions[polygon[i]];
    const glm::dvec3 b = positions[polygon[(i + 1) % polygon.size()]];
    n +=
        glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
  }
  return n;
}

double cross2(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

bool inside_triangle(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
  return cross2(a, b, p) >= 0 && cross2(b, c, p) >= 0 && cross2(c, a, p) >= 0;
}

}  // namespace

void triangulate_polygon(std::span<const Index> polygon, const Array<glm::vec3>& positions,
                         Array<glm::uvec3>& triangles) {
  // Ear clipping costs O(n²) per ear with the shortest-diagonal choice and O(n) per ear
  // without it; beyond a few thousand corners (never modelled by hand) the polygon is fanned.
  constexpr std::size_t kShortestDiagonalCorners = 16;
  constexpr std::size_t kMaxEarClippedCorners = 4096;
  if (polygon.size() == 3 || polygon.size() > kMaxEarClippedCorners) {
    for (std::size_t k = 1; k + 1 < polygon.size(); ++k)
      triangles.emplace_back(polygon[0], polygon[k], polygon[k + 1]);
    return;
  }
  // Project onto the plane by dropping the normal's dominant axis, keeping the winding positive.
  const glm::dvec3 n = newell_normal(polygon, positions);
  const glm::dvec3 an = glm::abs(n);
  const int drop = an.x >= an.y && an.x >= an.z ? 0 : (an.y >= an.z ? 1 : 2);
  const int u = (drop + 1) % 3, v = (drop + 2) % 3;
  const double orientation = n[drop] >= 0 ? 1.0 : -1.0;
  std::vector<glm::dvec2> p(polygon.size());
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const glm::vec3& q = positions[polygon[i]];
    p[i] = glm::dvec2(q[u], orientation * q[v]);
  }

  std::vector<std::size_t> ring(polygon.size());
  for (std::size_t i = 0; i < ring.size(); ++i)
    ring[i] = i;
  const bool choose_shortest = polygon.size() <= kShortestDiagonalCorners;
  std::size_t scan = 0;  // where the next search for an ear starts (first-ear mode)
  while (ring.size() > 3) {
    std::size_t best = ring.size();
    double best_length = std::numeric_limits<double>::infinity();
    for (std::size_t step = 0; step < ring.size(); ++step) {
      const std::size_t k = (scan + step) % ring.size();
      const std::size_t a = ring[(k + ring.size() - 1) % ring.size()], b = ring[k],
                        c = ring[(k + 1) % ring.size()];
      if (cross2(p[a], p[b], p[c]) <= 0) continue;  // reflex or flat corner
      bool empty = true;
      for (std::size_t m : ring) {
        // A corner visited twice (a bridge into a hole) is the same point, not an obstacle.
        if (polygon[m] == polygon[a] || polygon[m] == polygon[b] || polygon[m] == polygon[c])
          continue;
        if (inside_triangle(p[m], p[a], p[b], p[c])) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      const double length = glm::length(p[c] - p[a]);
      if (length < best_length) {
        best_length = length;
        best = k;
      }
      if (!choose_shortest) break;
    }
    if (best == ring.size()) break;  // no ear: self-intersecting or degenerate; fan the rest
    scan = best;
    const std::size_t a = ring[(best + ring.size() - 1) % ring.size()], b = ring[best],
                      c = ring[(best + 1) % ring.size()];
    triangles.emplace_back(polygon[a], polygon[b], polygon[c]);
    ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(best));
  }
  for (std::size_t k = 1; k + 1 < ring.size(); ++k)
    triangles.emplace_back(polygon[ring[0]], polygon[ring[k]], polygon[ring[k + 1]]);
}

bool is_degenerate(const Array<glm::vec3>& p, const glm::uvec3& t) {
  if (t.x == t.y || t.y == t.z || t.z == t.x) return true;
  const glm::dvec3 a = p[t.x], b = p[t.y], c = p[t.z];
  const double twice_area = glm::length(glm::cross(b - a, c - a));
  const double longest = std::max({glm::length(b - a), glm::length(c - b), glm::length(a - c)});
  return !(twice_area > 1e-12 * longest * longest);
}

}  // namespace glint::detail
