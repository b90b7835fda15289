#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "glint/highlights/halfway.hpp"

namespace glint {
namespace {

TEST(Halfway, DirectionalLightAndOrthographicViewAreUniform) {
  Illumination il{Light::directional({1, 0, 0}), Viewer::orthographic({0, 1, 0})};
  EXPECT_TRUE(il.uniform_halfway());
  const glm::vec3 h = halfway_vector(il, {5, -3, 2});
  EXPECT_NEAR(h.x, std::sqrt(0.5f), 1e-6);
  EXPECT_NEAR(h.y, std::sqrt(0.5f), 1e-6);
  EXPECT_NEAR(h.z, 0.f, 1e-6);
}

TEST(Halfway, PointLightAndPerspectiveEyeVaryPerPoint) {
  // Light and eye both at (0, 0, 10): at the origin L = V = z, so H = z; at (10, 0, 0) both point
  // along (−1, 0, 1)/√2.
  Illumination il{Light::point({0, 0, 10}), Viewer::perspective({0, 0, 10})};
  EXPECT_FALSE(il.uniform_halfway());
  const glm::vec3 a = halfway_vector(il, {0, 0, 0});
  EXPECT_NEAR(a.z, 1.f, 1e-6);
  const glm::vec3 b = halfway_vector(il, {10, 0, 0});
  EXPECT_NEAR(b.x, -std::sqrt(0.5f), 1e-6);
  EXPECT_NEAR(b.z, std::sqrt(0.5f), 1e-6);
  Array<glm::vec3> out;
  compute_halfway_vectors(il, {{0, 0, 0}, {10, 0, 0}}, out);
  EXPECT_EQ(out[1], b);
}

TEST(Halfway, OpposedLightAndViewHaveNoHalfway) {
  Illumination il{Light::directional({0, 0, 1}), Viewer::orthographic({0, 0, -1})};
  EXPECT_EQ(halfway_vector(il, {0, 0, 0}), glm::vec3(0.f));
}

}  // namespace
}  // namespace glint
