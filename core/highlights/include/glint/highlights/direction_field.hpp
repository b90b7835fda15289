#pragma once
// Tangent direction fields (principal directions, UV tangents) smoothed for shading. Principal
// directions of a scanned or sculpted character turn from vertex to vertex with every bump; a
// halfway-vector highlight that is scaled, split or squared along them then looks ragged. The
// smoothing averages each vertex's direction tensor d dᵀ with its 1-ring's (sign-free, so
// opposite arrows agree) and reads back the dominant direction in the vertex's tangent plane.
//
// Directions here are weighted: a vector's squared length is the confidence in it (d dᵀ then
// carries it as its size). Where the surface is umbilic (a sphere, the round parts of a belly) or
// flat, principal directions are noise; their confidence is low, they average away, and the
// renderer's tangent frame falls back to the camera's right vector there (anjyo.hpp).

#include "glint/mesh/array.hpp"
#include "glint/mesh/curvature.hpp"
#include "glint/mesh/mesh_topology.hpp"

namespace glint {

// √confidence · e_min per vertex. The confidence is the anisotropy
// a = (κmax − κmin) / (|κmax| + |κmin| + 1/length_scale), mapped to [0, 1] by a smoothstep from
// kUmbilicAnisotropy to kClearAnisotropy; `length_scale` (the model's size, e.g. its bounding-box
// diagonal) keeps flat parts, where both curvatures are about 0, from counting as clear. Scale-
// invariant: κ and 1/length_scale scale alike.
inline constexpr double kUmbilicAnisotropy = 0.1, kClearAnisotropy = 0.3;
double principal_direction_confidence(float kmin, float kmax, double length_scale);
Array<glm::vec3> weighted_principal_directions(const CurvatureField& curvature,
                                               double length_scale);

// Each iteration widens the averaging by about one edge ring; 0 returns the input directions.
// The result is weighted too: √(λ1 − λ2) of the averaged tensor in the tangent plane times its
// dominant direction, so directions that disagree within the averaged rings lose confidence.
Array<glm::vec3> smooth_directions(const MeshTopology& topology, const Array<glm::vec3>& directions,
                                   const Array<glm::vec3>& normals, int iterations);

}  // namespace glint
