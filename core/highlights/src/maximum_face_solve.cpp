// The per-face part of the maximal-intensity search: acceptance tolerance, the two culling
// tests and the eq. 8 solve. Brute force and the culled search both call exactly these.

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "glint/highlights/maximal_intensity.hpp"

namespace glint {

namespace {

// Rounding slack: inputs are floats (unit vectors good to ~1e-7), refined residuals ≤ 1e-5.
constexpr double kToleranceSlack = 2e-5;

template <typename T>
T min_pairwise_dot(const glm::vec<3, T> v[3]) {
  return std::min({glm::dot(v[0], v[1]), glm::dot(v[1], v[2]), glm::dot(v[2], v[0]), T(1)});
}

glm::dvec3 lerp3(const glm::dvec3 v[3], double a, double b) {
  return v[0] + a * (v[1] - v[0]) + b * (v[2] - v[0]);
}

// Nearest point of the triangle in barycentric terms, for a solution within the slack.
void clamp_to_triangle(double& a, double& b) {
  a = std::max(a, 0.0);
  b = std::max(b, 0.0);
  const double sum = a + b;
  if (sum > 1.0) {
    a /= sum;
    b /= sum;
  }
}

// Solves min |x·e1 + y·e2 − rhs| (2×2 normal equations). When the columns are (nearly)
// parallel, the solutions form a line (a ridge of maxima, as along a cylinder) and the one
// nearest the start (a, b) is taken; when both vanish, the start stays. Returns false only for
// non-finite input.
bool least_squares(const glm::dvec3& e1, const glm::dvec3& e2, const glm::dvec3& rhs, double& a,
                   double& b) {
  const double a11 = glm::dot(e1, e1), a12 = glm::dot(e1, e2), a22 = glm::dot(e2, e2);
  const double b1 = glm::dot(e1, rhs), b2 = glm::dot(e2, rhs);
  const double trace = a11 + a22;
  if (!std::isfinite(trace)) return false;
  if (!(trace > 1e-300)) return true;
  const double det = a11 * a22 - a12 * a12;
  if (det > 1e-10 * trace * trace) {
    a = (b1 * a22 - b2 * a12) / det;
    b = (a11 * b2 - a12 * b1) / det;
    return std::isfinite(a) && std::isfinite(b);
  }
  // Rank one: move from the start along the dominant eigenvector q of the normal matrix only.
  const double l1 =
      0.5 * trace + std::sqrt(std::max(0.0, 0.25 * (a11 - a22) * (a11 - a22) + a12 * a12));
  glm::dvec2 q = std::abs(a11 - l1) + std::abs(a12) > std::abs(a22 - l1) + std::abs(a12)
                     ? glm::dvec2(a12, l1 - a11)
                     : glm::dvec2(l1 - a22, a12);
  if (!(glm::length(q) > 0)) q = glm::dvec2(1, 0);
  q = glm::normalize(q);
  const glm::dvec2 residual(b1 - (a11 * a + a12 * b), b2 - (a12 * a + a22 * b));
  const double t = glm::dot(q, residual) / l1;
  a += t * q.x;
  b += t * q.y;
  return std::isfinite(a) && std::isfinite(b);
}

// Gauss–Newton on g(α,β) = N̂(α,β) − Ĥ(α,β); returns false when it does not converge.
bool refine_exact(const FaceSample& s, double& a, double& b) {
  const glm::dvec3 dn1 = s.n[1] - s.n[0], dn2 = s.n[2] - s.n[0];
  const glm::dvec3 dh1 = s.h[1] - s.h[0], dh2 = s.h[2] - s.h[0];
  for (int iteration = 0; iteration < 12; ++iteration) {
    const glm::dvec3 n = lerp3(s.n, a, b), h = lerp3(s.h, a, b);
    const double ln = glm::length(n), lh = glm::length(h);
    if (!(ln > 1e-9) || !(lh > 1e-9)) return false;
    const glm::dvec3 nu = n / ln, hu = h / lh;
    const glm::dvec3 g = nu - hu;
    // d(v/|v|) = (I − v̂v̂ᵀ) dv / |v|
    auto dn = [&](const glm::dvec3& d) { return (d - nu * glm::dot(nu, d)) / ln; };
    auto dh = [&](const glm::dvec3& d) { return (d - hu * glm::dot(hu, d)) / lh; };
    const glm::dvec3 j1 = dn(dn1) - dh(dh1), j2 = dn(dn2) - dh(dh2);
    double da = 0, db = 0;
    if (!least_squares(j1, j2, -g, da, db)) return false;
    a += da;
    b += db;
    if (std::abs(da) + std::abs(db) < 1e-13) break;
  }
  return std::isfinite(a) && std::isfinite(b);
}

}  // namespace

template <typename T>
T acceptance_tolerance(const FaceCorners<T>& s) {
  // |N(x)|² = Σ λiλj Ni·Nj ≥ min Ni·Nj, so at a point with N ∥ H the linear residual
  // ||N| − |H|| is at most max(1 − |N|, 1 − |H|) ≤ (1 − min Ni·Nj) + (1 − min Hi·Hj).
  return (T(1) - min_pairwise_dot(s.n)) + (T(1) - min_pairwise_dot(s.h)) + T(kToleranceSlack);
}

template <typename T>
bool facing_test_culls(const FaceCorners<T>& s) {
  // Strictly negative by more than rounding, so a float cull never drops what double accepts.
  const T below = -T(8) * std::numeric_limits<T>::epsilon();
  return glm::dot(s.face_normal, s.h[0]) < below && glm::dot(s.face_normal, s.h[1]) < below
         && glm::dot(s.face_normal, s.h[2]) < below;
}

template <typename T>
bool direction_test_culls(const FaceCorners<T>& s, T halfway_error) {
  // The paper's test: d0·d1 > 0 and d0·d2 > 0 put every di in the half-space d·d0 > 0, so no
  // convex combination vanishes. With barycentric slack ε (weights ≥ −ε, at most two of them
  // negative) (Σλi di)·d0 ≥ μ − 2ε·M, μ = min(|d0|², d0·d1, d0·d2) and M the largest magnitude
  // of the three; divided by |d0| that bounds the residual from below. ε is the tolerance itself.
  const glm::vec<3, T> d0 = s.n[0] - s.h[0], d1 = s.n[1] - s.h[1], d2 = s.n[2] - s.h[2];
  const T s0 = glm::dot(d0, d0), c1 = glm::dot(d0, d1), c2 = glm::dot(d0, d2);
  if (!(c1 > 0) || !(c2 > 0)) return false;
  const T mu = std::min({s0, c1, c2});
  const T big = std::max({s0, c1, c2});
  // True halfway vectors within e of the given ones differ pairwise by up to 2e, which adds
  // 1 − cos ≤ 2e² to the tolerance; and they move Σλ di by at most (1 + 4ε)·e.
  const T e = halfway_error;
  const T tolerance = acceptance_tolerance(s) + T(2) * e * e;
  // Dot products of unit vectors in T carry an error of a few ε_T; demand that much more.
  const T rounding = T(64) * std::numeric_limits<T>::epsilon() * (T(1) + big);
  return mu - T(2) * tolerance * big - rounding
         > (tolerance + (T(1) + T(4) * tolerance) * e) * std::sqrt(s0);
}

template float acceptance_tolerance(const FaceCorners<float>&);
template double acceptance_tolerance(const FaceCorners<double>&);
template bool facing_test_culls(const FaceCorners<float>&);
template bool facing_test_culls(const FaceCorners<double>&);
template bool direction_test_culls(const FaceCorners<float>&, float);
template bool direction_test_culls(const FaceCorners<double>&, double);

namespace {

// |N̂ − Ĥ| at (a, b): the angle-like distance of the exact condition.
double normalised_residual(const FaceSample& s, double a, double b) {
  const glm::dvec3 n = lerp3(s.n, a, b), h = lerp3(s.h, a, b);
  if (!(glm::length(n) > 0) || !(glm::length(h) > 0))
    return std::numeric_limits<double>::infinity();
  return glm::length(glm::normalize(n) - glm::normalize(h));
}

// Gauss–Newton from (a, b) to the exact condition, kept only inside the triangle (within the
// acceptance slack) and converged to kExactResidual.
bool exact_point(const FaceSample& s, double eps, double& a, double& b, double& residual) {
  if (!refine_exact(s, a, b)) return false;
  if (!(a >= -eps && b >= -eps && a + b <= 1.0 + eps)) return false;
  clamp_to_triangle(a, b);
  residual = normalised_residual(s, a, b);
  return residual <= kExactResidual;
}

}  // namespace

std::optional<IntensityMaximum> solve_face(const FaceSample& s, Index face, bool exact) {
  const glm::dvec3 d0 = s.n[0] - s.h[0];
  const glm::dvec3 e1 = (s.n[1] - s.h[1]) - d0, e2 = (s.n[2] - s.h[2]) - d0;
  double a = 1.0 / 3.0, b = 1.0 / 3.0;
  if (!least_squares(e1, e2, -d0, a, b)) return std::nullopt;
  const double eps = acceptance_tolerance(s);
  double residual = 0;
  if (exact) {
    // Refine only plausible starts; convergence elsewhere would leave the triangle anyway.
    if (!(a > -0.25 && b > -0.25 && a + b < 1.25)) return std::nullopt;
    if (!exact_point(s, eps, a, b, residual)) return std::nullopt;
  } else {
    const bool inside = a >= -eps && b >= -eps && a + b <= 1.0 + eps;
    if (!inside || !(glm::length(d0 + a * e1 + b * e2) <= eps)) return std::nullopt;
    clamp_to_triangle(a, b);
    // The residual reported is the one at the point returned. Where the normals spread widely
    // (a low-poly mesh) the linear point, clamped into the triangle, can be far from any point
    // with N̂ = Ĥ; the face then keeps a maximum only if the exact condition holds in it.
    residual = normalised_residual(s, a, b);
    if (!(residual <= kLinearResidual) && !exact_point(s, eps, a, b, residual)) return std::nullopt;
  }

  const glm::dvec3 h = lerp3(s.h, a, b);
  if (glm::dot(s.face_normal, h) < 0) return std::nullopt;
  const glm::dvec3 n = lerp3(s.n, a, b);
  if (!(glm::length(n) > 0) || !(glm::length(h) > 0)) return std::nullopt;
  IntensityMaximum m;
  m.face = face;
  m.alpha = a;
  m.beta = b;
  m.position = lerp3(s.p, a, b);
  m.normal = glm::normalize(n);
  m.halfway = glm::normalize(h);
  m.residual = residual;
  return m;
}

bool lit_and_seen(const Illumination& illumination, const IntensityMaximum& m) {
  const glm::dvec3 l = illumination.light.kind == Light::Kind::Directional
                           ? glm::dvec3(illumination.light.vector)
                           : glm::dvec3(illumination.light.vector) - m.position;
  const glm::dvec3 v = illumination.viewer.kind == Viewer::Kind::Orthographic
                           ? glm::dvec3(illumination.viewer.vector)
                           : glm::dvec3(illumination.viewer.vector) - m.position;
  return glm::dot(m.normal, l) > 0 && glm::dot(m.normal, v) > 0;
}

}  // namespace glint
