#pragma once
// Splits a polygon (corner indices into a position array) into triangles by ear clipping in the
// polygon's best-fit plane (Newell's normal), preferring the shortest diagonal at each step so
// that convex quads split along their short diagonal. Concave polygons come out right; a polygon
// with no ear (self-intersecting) falls back to a fan.

#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "glint/mesh/triangle_mesh.hpp"

namespace glint::detail {

void triangulate_polygon(std::span<const Index> polygon, const Array<glm::vec3>& positions,
                         Array<glm::uvec3>& triangles);

// Repeated corners, or an area that vanishes at double precision relative to the longest edge:
// a triangle the loaders drop (and count).
bool is_degenerate(const Array<glm::vec3>& positions, const glm::uvec3& triangle);

}  // namespace glint::detail
