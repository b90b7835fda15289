#pragma once
// The meshes the benchmarks run on: real models from the test cache, a dense one made by
// Loop-subdividing the Stanford bunny twice (75,408 → 1,206,528 triangles), and a raw scan of
// the same size: that mesh with scanner noise (each vertex moved along its normal by up to a
// third of the mean edge length, a fixed hash per vertex), whose normals turn from face to face
// as an unprocessed scan's do. Built once.

#include <string>

#include "glint/mesh/triangle_mesh.hpp"

namespace glint::bench {

const TriangleMesh& real_model(const std::string& relative);  // e.g. "cgal/bear.off"
const TriangleMesh& million_triangle_mesh();
const TriangleMesh& million_triangle_raw_scan();
const std::string& million_triangle_raw_scan_file();
// An OFF file holding million_triangle_mesh(), written once per run (for load timings).
const std::string& million_triangle_file();

}  // namespace glint::bench
