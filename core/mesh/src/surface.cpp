#include "glint/mesh/surface.hpp"

#include <stdexcept>

#include "glint/mesh/bounds.hpp"
#include "glint/mesh/normals.hpp"

#include "morton_order.hpp"

namespace glint {

// Orientation comes first: normals, curvature and everything after depend on it.
Surface::Surface(TriangleMesh mesh) : mesh_(std::move(mesh)), topology_(build_topology(mesh_)) {
  orientation_ = orient_outward(mesh_, *topology_);
}

const MeshTopology& Surface::topology() const {
  return *topology_;
}

double Surface::mean_edge_length() const {
  std::lock_guard lock(mutex_);
  if (!mean_edge_length_) mean_edge_length_ = glint::mean_edge_length(mesh_, topology());
  return *mean_edge_length_;
}

const Array<glm::vec3>& Surface::face_normals() const {
  std::lock_guard lock(mutex_);
  if (!face_normals_ || face_normals_stale_) {
    // A new pose refills the same storage: fresh pages cost more than the normals.
    compute_face_normals(mesh_, face_normals_ ? *face_normals_ : face_normals_.emplace());
    face_normals_stale_ = false;
  }
  return *face_normals_;
}

const Array<glm::vec3>& Surface::vertex_normals() const {
  std::lock_guard lock(mutex_);
  if (!vertex_normals_ || vertex_normals_stale_) {
    compute_vertex_normals(mesh_, topology(), face_normals(),
                           vertex_normals_ ? *vertex_normals_ : vertex_normals_.emplace());
    vertex_normals_stale_ = false;
  }
  return *vertex_normals_;
}

Surface::PoseCurvature* Surface::find_pose_curvature(const CurvatureOptions& options) const {
  for (PoseCurvature& p : pose_curvature_)
    if (p.stencil->options == options) return &p;
  return nullptr;
}

Surface::PoseCurvature& Surface::pose_curvature(const CurvatureOptions& options) const {
  if (PoseCurvature* p = find_pose_curvature(options)) return *p;
  return pose_curvature_.emplace_back(PoseCurvature{
      std::make_shared<const CurvatureStencil>(build_curvature_stencil(
          *rest_positions_, topology(), options, rest_mean_edge_length_, &vertex_order())),
      {}});
}

const CurvatureField& Surface::curvature(const CurvatureOptions& options,
                                         const Progress& progress) const {
  std::lock_guard lock(mutex_);
  for (const CurvatureField& field : curvature_)
    if (field.options == options) {
      field.complete();
      return field;
    }
  if (rest_positions_) {
    PoseCurvature& pose = pose_curvature(options);
    // The previous pose's field gives its storage to this one.
    evaluate_curvature(*pose.stencil, mesh_, topology(), face_normals(), vertex_normals(),
                       pose.spare, progress);
    curvature_.push_back(std::move(pose.spare));
    return curvature_.back();
  }
  curvature_.push_back(compute_curvature(mesh_, topology(), face_normals(), vertex_normals(),
                                         options, mean_edge_length(), progress, &vertex_order()));
  return curvature_.back();
}

const CurvatureField& Surface::curvature_on_demand(const CurvatureOptions& options) const {
  std::lock_guard lock(mutex_);
  for (const CurvatureField& field : curvature_)
    if (field.options == options) return field;
  if (!rest_positions_) {
    // The first pose: each vertex's ball walked when it is read.
    curvature_.push_back(glint::curvature_on_demand(mesh_, topology(), face_normals(),
                                                    vertex_normals(), options, mean_edge_length(),
                                                    &vertex_order()));
    return curvature_.back();
  }
  PoseCurvature& pose = pose_curvature(options);
  curvature_.push_back(glint::curvature_on_demand(*pose.stencil, mesh_, topology(), face_normals(),
                                                  vertex_normals(),
                                                  std::move(pose.spare.principal)));
  return curvature_.back();
}

const FaceClusters& Surface::clusters() const {
  std::lock_guard lock(mutex_);
  // Ordered on the rest pose: every surface of the mesh (a view's, a posing thread's, whatever
  // pose it met first) orders it alike, and a pose adopted from another keeps the order.
  if (!clusters_)
    clusters_ = build_face_clusters(mesh_, face_normals(), vertex_normals(),
                                    rest_positions_ ? &*rest_positions_ : nullptr);
  return *clusters_;
}

const Array<Index>& Surface::vertex_order() const {
  std::lock_guard lock(mutex_);
  if (!vertex_order_) vertex_order_ = detail::morton_order(mesh_.positions);
  return *vertex_order_;
}

void Surface::set_positions(Array<glm::vec3>&& positions, std::uint64_t tag) {
  if (positions.size() != mesh_.positions.size())
    throw std::invalid_argument("a pose must keep the vertex count");
  std::lock_guard lock(mutex_);
  start_pose(std::move(positions), tag);
}

void Surface::set_positions(const Array<glm::vec3>& positions, std::uint64_t tag) {
  if (positions.size() != mesh_.positions.size())
    throw std::invalid_argument("a pose must keep the vertex count");
  std::lock_guard lock(mutex_);
  Array<glm::vec3> storage;
  if (rest_positions_) storage = std::move(mesh_.positions);  // the pose before gives its pages
  storage.assign(positions.begin(), positions.end());
  start_pose(std::move(storage), tag);
}

void Surface::begin_pose(Array<glm::vec3>&& positions, std::uint64_t tag) {
  if (!rest_positions_) {
    vertex_order();  // of the rest pose
    rest_mean_edge_length_ = mean_edge_length();
    rest_positions_ = std::move(mesh_.positions);
  }
  mesh_.positions = std::move(positions);
  ++pose_id_;
  pose_tag_ = tag;
  mean_edge_length_.reset();
  face_normals_stale_ = vertex_normals_stale_ = true;
  // Each pose's field is evaluated into the storage of the previous pose's.
  for (CurvatureField& field : curvature_)
    if (PoseCurvature* p = find_pose_curvature(field.options)) p->spare = std::move(field);
  curvature_.clear();
}

void Surface::start_pose(Array<glm::vec3>&& positions, std::uint64_t tag) {
  begin_pose(std::move(positions), tag);
  if (clusters_) update_cluster_bounds(*clusters_, mesh_, face_normals(), vertex_normals());
}

Surface::PoseArrays Surface::copy_pose(const std::vector<CurvatureOptions>& curvature) const {
  std::lock_guard lock(mutex_);
  PoseArrays out;
  out.tag = pose_tag_;
  out.positions = mesh_.positions;
  out.face_normals = face_normals();
  out.vertex_normals = vertex_normals();
  out.clusters = clusters();
  for (const CurvatureOptions& options : curvature)
    out.curvature.push_back(this->curvature(options));
  for (const PoseCurvature& p : pose_curvature_)
    out.stencils.push_back(p.stencil);
  return out;
}

void Surface::adopt_pose(PoseArrays&& pose) {
  const std::size_t vertices = mesh_.positions.size(), faces = mesh_.triangles.size();
  if (pose.positions.size() != vertices || pose.vertex_normals.size() != vertices
      || pose.face_normals.size() != faces || pose.clusters.faces.size() != faces)
    throw std::invalid_argument("a pose from another mesh");
  for (const CurvatureField& field : pose.curvature)
    if (field.principal.size() != vertices) throw std::invalid_argument("a pose from another mesh");
  for (const auto& stencil : pose.stencils)
    if (stencil && stencil->position.size() != vertices)
      throw std::invalid_argument("a pose from another mesh");
  std::lock_guard lock(mutex_);
  begin_pose(std::move(pose.positions), pose.tag);
  face_normals_ = std::move(pose.face_normals);
  vertex_normals_ = std::move(pose.vertex_normals);
  face_normals_stale_ = vertex_normals_stale_ = false;
  clusters_ = std::move(pose.clusters);
  for (CurvatureField& field : pose.curvature)
    curvature_.push_back(std::move(field));
  for (std::shared_ptr<const CurvatureStencil>& stencil : pose.stencils)
    if (stencil && !find_pose_curvature(stencil->options))
      pose_curvature_.push_back(PoseCurvature{std::move(stencil), {}});
}

std::shared_ptr<const CurvatureStencil> Surface::curvature_stencil(
    const CurvatureOptions& options) const {
  std::lock_guard lock(mutex_);
  const PoseCurvature* p = find_pose_curvature(options);
  return p ? p->stencil : nullptr;
}

const Array<glm::vec3>& Surface::rest_positions() const {
  return rest_positions_ ? *rest_positions_ : mesh_.positions;
}

bool Surface::posed() const {
  return rest_positions_.has_value();
}

}  // namespace glint
