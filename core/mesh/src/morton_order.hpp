#pragma once
// Spatially coherent orders: points sorted by the Morton (Z-order) code of their position in the
// bounding box, 10 bits per axis, with a radix sort. Visiting vertices or faces in this order
// keeps neighbourhoods in cache on meshes whose storage order is scattered.

#include <vector>

#include <glm/vec3.hpp>

#include "glint/mesh/triangle_mesh.hpp"

namespace glint::detail {

// Indices 0..points.size()-1 ordered by Morton code (ties keep index order).
Array<Index> morton_order(const Array<glm::vec3>& points);

}  // namespace glint::detail
