#pragma once
// Face normals and angle-weighted vertex normals (Thürmer & Wüthrich 1998): each face adds its
// unit normal weighted by the corner angle at the vertex, which makes the result independent of
// how a flat region happens to be triangulated.

#include <vector>

#include <glm/vec3.hpp>

#include "glint/mesh/mesh_topology.hpp"
#include "glint/mesh/triangle_mesh.hpp"

namespace glint {

// Unit normals, counter-clockwise winding; (0,0,0) for a face of zero area.
void compute_face_normals(const TriangleMesh& mesh, Array<glm::vec3>& normals);

// Unit vertex normals; (0,0,0) for vertices in no face.
void compute_vertex_normals(const TriangleMesh& mesh, const MeshTopology& topology,
                            const Array<glm::vec3>& face_normals, Array<glm::vec3>& normals);

}  // namespace glint
