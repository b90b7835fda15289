#pragma once
// Anjyo & Hiramitsu 2003: stylised highlights by editing the halfway vector H in a tangent frame
// (du, dv) at the shaded point, applied in this order:
//   translation   H ← normalize(H + α du + β dv)
//   rotation      (du, dv) rotated about N by θ
//   scaling       H ← normalize(H − δu (H·du) du − δv (H·dv) dv)        (eq. 3; δ > 0 grows)
//   split         H ← normalize(H − γu sgn(H·du) du − γv sgn(H·dv) dv)  (eq. 4)
//   squaring      H ← normalize(H − σ sin(2θ)ⁿ ((H·du) du + (H·dv) dv))  (eq. 5)
// and the highlight is where N·H' exceeds a threshold. For squaring, θ is the angle between H's
// tangent part and the nearest of ±du, ±dv (0 on the axes, π/4 on the diagonals): the paper's
// θ = min(acos(H·du), acos(H·dv)) evaluated on the unit tangent part with |H·du|, |H·dv|, which
// keeps the square symmetric about both axes as the paper's figures show.
// This is the CPU reference; the GLSL version is tested against it.

#include <glm/vec3.hpp>

#include "glint/mesh/curvature.hpp"

namespace glint {

struct AnjyoParams {
  float translate_u = 0.f, translate_v = 0.f;  // α, β
  float rotation = 0.f;                        // θ, radians
  float scale_u = 0.f, scale_v = 0.f;          // δu, δv
  float split_u = 0.f, split_v = 0.f;          // γu, γv
  float square_sigma = 0.f;                    // σ in [0, 1]; 0 disables squaring
  int square_n = 1;                            // n ≥ 1

  bool operator==(const AnjyoParams&) const = default;
};

struct TangentFrame {
  glm::vec3 du{1.f, 0.f, 0.f};
  glm::vec3 dv{0.f, 1.f, 0.f};
};

// (du, dv) made orthonormal and tangent to `normal` (Gram–Schmidt), keeping du's direction.
TangentFrame orthonormal_tangent_frame(const glm::vec3& normal, const glm::vec3& du_hint);

// d dᵀ: a direction as a sign-free tensor, which interpolates across a triangle even where the
// vertices' directions disagree in sign (principal directions are lines, not arrows).
SymmetricTensor direction_tensor(const glm::vec3& d);

// The frame the renderer uses at a pixel: du is the dominant direction, in the plane orthogonal
// to `normal`, of the interpolated direction tensor plus kTangentFallbackWeight times the
// reference's own tensor, turned to agree with `reference` (the interpolated UV tangent, or the
// camera's right vector for principal directions); dv = n × du. The per-vertex tensors carry
// their confidence as their size (weighted_principal_directions()): where the curvature is
// umbilic or flat and the principal directions are noise, they fade and the reference projected
// into the tangent plane takes over, so the frame stays smooth where the operators act; where the
// directions are clear (confidence 1) the reference turns du by at most about
// kTangentFallbackWeight / 2 radians.
inline constexpr float kTangentFallbackWeight = 0.05f;
TangentFrame tangent_frame_from_tensor(const SymmetricTensor& directions, const glm::vec3& normal,
                                       const glm::vec3& reference);

glm::vec3 anjyo_halfway(const glm::vec3& halfway, const glm::vec3& normal,
                        const TangentFrame& frame, const AnjyoParams& params);

// N·H' against the threshold, with a smooth band of ±softness (0: a hard step); in [0, 1].
float anjyo_coverage(const glm::vec3& normal, const glm::vec3& edited_halfway, float threshold,
                     float softness = 0.f);

}  // namespace glint
