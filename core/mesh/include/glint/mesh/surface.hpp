#pragma once
// A mesh together with everything derived from it, computed on first request and cached
// (geometry-central's require…() idea): topology once per mesh; normals, curvature and the face
// clusters' bounds once per pose. set_positions() starts a new pose and drops the pose caches.
//
// The constructor orients the mesh first (orientation.hpp: faces agree with their neighbours,
// closed parts face outward); orientation() says what it turned.
//
// Const accessors may be called from several threads; the first caller computes under a lock.
// References stay valid until the next set_positions().

#include <list>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "glint/mesh/curvature.hpp"
#include "glint/mesh/face_clusters.hpp"
#include "glint/mesh/mesh_topology.hpp"
#include "glint/mesh/orientation.hpp"
#include "glint/mesh/triangle_mesh.hpp"

namespace glint {

class Surface {
 public:
  explicit Surface(TriangleMesh mesh);
  Surface(const Surface&) = delete;
  Surface& operator=(const Surface&) = delete;

  const TriangleMesh& mesh() const { return mesh_; }
  const OrientationReport& orientation() const { return orientation_; }
  const MeshTopology& topology() const;
  double mean_edge_length() const;
  const Array<glm::vec3>& face_normals() const;
  const Array<glm::vec3>& vertex_normals() const;
  const CurvatureField& curvature(const CurvatureOptions& options,
                                  const Progress& progress = {}) const;
  const FaceClusters& clusters() const;
  // Vertices in a spatially coherent order (Morton order of the first pose), for cache reuse.
  const Array<Index>& vertex_order() const;

  // A new pose: same vertex count and triangles, new positions.
  void set_positions(Array<glm::vec3> positions);

 private:
  TriangleMesh mesh_;
  mutable std::recursive_mutex mutex_;
  mutable std::optional<MeshTopology> topology_;
  OrientationReport orientation_;
  mutable std::optional<double> mean_edge_length_;
  mutable std::optional<Array<glm::vec3>> face_normals_;
  mutable std::optional<Array<glm::vec3>> vertex_normals_;
  mutable std::list<CurvatureField> curvature_;  // one per options used in this pose
  mutable std::optional<FaceClusters> clusters_;
  mutable std::optional<Array<Index>> vertex_order_;
};

}  // namespace glint
