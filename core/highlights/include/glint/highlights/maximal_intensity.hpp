#pragma once
// Maximal-intensity points (the survey's eq. 6–8): in a triangle with vertex normals Ni and
// halfway vectors Hi, interpolate N(α,β) = N0 + α ΔN1 + β ΔN2 and H(α,β) alike and solve
//
//   [ΔN1 − ΔH1  ΔN2 − ΔH2] [α β]ᵀ = H0 − N0              (eq. 8, least squares: 3 rows, 2 unknowns)
//
// accepting (α, β) inside the triangle when the residual is within what the normals' spread
// allows. Optional Gauss–Newton refinement solves the exact condition normalize(N) = normalize(H).
//
// Culling (the survey's two tests, made sound against this acceptance):
//  * facing:    skip the face when its normal faces away from every Hi (n_F · Hi < 0 ∀i);
//               acceptance requires n_F · H ≥ 0 at the point, a convex combination of those.
//  * direction: with di = Ni − Hi, skip when d0·d1 and d0·d2 (and |d0|²) exceed a margin; then
//               every convex combination of the di is longer than the acceptance tolerance.
// Both tests run first on clusters of faces (normal cones, see face_clusters.hpp), then on the
// single faces of clusters they cannot decide. Brute force (no culling) is the oracle.

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "glint/highlights/halfway.hpp"
#include "glint/mesh/surface.hpp"

namespace glint {

// A ball the culled search is restricted to: it searches the faces of the clusters whose bounding
// spheres meet the ball (every face with a point inside it, and some beyond) and skips the rest.
struct SearchBall {
  glm::dvec3 centre{0.0};
  double radius = 0;
};

struct MaximaOptions {
  bool cull = true;                                // false: solve every face (the oracle)
  bool exact = false;                              // refine to normalize(N) = normalize(H)
  const Array<std::uint8_t>* face_mask = nullptr;  // nonzero entries: faces of the region
  std::optional<SearchBall> within;                // culled search only
};

struct IntensityMaximum {
  Index face = 0;
  double alpha = 0, beta = 0;  // barycentric, relative to the face's first corner
  glm::dvec3 position{0.0};
  glm::dvec3 normal{0.0};   // unit interpolated vertex normal
  glm::dvec3 halfway{0.0};  // unit interpolated halfway vector
  double residual = 0;      // |N − H| of the linear solve, or |N̂ − Ĥ| when refined
};

struct MaximaStats {
  std::size_t faces = 0;  // faces searched (inside the mask)
  std::size_t after_facing_test = 0;
  std::size_t after_direction_test = 0;
  std::size_t solved = 0;
  std::size_t accepted = 0;  // before merging points found in adjacent faces
  double halfway_ms = 0, cull_ms = 0, solve_ms = 0, total_ms = 0;
};

// Acceptance of the refined solution: |N̂ − Ĥ| at float precision of the inputs.
inline constexpr double kExactResidual = 1e-5;
// Acceptance of the linear solution, in the same absolute terms: |N̂ − Ĥ| at the point (a chord
// of 0.05 is an angle of 2.9°). Beyond it the face keeps a maximum only where the exact condition
// holds.
inline constexpr double kLinearResidual = 0.05;

// What one face's culling tests read: unit vertex normals, unit halfway vectors at the corners,
// and the unit face normal. The cull runs in float, the solve in double; the tests carry a
// margin for float rounding, so one definition serves both.
template <typename T>
struct FaceCorners {
  glm::vec<3, T> n[3];
  glm::vec<3, T> h[3];
  glm::vec<3, T> face_normal;
};

struct FaceSample : FaceCorners<double> {
  glm::dvec3 p[3];
};

// Largest |N(x) − H(x)| at a point where normalize(N) = normalize(H), plus rounding slack. It is
// also the barycentric slack of the acceptance: the least-squares point moves off the exact one
// by at most a quarter of it, so a maximum on a shared edge is accepted by a face rather than
// by none (and merged when both accept it).
template <typename T>
T acceptance_tolerance(const FaceCorners<T>& s);
template <typename T>
bool facing_test_culls(const FaceCorners<T>& s);
// With halfway_error > 0 the corners' h are only known to lie within that distance of the given
// ones (the search passes a cluster's cone axis to skip evaluating each corner); the test then
// widens its margins so that it still never rejects a face the exact vectors would accept.
template <typename T>
bool direction_test_culls(const FaceCorners<T>& s, T halfway_error = 0);

// The single solve both paths use; nullopt when the face holds no accepted maximum. A face whose
// normals vary in one direction only (a ridge, as along a cylinder) has a line of solutions: the
// one nearest the face's centroid is taken, and merging leaves one maximum per ridge.
// The residual reported is |N̂ − Ĥ| at the point returned (inside the triangle), whichever solve.
std::optional<IntensityMaximum> solve_face(const FaceSample& s, Index face, bool exact);
// A maximum must be lit and seen: N·L > 0 and N·V > 0 with the true L and V at its position.
// Interpolated halfway vectors can agree with N on the unlit side when L ≈ −V (a point light
// behind the model), where the corners' halfway vectors turn wildly.
bool lit_and_seen(const Illumination& illumination, const IntensityMaximum& m);

namespace detail {
struct MaximaFrame;
}

class MaximaFinder {
 public:
  // Finds the maxima for this light and viewer; buffers are reused from call to call.
  const std::vector<IntensityMaximum>& find(const Surface& surface,
                                            const Illumination& illumination,
                                            const MaximaOptions& options = {});

