// Curvature against closed forms. The tensor estimate has two error terms (Cohen-Steiner &
// Morvan): a discretisation term of order h/r (edge length over ball radius: how coarsely the
// ball's rim cuts the mesh) and a smoothing term of order r (the ball averages curvature that
// varies). Tests with a fixed ball radius check that the first term shrinks as the mesh is
// refined; the absolute tolerances below are about twice the errors measured at that
// resolution, so they catch a wrong scale (a factor 2, a missing |B|) or a swapped direction.

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "glint/mesh/error.hpp"
#include "glint/mesh/surface.hpp"

#include "shapes.hpp"

namespace glint {
namespace {

struct Errors {
  double max = 0, mean = 0;
};

template <typename F>
Errors over_vertices(std::size_t n, F&& error_at) {
  Errors e;
  for (std::size_t v = 0; v < n; ++v) {
    const double x = error_at(v);
    e.max = std::max(e.max, x);
    e.mean += x;
  }
  e.mean /= double(n);
  return e;
}

TEST(Curvature, SphereHasCurvatureOneOverRadius) {
  const double R = 2.0;
  const Surface s(test::make_icosphere(5, R));  // 20,480 faces, default radius 2 × mean edge
  const CurvatureField& c = s.curvature({});
  const Errors e = over_vertices(s.mesh().vertex_count(), [&](std::size_t v) {
    return std::max(std::abs(c.principal[v].kmin - 1 / R), std::abs(c.principal[v].kmax - 1 / R))
           * R;
  });
  EXPECT_LT(e.max, 0.035);   // measured 0.017
  EXPECT_LT(e.mean, 0.016);  // measured 0.008
  EXPECT_DOUBLE_EQ(c.radius, 2.0 * s.mean_edge_length());
}

TEST(Curvature, SignedSphereIsConvexAndInsideOutIsConcave) {
  Surface s(test::make_icosphere(4, 1.0));
  CurvatureOptions signed_angles;
  signed_angles.signed_angles = true;
  for (const PrincipalCurvature& p : s.curvature(signed_angles).principal)
    ASSERT_GT(p.kmin, 0.9f);
  // Reversing every triangle turns the normals inwards: the same sphere, seen from inside, is
  // concave. (A closed inside-out mesh is turned outward by Surface; a cap is cut away to keep
  // it open, and vertices near the cut are not checked.)
  TriangleMesh flipped = s.mesh();
  Array<glm::uvec3> kept;
  for (glm::uvec3 t : flipped.triangles) {
    if (flipped.positions[t.x].z > 0.9f) continue;
    std::swap(t.y, t.z);
    kept.push_back(t);
  }
  flipped.triangles = std::move(kept);
  const Surface inside_out(std::move(flipped));
  EXPECT_EQ(inside_out.orientation().patches_turned_outward, 0u);
  const auto& principal = inside_out.curvature(signed_angles).principal;
  const auto& unsigned_principal = inside_out.curvature({}).principal;
  for (std::size_t v = 0; v < principal.size(); ++v) {
    if (inside_out.mesh().positions[v].z > 0.5f) continue;
    ASSERT_LT(principal[v].kmax, -0.9f);
    // Unsigned angles cannot tell the two apart.
    ASSERT_GT(unsigned_principal[v].kmin, 0.9f);
  }
}

struct TorusErrors {
  Errors tube, other, direction;  // κ across the tube, κ around the axis, angle of e_max
};

// Torus R = 3, r = 1: κ_tube = 1/r along the tube's circle, κ_other = cos v / (R + r cos v).
TorusErrors torus_errors(int n_minor, double radius, CurvatureEstimator estimator) {
  const double R = 3, r = 1;
  const Surface s(test::make_torus(R, r, 3 * n_minor, n_minor));
  CurvatureOptions o;
  o.radius = radius;
  o.signed_angles = true;
  o.estimator = estimator;
  const CurvatureField& c = s.curvature(o);
  const auto& pos = s.mesh().positions;
  auto v_of = [&](std::size_t i) {
    return std::atan2(double(pos[i].z), std::hypot(pos[i].x, pos[i].y) - R);
  };
  TorusErrors e;
  const std::size_t n = s.mesh().vertex_count();
  e.tube = over_vertices(n, [&](std::size_t i) { return std::abs(c.principal[i].kmax - 1 / r); });
  e.other = over_vertices(n, [&](std::size_t i) {
    return std::abs(c.principal[i].kmin - std::cos(v_of(i)) / (R + r * std::cos(v_of(i))));
  });
  e.direction = over_vertices(n, [&](std::size_t i) {
    const double u = std::atan2(pos[i].y, pos[i].x), v = v_of(i);
    const glm::dvec3 around_tube(-std::sin(v) * std::cos(u), -std::sin(v) * std::sin(u),
                                 std::cos(v));
    return std::acos(
        std::min(1.0, std::abs(glm::dot(glm::dvec3(c.principal[i].emax), around_tube))));
  });
  return e;
}

TEST(Curvature, TorusMatchesClosedFormAndPointsEmaxAroundTheTube) {
  const TorusErrors e = torus_errors(128, 0.15, CurvatureEstimator::ClippedEdges);  // 98,304 faces
  EXPECT_LT(e.tube.max, 0.04);    // measured 0.019
  EXPECT_LT(e.tube.mean, 0.018);  // measured 0.009
  EXPECT_LT(e.other.max, 0.025);  // measured 0.011, κ_other spans [−0.5, 0.25]
  EXPECT_LT(e.other.mean, 0.008);
  // The largest curvature runs around the tube; a swapped eigenvector would be 90° off.
  EXPECT_LT(e.direction.max, 1.0 * std::numbers::pi / 180);
}

TEST(Curvature, TorusErrorShrinksWithTheEdgeLengthAtAFixedBall) {
  // The discretisation term is O(h/r): halving h should roughly halve it.
  const TorusErrors coarse = torus_errors(64, 0.15, CurvatureEstimator::ClippedEdges);
  const TorusErrors fine = torus_errors(128, 0.15, CurvatureEstimator::ClippedEdges);
  EXPECT_LT(fine.tube.mean, 0.7 * coarse.tube.mean);
  EXPECT_LT(fine.other.mean, 0.7 * coarse.other.mean);
}

TEST(Curvature, WholeEdgeEstimatorIsCloseToTheClippedOne) {
  // eq. 12 counts every edge that meets the ball in full, a slightly larger and blurrier ball.
  const TorusErrors e = torus_errors(128, 0.15, CurvatureEstimator::WholeEdges);
  EXPECT_LT(e.tube.mean, 0.045);  // measured 0.023
  EXPECT_LT(e.other.mean, 0.015);
  EXPECT_LT(e.direction.max, 1.0 * std::numbers::pi / 180);
}

TEST(Curvature, InnerTorusIsASaddleWithSignedAngles) {
  const double R = 3, r = 1;
  const Surface s(test::make_torus(R, r, 192, 64));
  CurvatureOptions o;
  o.signed_angles = true;
  o.radius = 0.25;
  const CurvatureField& c = s.curvature(o);
  for (std::size_t i = 0; i < s.mesh().vertex_count(); ++i) {
    const glm::vec3 p = s.mesh().positions[i];
    const double rho = std::hypot(p.x, p.y);
    if (rho < R - 0.9 * r) {  // the inner equator region: κ_other ≈ −1/(R − r) = −0.5
      EXPECT_LT(c.principal[i].kmin, -0.4f);
      EXPECT_GT(c.principal[i].kmax, 0.9f);
    }
  }
}

TEST(Curvature, EllipsoidGaussianAndMeanCurvature) {
  // x²/a² + y²/b² + z²/c² = 1, h = sqrt(x²/a⁴ + y²/b⁴ + z²/c⁴):
  // K = 1 / (a²b²c²h⁴), |H| = |x²+y²+z² − a² − b² − c²| / (2a²b²c²h³).
  const double a = 1.5, b = 1.0, c = 0.7;
  const Surface s(test::make_ellipsoid(6, a, b, c));  // 81,920 faces
  CurvatureOptions o;
  o.radius = 0.08;
  const CurvatureField& field = s.curvature(o);
  double worst_k = 0, worst_h = 0, mean_k = 0, mean_h = 0;
  for (std::size_t i = 0; i < s.mesh().vertex_count(); ++i) {
    const glm::dvec3 p = s.mesh().positions[i];
    const double h = std::sqrt(p.x * p.x / std::pow(a, 4) + p.y * p.y / std::pow(b, 4)
                               + p.z * p.z / std::pow(c, 4));
    const double K = 1.0 / (a * a * b * b * c * c * std::pow(h, 4));
    const double H = std::abs(glm::dot(p, p) - a * a - b * b - c * c)
                     / (2 * a * a * b * b * c * c * std::pow(h, 3));
    const PrincipalCurvature& pc = field.principal[i];
    const double ek = std::abs(double(pc.kmin) * pc.kmax - K) / K;
    const double eh = std::abs(0.5 * (double(pc.kmin) + pc.kmax) - H) / H;
    worst_k = std::max(worst_k, ek);
    worst_h = std::max(worst_h, eh);
    mean_k += ek;
    mean_h += eh;
  }
  mean_k /= double(s.mesh().vertex_count());
  mean_h /= double(s.mesh().vertex_count());
  EXPECT_LT(mean_h, 0.02);
  EXPECT_LT(mean_k, 0.04);
  EXPECT_LT(worst_h, 0.06);
  EXPECT_LT(worst_k, 0.12);
}

TEST(Curvature, CylinderIsFlatAlongItsAxis) {
  const double R = 0.5;
  const Surface s(test::make_cylinder(R, 4.0, 96, 160));
  CurvatureOptions o;
  o.radius = 0.12;
  const CurvatureField& c = s.curvature(o);
  for (std::size_t i = 0; i < s.mesh().vertex_count(); ++i) {
    const glm::vec3 p = s.mesh().positions[i];
    if (p.z < 0.5f || p.z > 3.5f) continue;  // away from the open ends
    const PrincipalCurvature& pc = c.principal[i];
    EXPECT_NEAR(pc.kmax, 1 / R, 0.04 / R);
    EXPECT_NEAR(pc.kmin, 0.0, 0.03 / R);
    EXPECT_GT(std::abs(pc.emin.z), 0.999f) << "e_min must run along the axis";
  }
}

TEST(Curvature, TensorAnalysisOfAHandMadeTensor) {
  // Edges along x carrying curvature 3 and along y carrying 1: T = diag(3, 1, 0). The curvature
  // across x (i.e. along y) is 3, so e_max = ±y with κmax = 3 and e_min = ±x with κmin = 1.
  const SymmetricTensor t{3, 0, 0, 1, 0, 0};
  const PrincipalCurvature p = principal_curvature(t, {0, 0, 1});
  EXPECT_NEAR(p.kmax, 3.f, 1e-6);
  EXPECT_NEAR(p.kmin, 1.f, 1e-6);
  EXPECT_NEAR(p.emin.x, 1.f, 1e-6);  // canonical sign: largest component positive
  EXPECT_NEAR(std::abs(p.emax.y), 1.f, 1e-6);
  EXPECT_NEAR(glm::dot(glm::cross(p.emin, p.emax), glm::vec3(0, 0, 1)), 1.f, 1e-6);  // right-handed
}

TEST(Curvature, InterpolationAtAVertexEqualsTheVertex) {
  const Surface s(test::make_torus(3, 1, 48, 16));
  const CurvatureField& c = s.curvature({});
  const Index f = 17;
  const glm::uvec3 t = s.mesh().triangles[f];
  const PrincipalCurvature at1 =
      principal_curvature_at(c, s.mesh(), s.vertex_normals(), f, 1.0, 0.0);
  EXPECT_NEAR(at1.kmax, c.principal[t.y].kmax, 1e-5);
  EXPECT_NEAR(at1.kmin, c.principal[t.y].kmin, 1e-5);
  EXPECT_NEAR(std::abs(glm::dot(at1.emin, c.principal[t.y].emin)), 1.f, 1e-5);
}

TEST(Curvature, ProgressIsReportedAndCancelStops) {
  const Surface s(test::make_icosphere(5));
  double last = 0;
  int calls = 0;
  s.curvature({}, [&](double f) {
    EXPECT_GE(f, last);
    last = f;
    ++calls;
    return true;
  });
  EXPECT_GT(calls, 0);
  EXPECT_DOUBLE_EQ(last, 1.0);
  CurvatureOptions other;
  other.radius = 0.05;
  EXPECT_THROW(s.curvature(other, [](double) { return false; }), Cancelled);
}

}  // namespace
}  // namespace glint
