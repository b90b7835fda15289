#pragma once
// What `glint info` reports about a loaded mesh: counts, defects and size.

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "glint/io/mesh_io.hpp"
#include "glint/mesh/bounds.hpp"
#include "glint/mesh/mesh_topology.hpp"
#include "glint/mesh/orientation.hpp"

namespace glint {

struct MeshReport {
  std::size_t vertices = 0;
  std::size_t faces = 0;
  std::size_t edges = 0;
  std::size_t boundary_edges = 0;
  std::size_t components = 0;
  std::size_t non_manifold_edges = 0;
  std::size_t degenerate_faces_removed = 0;
  std::size_t isolated_vertices = 0;
  BoundingBox bbox;
  double mean_edge_length = 0.0;
  std::vector<std::string> warnings;
};

MeshReport describe_mesh(const TriangleMesh& mesh, const MeshTopology& topology,
                         const LoadReport& load, const OrientationReport& orientation = {});

}  // namespace glint
