#pragma once
// Curvature tensor per vertex (Cohen-Steiner & Morvan 2003, as used by Alliez et al. 2003):
//
//   T(v) = 1/|B| · Σ_e β(e) · |e ∩ B| · ē ēᵀ            (eq. 11)
//
// over the edges e that meet a ball B of radius r around v (reached through the surface from v),
// β(e) the dihedral angle at e, ē the unit edge direction; eq. 12 uses |e| instead of |e ∩ B|.
// |B| is the surface area inside B, estimated with the same clipping: each edge owns a third of
// its two faces' areas. The tensor's eigenvalue along ē is the curvature *across* ē, so the
// eigenvector of the largest eigenvalue is the direction of *minimum* curvature; principal
// directions are read from T restricted to the tangent plane of the vertex normal.

#include <memory>
#include <vector>

#include <glm/vec3.hpp>

#include "glint/mesh/mesh_topology.hpp"
#include "glint/mesh/progress.hpp"
#include "glint/mesh/triangle_mesh.hpp"

namespace glint {

enum class CurvatureEstimator {
  ClippedEdges,  // eq. 11: |e ∩ B|
  WholeEdges,    // eq. 12: |e|, cheaper
  SmoothBall,    // eq. 11, each edge weighted by ∫ (1 − d²/r²)² along it
};

struct CurvatureOptions {
  double radius = 0.0;         // ball radius; 0 picks kDefaultRadiusFactor × mean edge length
  bool signed_angles = false;  // unsigned keeps W-shaped folds; signed: convex > 0, concave < 0
  CurvatureEstimator estimator = CurvatureEstimator::SmoothBall;  // docs/mathematics.md

  bool operator==(const CurvatureOptions&) const = default;
};

inline constexpr double kDefaultRadiusFactor = 2.0;

double resolve_curvature_radius(const CurvatureOptions& options, double mean_edge_length);

// A symmetric 3×3 tensor, already divided by |B|.
struct SymmetricTensor {
  float xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
};

struct PrincipalCurvature {
  float kmin = 0;
  float kmax = 0;       // kmax ≥ kmin (signed values when the angles are signed)
  glm::vec3 emin{0.f};  // unit, tangent; sign: its largest-magnitude component is positive
  glm::vec3 emax{0.f};  // normal × emin, so (emin, emax, normal) is right-handed
};

// The single definition of the eigen-analysis: T restricted to the plane orthogonal to `normal`.
PrincipalCurvature principal_curvature(const SymmetricTensor& tensor, const glm::vec3& normal);

// The tensor restricted to the tangent plane, rebuilt from its analysis: κmax along emin (the
// curvature across emin) plus κmin along emax.
SymmetricTensor tangent_tensor(const PrincipalCurvature& p);

namespace detail {
struct OnDemandCurvature;
}

struct CurvatureField {
  CurvatureOptions options;
  double radius = 0.0;  // resolved ball radius
  // Per vertex. Complete, except in a field made on demand (a pose's, see
  // Surface::curvature_on_demand()): there at() fills the vertices it is asked for and
  // complete() the rest, each to the same bits as the whole field at once.
  mutable Array<PrincipalCurvature> principal;
  mutable std::shared_ptr<detail::OnDemandCurvature> on_demand;  // none: complete

  const PrincipalCurvature& at(Index v) const;
  void complete() const;  // not for concurrent use while vertices are missing

