#pragma once
// Object-space silhouette edges (Isenberg et al. 2003): an edge between a face turned towards the
// viewer and one turned away, plus, on request, border edges and creases (faces meeting at more
// than an angle). The facing test is the one vtkPolyDataSilhouette uses: for a perspective eye
// the sign of (eye − edge midpoint)·n for each face, for an orthographic viewer of V·n. Since the
// midpoint lies in both faces' planes, (eye − m)·n equals (eye − p)·n for any point p of the
// face, so facing is decided once per face; only faces nearly edge-on are re-checked per edge in
// double precision, so that the edge set matches VTK's exactly.
//
// Topology and creases are prepared once; each viewer change costs one pass over faces and edges.

#include <cstdint>
#include <memory>
#include <vector>

#include "glint/highlights/halfway.hpp"
#include "glint/mesh/array.hpp"
#include "glint/mesh/face_clusters.hpp"
#include "glint/mesh/mesh_topology.hpp"
#include "glint/mesh/triangle_mesh.hpp"

namespace glint {

struct SilhouetteOptions {
  bool border_edges = false;
  float crease_angle_degrees = 0.f;  // 0: no creases; else faces meeting at more than this
};

class SilhouetteExtractor {
 public:
  // With `clusters` (of this mesh, in this pose) the extractor works in their order: faces as the
  // clusters visit them and vertices numbered as FaceClusters::vertices, whose positions lie in
  // FaceClusters::positions. Neighbouring edges then read neighbouring memory, and so do the
  // chains made from them, however scattered the mesh's own vertex order is (a raw scan's).
  //
  // What depends on the mesh alone (its edges, their faces, its borders, in that order) is the
  // extractor's layout: an extractor for a later pose or other options on the same mesh may
  // take the last one's instead of finding it again. A layout given is used only when it was
  // made in the same order (no clusters, or clusters of the same FaceClusters::order); otherwise
  // the extractor makes its own.
  struct Layout;
  SilhouetteExtractor(const TriangleMesh& mesh, const MeshTopology& topology,
                      const Array<glm::vec3>& face_normals, const SilhouetteOptions& options = {},
                      const FaceClusters* clusters = nullptr,
                      std::shared_ptr<const Layout> layout = nullptr);
  ~SilhouetteExtractor();
  const std::shared_ptr<const Layout>& layout() const { return layout_; }

  // The edges (vertex pairs, smaller first, in this extractor's numbering) for this viewer;
  // valid until the next call.
  const Array<glm::uvec2>& extract(const Viewer& viewer);
  // The numbering: the mesh vertex of each number, or null when it is the mesh's own.
  const Array<Index>* mesh_vertices() const { return vertices_; }
  // The positions of the vertices in this numbering.
  const Array<glm::vec3>& positions() const { return positions_; }

 private:
  bool facing_in_double(Index face, const glm::dvec3& view, bool perspective,
                        const glm::dvec3& midpoint) const;

  // In the extractor's numbering: positions, each face's corners, unit face normals.
  const Array<glm::vec3>& positions_;
  const Array<glm::uvec3>& triangles_;
  const Array<glm::vec3>& face_normals_;
  const Array<Index>* vertices_;
  std::shared_ptr<const Layout> layout_;
  Array<glm::uvec2> fixed_edges_;  // borders and creases: shown whatever the viewer
  struct FacePlane {
    float offset;  // (p − origin_)·n for a corner p of the face
    float limit;   // 1e-4 |p − origin_|₁: its share of the rounding limit
  };
  glm::vec3 origin_{0.f};
  Array<FacePlane> planes_;    // per face, for this pose
  Array<std::int8_t> facing_;  // per face: +1 towards the viewer, −1 away, 0 too close to tell
  struct ThreadEdges {
    Array<Index> edges;  // indices of manifold edges; the first `count` are silhouettes
    std::size_t count = 0;
  };
  std::vector<ThreadEdges> thread_results_;
  Array<glm::uvec2> result_;
};

}  // namespace glint
