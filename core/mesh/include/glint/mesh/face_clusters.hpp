#pragma once
// Faces grouped into small spatially coherent clusters (consecutive runs of the faces sorted by
// the Morton code of their centroids), each split again into groups of a few faces. Both levels
// carry conservative bounds for the current pose: a cone around their face normals, a cone
// around their vertex normals and the largest normal-spread tolerance of their faces; clusters
// also a bounding sphere. The maximal-intensity search rejects whole clusters, then groups, with
// these bounds before it looks at single faces.

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "glint/mesh/triangle_mesh.hpp"

namespace glint {

// All unit vectors within `half_angle` of `axis`, stored as its cosine and sine.
struct NormalCone {
  glm::vec3 axis{0.f, 0.f, 1.f};
  float cos_half = -1.f;  // −1: the whole sphere (no bound)
  float sin_half = 0.f;
};

struct NormalBounds {
  NormalCone face_normals;
  NormalCone vertex_normals;
  float spread_tolerance = 0.f;  // max over faces of (1 − min_ij Ni·Nj)
  // The direction test culls the whole set when the halfway vectors stay more than α away from
  // the vertex-normal axis; α = θN + asin((5·tolerance)/cos θN) (see maximal_intensity.cpp).
  // direction_cos < −1 means the set can never be culled this way.
  float direction_cos = -2.f;
  float direction_sin = 0.f;
};

struct FaceCluster {
  Index first = 0;  // range in FaceClusters::faces; groups cover it in steps of kFacesPerGroup
  Index last = 0;
  NormalBounds bounds;
  glm::vec3 centre{0.f};
  float radius = 0.f;
};

inline constexpr std::size_t kFacesPerCluster = 64;
inline constexpr std::size_t kFacesPerGroup = 8;

struct FaceClusters {
  Array<Index> faces;  // face indices in cluster order
  Array<FaceCluster> clusters;
  // groups[g] bounds faces [g·kFacesPerGroup, (g+1)·kFacesPerGroup) of the cluster order.
  Array<NormalBounds> groups;
  // Unit face normals of the current pose in cluster order, so that the per-frame search streams
  // through memory instead of gathering.
  Array<glm::vec3> face_normals;
  // The vertices in order of first use by the faces in cluster order (per mesh), each face's
  // corners numbered so (per mesh), and the positions and unit vertex normals of the current pose
  // in that order: neighbouring faces read neighbouring memory, whatever order the mesh's own
  // vertices are in (a scan's or a subdivision's are scattered).
  Array<Index> vertices;
  Array<glm::uvec3> corners;
  Array<glm::vec3> positions, vertex_normals;
  // Which order of faces and vertices this is: a fingerprint of `faces` and the corners they
  // number, kept by copies and by update_cluster_bounds() (never 0). A surface that adopts
  // another's pose takes its clusters, and what was laid out in cluster numbers (silhouette
  // edges) fits only clusters of the same order.
  std::uint64_t order = 0;
};

// 1 − min_ij Ni·Nj over a face's three vertex normals: bounds how far the interpolated normal's
// length falls below 1 inside the face (|N(x)|² ≥ min_ij Ni·Nj).
float normal_spread_tolerance(const glm::vec3& n0, const glm::vec3& n1, const glm::vec3& n2);

// 5 × (the largest acceptance tolerance of a face set with this normal spread) + rounding:
// the separation between normals and halfway vectors beyond which no face of the set can hold
// an accepted maximum (the tolerance, and twice the barycentric slack on each side).
inline double direction_cull_margin(double spread_tolerance) {
  return 5.0 * (spread_tolerance + 2e-5) + 1e-6;
}

// Orders the faces (once per mesh) and computes the bounds for the current pose. The order is
// found on `order_positions` when given (a posed surface gives its rest pose, so that every
// surface of one mesh orders it alike), else on the mesh's positions.
FaceClusters build_face_clusters(const TriangleMesh& mesh, const Array<glm::vec3>& face_normals,
                                 const Array<glm::vec3>& vertex_normals,
                                 const Array<glm::vec3>* order_positions = nullptr);
// Recomputes only the bounds, keeping the order (a new pose of the same mesh).
void update_cluster_bounds(FaceClusters& clusters, const TriangleMesh& mesh,
                           const Array<glm::vec3>& face_normals,
                           const Array<glm::vec3>& vertex_normals);

}  // namespace glint
