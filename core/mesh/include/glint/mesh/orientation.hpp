#pragma once
// Consistent, outward orientation of a triangle mesh. Faces joined by a manifold edge must
// traverse it in opposite directions; a face that disagrees with its neighbours (an exporter's
// flipped patch) is turned to agree with the majority of its edge-connected patch, and a closed
// patch whose signed volume is negative (inside-out) is turned outward as a whole. Normals,
// shading, maxima and silhouettes all assume outward faces: a reversed half-sphere otherwise gets
// a mirrored highlight and a silhouette along its seam.

#include <cstddef>
#include <string>
#include <vector>

#include "glint/mesh/mesh_topology.hpp"
#include "glint/mesh/triangle_mesh.hpp"

namespace glint {

struct OrientationReport {
  std::size_t faces_flipped = 0;           // faces whose corner order was reversed, in all
  std::size_t patches_turned_outward = 0;  // closed patches that were inside-out
  std::size_t non_orientable_patches = 0;  // Möbius-like: no consistent orientation exists
};

// Turns faces of `mesh` in place; `topology` (built from it) is updated to match, so that it
// need not be built again. Surface does this once, before any other derived data.
OrientationReport orient_outward(TriangleMesh& mesh, MeshTopology& topology);

// The report as warnings for people ("1 closed part was inside out...").
std::vector<std::string> describe(const OrientationReport& report);

}  // namespace glint
