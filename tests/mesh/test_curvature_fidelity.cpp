// The default curvature (CurvatureOptions{}) against closed forms on a torus, a sphere and an
// ellipsoid, at two resolutions each: the median relative error of each principal curvature is
// below 1 % and the 95th percentile is printed (docs/mathematics.md, "The default estimator").
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "glint/mesh/surface.hpp"

#include "shapes.hpp"

namespace glint {
namespace {

struct Percentiles {
  double median = 0, p95 = 0;
};

Percentiles percentiles(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  auto at = [&](double q) { return v[std::min(v.size() - 1, std::size_t(q * double(v.size())))]; };
  return {at(0.5), at(0.95)};
}

// The true principal curvatures at a point, and the scale each error is divided by: the
// curvature itself where it never vanishes, else a curvature of the shape that does not.
struct Truth {
  double kmin, kmax;
  double kmin_scale, kmax_scale;
};

struct Fidelity {
  Percentiles kmin, kmax;
};

Fidelity fidelity(const TriangleMesh& mesh, const std::function<Truth(const glm::dvec3&)>& truth,
                  const std::string& name, const CurvatureOptions& options = {}) {
  const Surface s{TriangleMesh(mesh)};
  const CurvatureField& c = s.curvature(options);
  std::vector<double> emin, emax;
  for (std::size_t i = 0; i < s.mesh().vertex_count(); ++i) {
    const Truth t = truth(glm::dvec3(s.mesh().positions[i]));
    const PrincipalCurvature& p = c.principal[i];
    emax.push_back(std::abs(p.kmax - t.kmax) / t.kmax_scale);
    emin.push_back(std::abs(p.kmin - t.kmin) / t.kmin_scale);
  }
  const Fidelity f{percentiles(emin), percentiles(emax)};
  std::printf(
      "%-18s %6zu faces, r = %.3f: κmax median %.2f %% p95 %.2f %%, κmin median %.2f %% "
      "p95 %.2f %%\n",
      name.c_str(), s.mesh().face_count(), c.radius, 100 * f.kmax.median, 100 * f.kmax.p95,
      100 * f.kmin.median, 100 * f.kmin.p95);
  return f;
}

constexpr double kMedianBound = 0.01;

// R = 3, r = 1: κ = 1/r across the tube; around the axis κ = cos v / (R + r cos v), which is
// zero on the top and bottom circles, so its error is measured in units of 1/r. Unsigned angles
// (the default) give |κ|.
Truth torus_truth(const glm::dvec3& p) {
  const double R = 3, r = 1;
  const double v = std::atan2(p.z, std::hypot(p.x, p.y) - R);
  const double tube = 1 / r, other = std::abs(std::cos(v) / (R + r * std::cos(v)));
  return {std::min(tube, other), std::max(tube, other), tube, tube};
}

TEST(CurvatureFidelity, TorusAtTheDefaultRadius) {
  for (const auto& [major, minor] : {std::pair{200, 100}, std::pair{100, 50}}) {
    const std::string name = "torus " + std::to_string(major) + "×" + std::to_string(minor);
    const Fidelity f = fidelity(test::make_torus(3, 1, major, minor), torus_truth, name);
    EXPECT_LT(f.kmax.median, kMedianBound) << name;
    EXPECT_LT(f.kmin.median, kMedianBound) << name;
  }
}

// The hard-clipped ball of eq. 11 at the same radius misses the bound on the torus: its error
// oscillates with the radius as the ball's rim crosses rows of vertices.
TEST(CurvatureFidelity, TheHardClippedBallIsFarLessAccurateOnTheTorus) {
  CurvatureOptions clipped;
  clipped.estimator = CurvatureEstimator::ClippedEdges;
  const Fidelity hard =
      fidelity(test::make_torus(3, 1, 200, 100), torus_truth, "torus, eq. 11", clipped);
  const Fidelity smooth = fidelity(test::make_torus(3, 1, 200, 100), torus_truth, "torus");
  EXPECT_GT(hard.kmax.median, 5 * smooth.kmax.median);
}

TEST(CurvatureFidelity, SphereAtTheDefaultRadius) {
  for (const int level : {4, 5}) {
    const double radius = 2.0, k = 1 / radius;
    const Fidelity f = fidelity(
        test::make_icosphere(level, radius),
        [&](const glm::dvec3&) {
          return Truth{k, k, k, k};
        },
        "sphere level " + std::to_string(level));
    EXPECT_LT(f.kmax.median, kMedianBound);
    EXPECT_LT(f.kmin.median, kMedianBound);
  }
}

TEST(CurvatureFidelity, EllipsoidAtTheDefaultRadius) {
  // x²/a² + y²/b² + z²/c² = 1, h = sqrt(x²/a⁴ + y²/b⁴ + z²/c⁴): K = 1 / (a²b²c²h⁴),
  // |H| = |x²+y²+z² − a² − b² − c²| / (2a²b²c²h³), κ = H ± sqrt(H² − K).
  const double a = 3, b = 2, c = 1;
  auto truth = [&](const glm::dvec3& p) {
    const double h = std::sqrt(p.x * p.x / std::pow(a, 4) + p.y * p.y / std::pow(b, 4)
                               + p.z * p.z / std::pow(c, 4));
    const double K = 1.0 / (a * a * b * b * c * c * std::pow(h, 4));
    const double H = std::abs(glm::dot(p, p) - a * a - b * b - c * c)
                     / (2 * a * a * b * b * c * c * std::pow(h, 3));
    const double d = std::sqrt(std::max(0.0, H * H - K));
    return Truth{H - d, H + d, H - d, H + d};
  };
  for (const int level : {5, 6}) {
    const Fidelity f = fidelity(test::make_ellipsoid(level, a, b, c), truth,
                                "ellipsoid level " + std::to_string(level));
    EXPECT_LT(f.kmax.median, kMedianBound);
    EXPECT_LT(f.kmin.median, kMedianBound);
  }
}

}  // namespace
}  // namespace glint
