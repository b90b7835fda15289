#pragma once
// The triangle mesh every other part of the core reads: flat arrays, one entry per vertex or
// per triangle, in the order the loader produced them.

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "glint/mesh/array.hpp"

namespace glint {

using Index = std::uint32_t;
inline constexpr Index kNoIndex = 0xffffffffu;

struct TriangleMesh {
  Array<glm::vec3> positions;
  Array<glm::uvec3> triangles;  // counter-clockwise seen from outside

  std::size_t vertex_count() const { return positions.size(); }
  std::size_t face_count() const { return triangles.size(); }
};

}  // namespace glint
