#include "glint/highlights/anjyo.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace glint {

namespace {

glm::vec3 safe_normalize(const glm::vec3& v, const glm::vec3& fallback) {
  const float length = glm::length(v);
  return length > 1e-12f ? v / length : fallback;
}

// sgn with sgn(0) = +1, as the split operator (eq. 4) defines it.
float sign(float x) {
  return x < 0.f ? -1.f : 1.f;
}

}  // namespace

TangentFrame orthonormal_tangent_frame(const glm::vec3& normal, const glm::vec3& du_hint) {
  const glm::vec3 n = glm::normalize(normal);
  glm::vec3 du = du_hint - glm::dot(du_hint, n) * n;
  if (!(glm::length(du) > 1e-6f))
    du = glm::cross(std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0), n);
  du = glm::normalize(du);
  return {du, glm::cross(n, du)};
}

SymmetricTensor direction_tensor(const glm::vec3& d) {
  return {d.x * d.x, d.x * d.y, d.x * d.z, d.y * d.y, d.y * d.z, d.z * d.z};
}

TangentFrame tangent_frame_from_tensor(const SymmetricTensor& directions, const glm::vec3& normal,
                                       const glm::vec3& reference) {
  const glm::vec3 n = glm::normalize(normal);
  const glm::vec3 r = reference - glm::dot(reference, n) * n;
  const float w = kTangentFallbackWeight;
  const SymmetricTensor t{directions.xx + w * r.x * r.x, directions.xy + w * r.x * r.y,
                          directions.xz + w * r.x * r.z, directions.yy + w * r.y * r.y,
                          directions.yz + w * r.y * r.z, directions.zz + w * r.z * r.z};
  glm::vec3 du = principal_curvature(t, n).emin;  // eigenvector of the larger eigenvalue
  if (glm::dot(du, reference) < 0.f) du = -du;
  return {du, glm::cross(n, du)};
}

glm::vec3 anjyo_halfway(const glm::vec3& halfway, const glm::vec3& normal,
                        const TangentFrame& frame, const AnjyoParams& p) {
  glm::vec3 h = halfway;
  glm::vec3 du = frame.du, dv = frame.dv;
  h = safe_normalize(h + p.translate_u * du + p.translate_v * dv, normal);

  const float c = std::cos(p.rotation), s = std::sin(p.rotation);
  const glm::vec3 ru = c * du + s * dv, rv = -s * du + c * dv;
  du = ru;
  dv = rv;

  h = safe_normalize(h - p.scale_u * glm::dot(h, du) * du - p.scale_v * glm::dot(h, dv) * dv,
                     normal);
  h = safe_normalize(
      h - p.split_u * sign(glm::dot(h, du)) * du - p.split_v * sign(glm::dot(h, dv)) * dv, normal);

  if (p.square_sigma != 0.f) {
    const float hu = glm::dot(h, du), hv = glm::dot(h, dv);
    const float tangent = std::hypot(hu, hv);
    if (tangent > 1e-12f) {
      const float theta = std::min(std::acos(std::min(1.f, std::abs(hu) / tangent)),
                                   std::acos(std::min(1.f, std::abs(hv) / tangent)));
      const float weight = std::pow(std::sin(2.f * theta), float(std::max(1, p.square_n)));
      h = safe_normalize(h - p.square_sigma * weight * (hu * du + hv * dv), normal);
    }
  }
  return h;
}

float anjyo_coverage(const glm::vec3& normal, const glm::vec3& edited_halfway, float threshold,
                     float softness) {
  const float x = glm::dot(normal, edited_halfway);
  if (softness <= 0.f) return x > threshold ? 1.f : 0.f;
  const float t = std::clamp((x - (threshold - softness)) / (2.f * softness), 0.f, 1.f);
  return t * t * (3.f - 2.f * t);
}

}  // namespace glint
