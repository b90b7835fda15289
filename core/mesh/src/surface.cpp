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
  if (!face_normals_) compute_face_normals(mesh_, face_normals_.emplace());
  return *face_normals_;
}

const Array<glm::vec3>& Surface::vertex_normals() const {
  std::lock_guard lock(mutex_);
  if (!vertex_normals_)
    compute_vertex_normals(mesh_, topology(), face_normals(), vertex_normals_.emplace());
  return *vertex_normals_;
}

const CurvatureField& Surface::curvature(const CurvatureOptions& options,
                                         const Progress& progress) const {
  std::lock_guard lock(mutex_);
  for (const CurvatureField& field : curvature_)
    if (field.options == options) return field;
  curvature_.push_back(compute_curvature(mesh_, topology(), face_normals(), vertex_normals(),
                                         options, mean_edge_length(), progress, &vertex_order()));
  return curvature_.back();
}

const FaceClusters& Surface::clusters() const {
  std::lock_guard lock(mutex_);
  if (!clusters_) clusters_ = build_face_clusters(mesh_, face_normals(), vertex_normals());
  return *clusters_;
}

const Array<Index>& Surface::vertex_order() const {
  std::lock_guard lock(mutex_);
  if (!vertex_order_) vertex_order_ = detail::morton_order(mesh_.positions);
  return *vertex_order_;
}

void Surface::set_positions(Array<glm::vec3> positions) {
  if (positions.size() != mesh_.positions.size())
    throw std::invalid_argument("a pose must keep the vertex count");
  std::lock_guard lock(mutex_);
  mesh_.positions = std::move(positions);
  mean_edge_length_.reset();
  face_normals_.reset();
  vertex_normals_.reset();
  curvature_.clear();
  if (clusters_) update_cluster_bounds(*clusters_, mesh_, face_normals(), vertex_normals());
}

}  // namespace glint
