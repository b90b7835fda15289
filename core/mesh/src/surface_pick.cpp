#include "glint/mesh/surface_pick.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_set>

#include <glm/geometric.hpp>

#include "glint/mesh/face_clusters.hpp"

namespace glint {

std::optional<glm::vec3> intersect_triangle(const Ray& ray, const glm::vec3& p0,
                                            const glm::vec3& p1, const glm::vec3& p2) {
  const glm::vec3 e1 = p1 - p0, e2 = p2 - p0;
  const glm::vec3 p = glm::cross(ray.direction, e2);
  const float det = glm::dot(e1, p);
  if (std::abs(det) < 1e-20f) return std::nullopt;
  const float inv = 1.f / det;
  const glm::vec3 s = ray.origin - p0;
  const float beta = glm::dot(s, p) * inv;
  if (beta < 0.f || beta > 1.f) return std::nullopt;
  const glm::vec3 q = glm::cross(s, e1);
  const float gamma = glm::dot(ray.direction, q) * inv;
  if (gamma < 0.f || beta + gamma > 1.f) return std::nullopt;
  const float t = glm::dot(e2, q) * inv;
  if (!(t >= 0.f)) return std::nullopt;
  return glm::vec3(t, beta, gamma);
}

namespace {

SurfaceHit make_hit(const Surface& surface, const Ray& ray, Index face, const glm::vec3& tbg) {
  const glm::uvec3 t = surface.mesh().triangles[face];
  const auto& n = surface.vertex_normals();
  SurfaceHit hit;
  hit.face = face;
  hit.t = tbg.x;
  hit.alpha = tbg.y;
  hit.beta = tbg.z;
  hit.position = ray.origin + tbg.x * ray.direction;
  const glm::vec3 normal = (1.f - tbg.y - tbg.z) * n[t.x] + tbg.y * n[t.y] + tbg.z * n[t.z];
  const float length = glm::length(normal);
  hit.normal = length > 0.f ? normal / length : surface.face_normals()[face];
  return hit;
}

// Whether the ray passes within `radius` of `centre` at a parameter t ≥ 0 that can beat `best`.
bool ray_meets_sphere(const Ray& ray, float inv_length2, const glm::vec3& centre, float radius,
                      float best) {
  const glm::vec3 oc = centre - ray.origin;
  const float along = glm::dot(oc, ray.direction) * inv_length2;  // t of the closest approach
  const glm::vec3 closest = ray.origin + along * ray.direction - centre;
  if (glm::dot(closest, closest) > radius * radius) return false;
  // Entry parameter: the sphere is crossed around `along`, at most radius/|d| before it.
  const float reach = radius * std::sqrt(inv_length2);
  return along + reach >= 0.f && along - reach < best;
}

}  // namespace

std::optional<SurfaceHit> pick_surface_brute_force(const Surface& surface, const Ray& ray) {
  const TriangleMesh& mesh = surface.mesh();
  float best = std::numeric_limits<float>::infinity();
  std::optional<std::pair<Index, glm::vec3>> found;
  for (Index f = 0; f < mesh.face_count(); ++f) {
    const glm::uvec3 t = mesh.triangles[f];
    const auto hit =
        intersect_triangle(ray, mesh.positions[t.x], mesh.positions[t.y], mesh.positions[t.z]);
    if (hit && hit->x < best) {
      best = hit->x;
      found = {{f, *hit}};
    }
  }
  if (!found) return std::nullopt;
  return make_hit(surface, ray, found->first, found->second);
}

std::optional<SurfaceHit> pick_surface(const Surface& surface, const Ray& ray) {
  const float length2 = glm::dot(ray.direction, ray.direction);
  if (!(length2 > 0.f)) return std::nullopt;
  const float inv_length2 = 1.f / length2;
  // The clusters' copies of the pose, in their own numbering: a cluster's corners lie together.
  const FaceClusters& clusters = surface.clusters();
  const Array<glm::vec3>& positions = clusters.positions;
  float best = std::numeric_limits<float>::infinity();
  std::optional<std::pair<Index, glm::vec3>> found;
  for (const FaceCluster& c : clusters.clusters) {
    // The bounding sphere is padded by a relative epsilon: a ray grazing its rim must not miss
    // a triangle the brute force finds.
    if (!ray_meets_sphere(ray, inv_length2, c.centre, c.radius * 1.0001f + 1e-6f, best)) continue;
    for (Index k = c.first; k < c.last; ++k) {
      const glm::uvec3 t = clusters.corners[k];
      const auto hit = intersect_triangle(ray, positions[t.x], positions[t.y], positions[t.z]);
      if (hit && hit->x < best) {
        best = hit->x;
        found = {{clusters.faces[k], *hit}};
      }
    }
  }
  if (!found) return std::nullopt;
  return make_hit(surface, ray, found->first, found->second);
}

std::vector<Index> faces_under_brush(const Surface& surface, Index seed, const glm::vec3& centre,
                                     float radius) {
  const TriangleMesh& mesh = surface.mesh();
  const MeshTopology& topology = surface.topology();
  std::vector<Index> out;
  if (seed >= mesh.face_count()) return out;
  auto inside = [&](Index f) {
    const glm::uvec3 t = mesh.triangles[f];
    const glm::vec3 c = (mesh.positions[t.x] + mesh.positions[t.y] + mesh.positions[t.z]) / 3.f;
    return glm::dot(c - centre, c - centre) <= radius * radius;
  };
  std::vector<Index> stack{seed};
  std::unordered_set<Index> seen{seed};
  while (!stack.empty()) {
    const Index f = stack.back();
    stack.pop_back();
    // The seed is the face under the cursor: always painted, even when the brush is smaller.
    if (f != seed && !inside(f)) continue;
    out.push_back(f);
    for (int k = 0; k < 3; ++k) {
      const glm::uvec2 faces = topology.edge_faces[topology.face_edges[f][k]];
      for (const Index g : {faces.x, faces.y})
        if (g != kNoIndex && seen.insert(g).second) stack.push_back(g);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace glint
