#pragma once
// The point of a triangle mesh nearest a point in space, with its face and barycentrics: where a
// surface-anchored highlight lands between two of its keys. Every triangle is tested (the
// nearest point of each by its Voronoi regions); ties go to the lower face.

#include <optional>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "glint/mesh/surface_point.hpp"
#include "glint/mesh/triangle_mesh.hpp"

namespace glint {

// The nearest point of triangle (a, b, c) to p, as weights (β, γ) of b and c.
glm::dvec2 closest_on_triangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                               const glm::dvec3& c);

// Requires a mesh with at least one face.
SurfacePoint closest_surface_point(const TriangleMesh& mesh, const glm::dvec3& p);

// Where a surface point lies; none when its face is not in the mesh.
std::optional<glm::dvec3> surface_position(const TriangleMesh& mesh, const SurfacePoint& point);

// A pinned layer's point between two pin keys: the surface point nearest the blend
// (1 − progress)·from + progress·to of the two keys' positions (`from` itself when either is not
// on the mesh or the blend has not begun).
SurfacePoint pinned_between(const TriangleMesh& mesh, const SurfacePoint& from,
                            const SurfacePoint& to, float progress);

}  // namespace glint
