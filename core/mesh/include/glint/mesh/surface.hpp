#pragma once
// A mesh together with everything derived from it, computed on first request and cached
// (geometry-central's require…() idea): topology once per mesh; normals, curvature and the face
// clusters' bounds once per pose. set_positions() starts a new pose and drops the pose caches.
// The first pose is the rest pose: on later poses curvature is evaluated on the neighbourhoods
// found on it (CurvatureStencil), with the rest pose's ball radius.
//
// The constructor orients the mesh first (orientation.hpp: faces agree with their neighbours,
// closed parts face outward); orientation() says what it turned.
//
// Const accessors may be called from several threads; the first caller computes under a lock.
// References stay valid until the next set_positions().

#include <cstdint>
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
  // The same field, evaluated only where it is read (CurvatureField::at(); a frame's search reads
  // a few hundred vertices); curvature() completes it. Until it is complete, the field it gives
  // is for one thread.
  const CurvatureField& curvature_on_demand(const CurvatureOptions& options) const;
  const FaceClusters& clusters() const;
  // Vertices in a spatially coherent order (Morton order of the first pose), for cache reuse.
  const Array<Index>& vertex_order() const;

  // A new pose: same vertex count and triangles, new positions.
  // `tag` names the pose for whoever shares the surface (0: the rest pose; the default: a pose
  // nobody can name), so that two users of one surface need not pose it twice.
  static constexpr std::uint64_t kUnnamedPose = ~std::uint64_t{0};
  void set_positions(Array<glm::vec3>&& positions, std::uint64_t tag = kUnnamedPose);
  // Copied into the last pose's storage.
  void set_positions(const Array<glm::vec3>& positions, std::uint64_t tag = kUnnamedPose);
  std::uint64_t pose_tag() const { return pose_tag_; }
  // Whether set_positions() moved the mesh from its rest pose (the positions it was made with).
  bool posed() const;
  // The positions the surface was made with.
  const Array<glm::vec3>& rest_positions() const;
  // Counts set_positions() calls: what was derived from an earlier pose is stale once it changes.
  std::uint64_t pose_id() const { return pose_id_; }

  // A pose with what is derived from it, handed from one surface to another made of the same
  // mesh: a thread that poses a surface of its own gives the pose to the one a view draws, which
  // takes it at once instead of computing it again.
  struct PoseArrays {
    std::uint64_t tag = kUnnamedPose;
    Array<glm::vec3> positions, face_normals, vertex_normals;
    FaceClusters clusters;
    std::vector<CurvatureField> curvature;  // complete fields, one per options
    // The neighbourhoods found on the rest pose (shared, never changed): a surface that adopts
    // a pose needs no stencil of its own to evaluate a pose's curvature on demand.
    std::vector<std::shared_ptr<const CurvatureStencil>> stencils;
  };
  // Copies of the current pose, its normals and clusters and its curvature for each of
  // `curvature` (computed first where it is not complete).
  PoseArrays copy_pose(const std::vector<CurvatureOptions>& curvature) const;
  // Moves to `pose` (copied from a surface of the same mesh): after it, every accessor returns
  // what the other surface returned on that pose, and nothing is recomputed.
  void adopt_pose(PoseArrays&& pose);
  // The stencil later poses' curvature with `options` is evaluated on, once built or adopted
  // (null before).
  std::shared_ptr<const CurvatureStencil> curvature_stencil(const CurvatureOptions& options) const;

 private:
  void start_pose(Array<glm::vec3>&& positions, std::uint64_t tag);  // under the lock
  void begin_pose(Array<glm::vec3>&& positions, std::uint64_t tag);  // what any new pose does
  struct PoseCurvature;
  PoseCurvature& pose_curvature(const CurvatureOptions& options) const;  // under the lock
  // The stencil and spare field kept for `options`, or null (under the lock).
  PoseCurvature* find_pose_curvature(const CurvatureOptions& options) const;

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
  // Kept from the first set_positions(): the rest pose and the balls found on it.
  std::optional<Array<glm::vec3>> rest_positions_;
  double rest_mean_edge_length_ = 0;
  std::uint64_t pose_id_ = 0;
  std::uint64_t pose_tag_ = 0;
  struct PoseCurvature {
    std::shared_ptr<const CurvatureStencil> stencil;
    CurvatureField spare;  // the last pose's field, whose storage the next one reuses
  };
  mutable std::list<PoseCurvature> pose_curvature_;  // one per options used since
  // After a new pose the normals are recomputed into the storage they had.
  mutable bool face_normals_stale_ = false, vertex_normals_stale_ = false;
};

}  // namespace glint
