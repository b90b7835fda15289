#pragma once
// The vertices a part of a mesh uses (silhouette edges, say), numbered 0, 1, 2, … in order of
// first use, so that the part can live in compact arrays of its own. The per-vertex storage is
// kept between numberings and stamped with the numbering that wrote it, so a new numbering
// clears nothing per vertex of the mesh.

#include <algorithm>
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

#include "glint/mesh/triangle_mesh.hpp"

namespace glint {

class VertexNumbering {
 public:
  // Starts a numbering of the vertices of a mesh with `vertex_count` of them.
  void start(std::size_t vertex_count) {
    if (slots_.size() != vertex_count) {
      slots_.assign(vertex_count, glm::uvec2(0));
      stamp_ = 0;
    }
    if (++stamp_ == 0) {  // wrapped: stamps of four billion numberings ago would match
      std::fill(slots_.begin(), slots_.end(), glm::uvec2(0));
      stamp_ = 1;
    }
    vertices_.clear();
  }
  // The number of mesh vertex `v`, given at its first use in this numbering.
  Index operator()(Index v) {
    glm::uvec2& slot = slots_[v];  // (stamp, number)
    if (slot.x != stamp_) {
      slot = {stamp_, Index(vertices_.size())};
      vertices_.push_back(v);
    }
    return slot.y;
  }
  // The mesh vertex of each number.
  const std::vector<Index>& vertices() const { return vertices_; }

 private:
  std::vector<glm::uvec2> slots_;
  std::uint32_t stamp_ = 0;
  std::vector<Index> vertices_;
};

}  // namespace glint
