#include "glint/io/mesh_report.hpp"

#include <limits>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace glint {

MeshReport describe_mesh(const TriangleMesh& mesh, const MeshTopology& topology,
                         const LoadReport& load, const OrientationReport& orientation) {
  MeshReport r;
  r.vertices = mesh.vertex_count();
  r.faces = mesh.face_count();
  r.edges = topology.edges.size();
  r.boundary_edges = topology.boundary_edges;
  r.components = topology.component_count;
  r.non_manifold_edges = topology.non_manifold_edges;
  r.degenerate_faces_removed = load.degenerate_faces_removed;
  r.isolated_vertices = topology.isolated_vertices;
  r.bbox = bounding_box(mesh);
  r.mean_edge_length = mean_edge_length(mesh, topology);
  r.warnings = load.warnings;
  for (std::string& line : describe(orientation))
    r.warnings.push_back(std::move(line));
  if (load.polygons_triangulated > 0)
    r.warnings.push_back(std::to_string(load.polygons_triangulated)
                         + " polygons with more than three corners were triangulated");
  if (topology.non_manifold_edges > 0)
    r.warnings.push_back(std::to_string(topology.non_manifold_edges)
                         + " non-manifold edges (three or more faces): curvature ignores them");
  if (topology.inconsistent_edges > 0)
    r.warnings.push_back(std::to_string(topology.inconsistent_edges)
                         + " edges where neighbouring faces disagree on orientation");
  if (topology.isolated_vertices > 0)
    r.warnings.push_back(std::to_string(topology.isolated_vertices)
                         + " vertices belong to no face");
  return r;
}

}  // namespace glint
