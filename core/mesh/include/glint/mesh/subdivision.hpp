#pragma once
// Loop subdivision through OpenMesh's uniform subdivider: each step splits every triangle into
// four and smooths, so a real model becomes a dense one with the same shape (for benchmarks and
// convergence tests). Faces OpenMesh cannot add to a half-edge mesh (non-manifold) are dropped.

#include "glint/mesh/triangle_mesh.hpp"

namespace glint {

TriangleMesh subdivide_loop(const TriangleMesh& mesh, int steps);

}  // namespace glint
