#pragma once
// Edges, incidence and adjacency of a triangle mesh, as flat arrays (compressed rows for the
// per-vertex lists). Built once per mesh; poses that move vertices keep the same topology.

#include <cstddef>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "glint/mesh/triangle_mesh.hpp"

namespace glint {

struct MeshTopology {
  Array<glm::uvec2> edges;       // (a, b) with a < b, sorted
  Array<glm::uvec2> edge_faces;  // first two incident faces; kNoIndex where fewer
  Array<std::uint32_t> edge_face_count;
  Array<glm::uvec3> face_edges;  // edge of (t[k], t[k+1]) for k = 0, 1, 2

  // Vertex v's neighbours are vertex_neighbors[vertex_offsets[v] .. vertex_offsets[v+1]), with
  // the connecting edge at the same position in vertex_edges.
  Array<Index> vertex_offsets;
  Array<Index> vertex_neighbors;
  Array<Index> vertex_edges;
  // Vertex v's incident faces: vertex_faces[vertex_face_offsets[v] .. vertex_face_offsets[v+1]).
  Array<Index> vertex_face_offsets;
  Array<Index> vertex_faces;

  Array<Index> face_component;  // connected component (through shared vertices) per face
  std::size_t component_count = 0;
  std::size_t boundary_edges = 0;      // one incident face
  std::size_t non_manifold_edges = 0;  // three or more incident faces
  std::size_t inconsistent_edges = 0;  // two faces traversing the edge in the same direction
  std::size_t isolated_vertices = 0;   // in no face

  bool is_boundary(std::size_t e) const { return edge_face_count[e] == 1; }
  bool is_manifold(std::size_t e) const { return edge_face_count[e] == 2; }
};

MeshTopology build_topology(const TriangleMesh& mesh);

}  // namespace glint
