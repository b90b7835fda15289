// A maximum is a point the viewer sees lit: N·L > 0 and N·V > 0 there, with its residual the real
// |N̂ − Ĥ| at the point returned. Light from behind the model (L ≈ −V) turns the corners' halfway
// vectors wildly, and a low-poly mesh spreads its vertex normals widely; in both cases the
// linear solve's tolerance grows large enough to accept points that are no maxima at all.

#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "glint/highlights/maximal_intensity.hpp"
#include "glint/io/mesh_io.hpp"

#include "models.hpp"

namespace glint {
namespace {

glm::dvec3 point_of(const Surface& s, const IntensityMaximum& m) {
  const glm::uvec3 t = s.mesh().triangles[m.face];
  const glm::dvec3 p0 = s.mesh().positions[t.x], p1 = s.mesh().positions[t.y],
                   p2 = s.mesh().positions[t.z];
  return p0 + m.alpha * (p1 - p0) + m.beta * (p2 - p0);
}

// |N̂ − Ĥ| recomputed from the mesh at the reported barycentrics.
double recomputed_residual(const Surface& s, const Illumination& il, const IntensityMaximum& m) {
  const glm::uvec3 t = s.mesh().triangles[m.face];
  glm::dvec3 n(0.0), h(0.0);
  const double w[3] = {1.0 - m.alpha - m.beta, m.alpha, m.beta};
  for (int k = 0; k < 3; ++k) {
    n += w[k] * glm::dvec3(s.vertex_normals()[t[k]]);
    h += w[k] * glm::dvec3(halfway_vector(il, s.mesh().positions[t[k]]));
  }
  return glm::length(glm::normalize(n) - glm::normalize(h));
}

void expect_every_maximum_lit_seen_and_honest(const Surface& s, const Illumination& il,
                                              bool exact) {
  MaximaFinder finder;
  MaximaOptions options;
  options.exact = exact;
  for (bool cull : {true, false}) {
    options.cull = cull;
    for (const IntensityMaximum& m : finder.find(s, il, options)) {
      SCOPED_TRACE(testing::Message() << "face " << m.face << (cull ? " culled" : " brute force")
                                      << (exact ? " exact" : " linear"));
      const glm::dvec3 p = point_of(s, m);
      EXPECT_LT(glm::length(p - m.position), 1e-9 * (1.0 + glm::length(p)));
      EXPECT_GT(glm::dot(m.normal, glm::dvec3(il.light.towards(glm::vec3(p)))), 0.0);
      EXPECT_GT(glm::dot(m.normal, glm::dvec3(il.viewer.towards(glm::vec3(p)))), 0.0);
      EXPECT_NEAR(m.residual, recomputed_residual(s, il, m), 1e-6);
      EXPECT_LE(m.residual, exact ? kExactResidual : kLinearResidual);
    }
  }
}

TEST(MaximaLitAndSeen, LightBehindTheBearGivesNoMaximumOnTheDarkSide) {
  const Surface s(load_mesh(test::model_path("cgal/bear.off")).mesh);
  const Illumination cases[] = {
      {Light::point({0, 0, -3}), Viewer::perspective({0, 0, 3})},
      {Light::directional({0, 0, -1}), Viewer::perspective({0, 0, 3})},
      {Light::point({0, 0, -3}), Viewer::orthographic({0, 0, 1})},
      {Light::point({0.3f, 0.2f, -3}), Viewer::perspective({0, 0, 3})},
  };
  for (const Illumination& il : cases)
    for (bool exact : {false, true})
      expect_every_maximum_lit_seen_and_honest(s, il, exact);
}

TEST(MaximaLitAndSeen, GrazingAndSideLightsOnTheBear) {
  const Surface s(load_mesh(test::model_path("cgal/bear.off")).mesh);
  const Illumination cases[] = {
      {Light::directional({1, 0, 0.05f}), Viewer::orthographic({0, 0, 1})},
      {Light::point({1.5f, 0, -1}), Viewer::perspective({0, 0, 3})},
      {Light::directional({0.4f, 0.6f, 1}), Viewer::perspective({0.3f, 0.4f, 3})},
  };
  for (const Illumination& il : cases)
    expect_every_maximum_lit_seen_and_honest(s, il, false);
}

// The cube's vertex normals are its corners' diagonals. For light and view along (1, 1, 1) the
// only point with N̂ = Ĥ is the corner (1, 1, 1): the exact search finds it, and the linear one
// must find it too (or nothing), never a point mid-face or at another corner.
TEST(MaximaLitAndSeen, LowPolyCubeMaximumIsTheLitCorner) {
  const Surface s(load_mesh(test::model_path("cgal/cube.off")).mesh);
  const Illumination il{Light::directional({1, 1, 1}), Viewer::orthographic({1, 1, 1})};
  for (bool exact : {false, true}) {
    expect_every_maximum_lit_seen_and_honest(s, il, exact);
    MaximaFinder finder;
    MaximaOptions options;
    options.exact = exact;
    const auto& maxima = finder.find(s, il, options);
    ASSERT_EQ(maxima.size(), 1u) << (exact ? "exact" : "linear");
    EXPECT_NEAR(glm::length(maxima[0].position - glm::dvec3(1, 1, 1)), 0.0, 1e-6);
  }
}

}  // namespace
}  // namespace glint