  const std::vector<IntensityMaximum>& maxima() const { return maxima_; }
  // The maximum a full search would find nearest `target` (ties: the smaller residual, then the
  // lower face), or none when it finds none. Searched in balls around the target that grow from
  // `radius` until the answer is certain, then over everything: a maximum found inside the ball
  // is the nearest when every point merged into it was searched (all corners of its faces inside
  // the ball) and nothing else found lies as near, because every face not searched lies wholly
  // outside the ball. Stats add up over the balls.
  std::optional<IntensityMaximum> nearest(const Surface& surface, const Illumination& illumination,
                                          const glm::dvec3& target, double radius,
                                          MaximaOptions options = {});
  const MaximaStats& stats() const { return stats_; }
  // Faces that reached the solve in the last call (all faces for brute force), in face order.
  const Array<Index>& solved_faces() const;
  // Every accepted solution of the last call, before points in adjacent faces were merged (in
  // the clusters' face order when it culled).
  const std::vector<IntensityMaximum>& accepted() const { return candidates_; }

 private:
  void cull(const detail::MaximaFrame& frame, const FaceClusters& clusters,
            const MaximaOptions& options);
  void solve(const detail::MaximaFrame& frame, const MaximaOptions& options);
  void merge_adjacent(const TriangleMesh& mesh);

  Array<glm::vec3> halfway_;                   // per vertex, brute force only
  Array<NormalCone> cones_;                    // per cluster: where its halfway vectors lie
  std::vector<Array<Index>> chunk_survivors_;  // the cull's, per chunk of clusters
  // Faces to solve: positions in the cluster order of survivor_clusters_ when the last call
  // culled, else face indices.
  Array<Index> survivors_;
  const FaceClusters* survivor_clusters_ = nullptr;
  mutable Array<Index> solved_faces_;  // survivors_ as faces, in face order (solved_faces())
  std::vector<IntensityMaximum> candidates_;
  std::vector<std::vector<IntensityMaximum>> chunk_found_;  // the solve's, per chunk of faces
  std::vector<IntensityMaximum> maxima_;
  Array<Index> group_;          // per accepted candidate: the first candidate of its merged group
  Array<Index> maximum_group_;  // per maximum: its group
  MaximaStats stats_;
};

}  // namespace glint
