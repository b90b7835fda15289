#pragma once
// The surface point under a ray (the cursor's ray in the viewport): the nearest triangle hit,
// with its barycentric coordinates. The face clusters' bounding spheres reject most of the mesh
// before single triangles are tested; brute force over every triangle is the oracle.

#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "glint/mesh/surface.hpp"

namespace glint {

struct Ray {
  glm::vec3 origin{0.f};
  glm::vec3 direction{0.f, 0.f, -1.f};  // need not be unit
};

struct SurfaceHit {
  Index face = 0;
  float alpha = 0, beta = 0;  // weights of the face's second and third corners
  float t = 0;                // origin + t·direction
  glm::vec3 position{0.f};
  glm::vec3 normal{0.f};  // the interpolated vertex normal, unit
};

// Both faces of a triangle count (a ray may start inside a character's open mesh).
std::optional<SurfaceHit> pick_surface(const Surface& surface, const Ray& ray);
std::optional<SurfaceHit> pick_surface_brute_force(const Surface& surface, const Ray& ray);

// The faces a round brush of `radius` around `centre` covers on the surface part it touches:
// faces reachable from `seed` across shared edges whose centroid lies within the radius (a
// brush on an arm does not paint the body behind it). Sorted.
std::vector<Index> faces_under_brush(const Surface& surface, Index seed, const glm::vec3& centre,
                                     float radius);

// Möller–Trumbore: t and the weights (β, γ) of corners 1 and 2, or nothing.
std::optional<glm::vec3> intersect_triangle(const Ray& ray, const glm::vec3& p0,
                                            const glm::vec3& p1, const glm::vec3& p2);

}  // namespace glint