  CurvatureField() = default;
  CurvatureField(CurvatureField&&) = default;
  CurvatureField& operator=(CurvatureField&&) = default;
  // A copy is complete (the original is completed first).
  CurvatureField(const CurvatureField& other);
  CurvatureField& operator=(const CurvatureField& other);
};

// `visit_order` (optional) is a spatially coherent vertex order to compute in, for cache reuse on
// meshes stored in a scattered order; results are the same either way.
CurvatureField compute_curvature(const TriangleMesh& mesh, const MeshTopology& topology,
                                 const Array<glm::vec3>& face_normals,
                                 const Array<glm::vec3>& vertex_normals,
                                 const CurvatureOptions& options, double mean_edge_length,
                                 const Progress& progress = {},
                                 const Array<Index>* visit_order = nullptr);

// The balls of compute_curvature() found once, on one pose (a character's rest pose): each
// vertex's edges and the share of each that eq. 11 (or 12) weighs it by. Any later pose of the
// same mesh is evaluated on the same edges with the same shares, now of the edges' new lengths:
// a neighbourhood defined on the surface, which bending leaves alone (a bent arm's ball never
// reaches across the armpit); per pose only lengths, dihedral angles and areas change. On the
// pose it was built on it gives compute_curvature()'s field to the last bit.
struct CurvatureStencil {
  struct Entry {
    Index edge = 0;
    float share = 0;  // |e ∩ B| / |e| (or the smooth weight's mean along e) on the first pose
  };
  CurvatureOptions options;
  double radius = 0.0;    // resolved on the first pose
  Array<Index> order;     // the vertices in the order their balls are stored
  Array<Index> position;  // of each vertex in `order`
  Array<Index> offsets;   // ball of order[i]: entries[offsets[i] .. offsets[i + 1])
  Array<Entry> entries;
};

CurvatureStencil build_curvature_stencil(const Array<glm::vec3>& positions,
                                         const MeshTopology& topology,
                                         const CurvatureOptions& options, double mean_edge_length,
                                         const Array<Index>* visit_order = nullptr);

// The field of a pose (`mesh` with the stencil's vertices in new places), written into `field`
// (its storage reused: a pose of a million-triangle mesh spends more on fresh pages than on
// sums).
void evaluate_curvature(const CurvatureStencil& stencil, const TriangleMesh& mesh,
                        const MeshTopology& topology, const Array<glm::vec3>& face_normals,
                        const Array<glm::vec3>& vertex_normals, CurvatureField& field,
                        const Progress& progress = {});

// A pose's field to be evaluated on demand (CurvatureField::at()); the stencil, mesh, topology
// and normals must outlive it and stay as they are.
CurvatureField curvature_on_demand(const CurvatureStencil& stencil, const TriangleMesh& mesh,
                                   const MeshTopology& topology,
                                   const Array<glm::vec3>& face_normals,
                                   const Array<glm::vec3>& vertex_normals,
                                   Array<PrincipalCurvature> storage = {});

// compute_curvature()'s field evaluated on demand, each vertex's ball walked when it is read (a
// model's first frame reads a few hundred vertices); complete() computes the rest at once. The
// same bits either way. The mesh, topology, normals and order must outlive it unchanged.
CurvatureField curvature_on_demand(const TriangleMesh& mesh, const MeshTopology& topology,
                                   const Array<glm::vec3>& face_normals,
                                   const Array<glm::vec3>& vertex_normals,
                                   const CurvatureOptions& options, double mean_edge_length,
                                   const Array<Index>* visit_order = nullptr);

// The tensor evaluated directly in a ball around any surface point (options.radius > 0), for
// curvature at a scale coarser than the per-vertex field, e.g. at a highlight's size. Dihedral
// angles are computed for the edges the ball reaches only; the per-vertex scratch is kept
// between calls, so reuse one probe per frame.
class CurvatureProbe {
 public:
  CurvatureProbe(const TriangleMesh& mesh, const MeshTopology& topology,
                 const Array<glm::vec3>& face_normals);
  ~CurvatureProbe();
  CurvatureProbe(const CurvatureProbe&) = delete;
  CurvatureProbe& operator=(const CurvatureProbe&) = delete;

  // `point` lies in face `face`; `normal` is the surface normal there.
  PrincipalCurvature at(Index face, const glm::vec3& point, const glm::vec3& normal,
                        const CurvatureOptions& options);

 private:
  struct Scratch;
  const TriangleMesh& mesh_;
  const MeshTopology& topology_;
  const Array<glm::vec3>& face_normals_;
  std::unique_ptr<Scratch> scratch_;
  float scratch_radius_ = 0.f;
  CurvatureEstimator scratch_estimator_ = CurvatureEstimator::SmoothBall;
};

// Curvature at a point of face `face` with barycentric (alpha, beta) relative to its first corner:
// the tangent tensors and normals are interpolated, then analysed, so no eigenvector signs get
// mixed.
PrincipalCurvature principal_curvature_at(const CurvatureField& field, const TriangleMesh& mesh,
                                          const Array<glm::vec3>& vertex_normals, Index face,
                                          double alpha, double beta);

}  // namespace glint
