#include "glint/mesh/closest_point.hpp"

#include <limits>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace glint {

glm::dvec2 closest_on_triangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                               const glm::dvec3& c) {
  // The regions of the triangle's corners, edges and face, in turn (Ericson, Real-Time Collision
  // Detection, 5.1.5).
  const glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return {0, 0};
  const glm::dvec3 bp = p - b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return {1, 0};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return {d1 / (d1 - d3), 0};
  const glm::dvec3 cp = p - c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return {0, 1};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return {0, d2 / (d2 - d6)};
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {1 - w, w};
  }
  const double denom = va + vb + vc;
  if (!(std::abs(denom) > 0)) return {0, 0};  // a degenerate triangle: its first corner
  return {vb / denom, vc / denom};
}

SurfacePoint closest_surface_point(const TriangleMesh& mesh, const glm::dvec3& p) {
  SurfacePoint best;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (Index f = 0; f < mesh.face_count(); ++f) {
    const glm::uvec3 t = mesh.triangles[f];
    const glm::dvec3 a = mesh.positions[t.x], b = mesh.positions[t.y], c = mesh.positions[t.z];
    const glm::dvec2 w = closest_on_triangle(p, a, b, c);
    const glm::dvec3 q = a + w.x * (b - a) + w.y * (c - a);
    const double d2 = glm::dot(q - p, q - p);
    if (d2 < best_d2) {
      best_d2 = d2;
      best = {std::uint32_t(f), float(w.x), float(w.y)};
    }
  }
  return best;
}

std::optional<glm::dvec3> surface_position(const TriangleMesh& mesh, const SurfacePoint& point) {
  if (point.face >= mesh.face_count()) return std::nullopt;
  const glm::uvec3 t = mesh.triangles[point.face];
  const glm::dvec3 p0 = mesh.positions[t.x], p1 = mesh.positions[t.y], p2 = mesh.positions[t.z];
  return p0 + double(point.alpha) * (p1 - p0) + double(point.beta) * (p2 - p0);
}

SurfacePoint pinned_between(const TriangleMesh& mesh, const SurfacePoint& from,
                            const SurfacePoint& to, float progress) {
  const std::optional<glm::dvec3> a = surface_position(mesh, from);
  const std::optional<glm::dvec3> b = surface_position(mesh, to);
  if (!a || !b || !(progress > 0)) return from;
  return closest_surface_point(mesh, glm::mix(*a, *b, double(progress)));
}

}  // namespace glint
