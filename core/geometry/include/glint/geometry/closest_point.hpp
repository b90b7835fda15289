#pragma once
// The point of a triangle mesh nearest a point in space, with its face and barycentrics: where a
// surface-anchored highlight lands between two of its keys. Every triangle is tested (the
// nearest point of each by its Voronoi regions); ties go to the lower face.

#include <glm/vec3.hpp>

#include "glint/geometry/highlight_document.hpp"
#include "glint/geometry/triangle_mesh.hpp"

namespace glint {

// The nearest point of triangle (a, b, c) to p, as weights (β, γ) of b and c.
glm::dvec2 closest_on_triangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                               const glm::dvec3& c);

// Requires a mesh with at least one face.
SurfacePoint closest_surface_point(const TriangleMesh& mesh, const glm::dvec3& p);

}  // namespace glint
