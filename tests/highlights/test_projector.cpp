#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "glint/highlights/projector.hpp"

#include "shapes.hpp"

namespace glint {
namespace {

struct Probe {
  IntensityMaximum maximum;
  ProjectorFrame frame;
};

Probe probe(const Surface& s, const Illumination& il, const ProjectorOptions& options,
            const CurvatureOptions& c = {}) {
  MaximaFinder finder;
  const auto& maxima = finder.find(s, il);
  EXPECT_EQ(maxima.size(), 1u);
  return {maxima.at(0), make_projector(maxima.at(0), s.curvature(c), s, options)};
}

void expect_right_handed_orthonormal(const ProjectorFrame& f) {
  EXPECT_NEAR(glm::length(f.right), 1.f, 1e-5);
  EXPECT_NEAR(glm::length(f.up), 1.f, 1e-5);
  EXPECT_NEAR(glm::length(f.look), 1.f, 1e-5);
  EXPECT_NEAR(glm::dot(f.right, f.up), 0.f, 1e-5);
  EXPECT_NEAR(glm::dot(f.right, f.look), 0.f, 1e-5);
  EXPECT_NEAR(glm::dot(glm::cross(f.right, f.up), -f.look), 1.f, 1e-5);
}

TEST(Projector, SphereFrameLooksAlongTheInwardNormalAndIsSizedByCurvature) {
  // A ball of radius r = 0.2R around the maximum: the tangent-plane restriction of its tensor
  // underestimates κ = 1/R by about ψ²/4 ≈ 1 % (ψ = 0.2, the ball's angular radius), plus the
  // ~2 % discretisation error, so κ is checked to 4 %. σ = 0.995 makes the curvature size
  // 2R·sqrt(1 − σ²) ≈ 0.2R, below the cap 2r = 0.4R.
  const double R = 2.0, sigma = 0.995;
  const Surface s(test::make_icosphere(5, R));
  const glm::vec3 l = glm::normalize(glm::vec3(1, 2, 3)), v = glm::normalize(glm::vec3(-1, 1, 2));
  ProjectorOptions options;
  options.sigma = sigma;
  options.radius = 0.2 * R;
  const Probe p = probe(s, {Light::directional(l), Viewer::orthographic(v)}, options);
  const glm::vec3 h = glm::normalize(l + v);
  EXPECT_GT(glm::dot(p.frame.look, -h), std::cos(0.02f));  // look ≈ −N at the maximum
  expect_right_handed_orthonormal(p.frame);
  EXPECT_NEAR(p.frame.kappa.x, 1 / R, 0.04 / R);
  EXPECT_NEAR(p.frame.kappa.y, 1 / R, 0.04 / R);
  // s = (2/|κ|)·sqrt(1 − σ²) per axis, with the κ reported for that axis.
  for (int axis = 0; axis < 2; ++axis)
    EXPECT_NEAR(p.frame.size[axis],
                2.0 / std::abs(p.frame.kappa[axis]) * std::sqrt(1 - sigma * sigma), 1e-5);
  const double expected = 2 * R * std::sqrt(1 - sigma * sigma);
  EXPECT_NEAR(p.frame.size.x, expected, 0.04 * expected);
}

TEST(Projector, HighlightScaleBallAgreesWithTheVertexField) {
  // The same small ball evaluated at the maximum and interpolated from the per-vertex field.
  const Surface s(test::make_torus(3, 1, 192, 64));
  CurvatureOptions c;
  c.radius = 0.15;
  const Illumination il{Light::directional({1, 0, 0.2f}), Viewer::orthographic({1, 0, 0.2f})};
  ProjectorOptions at_point;
  at_point.radius = 0.15;
  MaximaFinder finder;
  const auto& maxima = finder.find(s, il);
  ASSERT_EQ(maxima.size(), 2u);  // the Gauss map covers the sphere twice: outer and inner side
  for (const IntensityMaximum& m : maxima) {
    const ProjectorFrame interpolated = make_projector(m, s.curvature(c), s, {});
    const ProjectorFrame direct = make_projector(m, s.curvature(c), s, at_point);
    EXPECT_NEAR(direct.kappa.x, interpolated.kappa.x, 0.02);
    EXPECT_NEAR(direct.kappa.y, interpolated.kappa.y, 0.02);
    EXPECT_GT(std::abs(glm::dot(direct.right, interpolated.right)), 0.999f);
  }
}

TEST(Projector, SizeIsCappedByTheCurvatureBall) {
  const Surface s(test::make_icosphere(5, 2.0));
  const Probe p = probe(s, {Light::directional({0, 0, 1}), Viewer::orthographic({0, 1, 1})}, {});
  const double r = s.curvature({}).radius;
  EXPECT_FLOAT_EQ(p.frame.size.x, float(2 * r));
  EXPECT_FLOAT_EQ(p.frame.size.y, float(2 * r));
}

TEST(Projector, CylinderFrameRunsAlongTheAxis) {
  // On a cylinder the maxima form a ridge along the axis; right = e_min follows the axis (zero
  // curvature, capped size) and up = e_max runs around it with s = (2/κ)·sqrt(1 − σ²), κ = 1/R.
  const double R = 0.5;
  const Surface s(test::make_cylinder(R, 4.0, 96, 160));
  CurvatureOptions c;
  c.radius = 0.12;
  ProjectorOptions options;
  options.radius = 1.0;
  const glm::vec3 h = glm::normalize(glm::vec3(1, 0.3f, 0));
  MaximaFinder finder;
  const auto& maxima = finder.find(s, {Light::directional(h), Viewer::orthographic(h)});
  ASSERT_EQ(maxima.size(), 1u) << "one ridge, one maximum";
  const ProjectorFrame f = make_projector(maxima[0], s.curvature(c), s, options);
  expect_right_handed_orthonormal(f);
  EXPECT_GT(std::abs(f.right.z), 0.999f);
  EXPECT_FLOAT_EQ(f.size.x, 2.f);
  EXPECT_NEAR(f.size.y, 2 * R * std::sqrt(1 - 0.81), 0.05 * 2 * R * std::sqrt(1 - 0.81));
}

TEST(Projector, TextureCoordinatesAndMasks) {
  ProjectorFrame f;
  f.center = {1, 2, 3};
  f.right = {1, 0, 0};
  f.up = {0, 1, 0};
  f.look = {0, 0, -1};
  f.size = {2, 4};
  f.depth_range = 0.5f;
  EXPECT_EQ(projective_texcoord(f, f.center), glm::vec2(0.5f, 0.5f));
  EXPECT_EQ(projective_texcoord(f, f.center + glm::vec3(1, 0, 0)), glm::vec2(1.f, 0.5f));
  EXPECT_EQ(projective_texcoord(f, f.center + glm::vec3(0, -2, 0)), glm::vec2(0.5f, 0.f));
  const glm::vec3 towards_projector(0, 0, 1);
  EXPECT_TRUE(projector_covers(f, f.center, towards_projector));
  EXPECT_FALSE(projector_covers(f, f.center, -towards_projector)) << "faces away";
  EXPECT_FALSE(projector_covers(f, f.center + glm::vec3(0, 0, -0.6f), towards_projector))
      << "too deep";
  EXPECT_TRUE(projector_covers(f, f.center + glm::vec3(0, 0, -0.4f), towards_projector));
  EXPECT_FALSE(projector_covers(f, f.center + glm::vec3(1.1f, 0, 0), towards_projector))
      << "outside";
}

TEST(Projector, ArtistOffsetsMoveRotateAndScale) {
  ProjectorFrame f;
  f.size = {2, 4};
  ProjectorOffsets o;
  o.translate_u = 0.5f;
  o.translate_v = -0.25f;
  o.rotation = float(std::numbers::pi / 2);
  o.scale_u = 3;
  const ProjectorFrame g = apply_offsets(f, o);
  // Translation in units of s along the unrotated axes: 0.5·2 along x, −0.25·4 along y.
  EXPECT_NEAR(g.center.x, 1.f, 1e-6);
  EXPECT_NEAR(g.center.y, -1.f, 1e-6);
  // A quarter turn counter-clockwise seen from the projector: right → up, up → −right.
  EXPECT_NEAR(glm::dot(g.right, f.up), 1.f, 1e-6);
  EXPECT_NEAR(glm::dot(g.up, -f.right), 1.f, 1e-6);
  EXPECT_NEAR(glm::dot(glm::cross(g.right, g.up), -g.look), 1.f, 1e-6);
  EXPECT_EQ(g.size, glm::vec2(6, 4));
}

TEST(Projector, PerVertexCoordinatesMatchThePointwiseDefinition) {
  const Surface s(test::make_icosphere(3));
  const Probe p = probe(s, {Light::directional({0, 0, 1}), Viewer::orthographic({0, 0, 1})}, {});
  Array<glm::vec2> uv;
  Array<std::uint8_t> covered;
  projective_texcoords(p.frame, s.mesh().positions, s.vertex_normals(), uv, covered);
  std::size_t count = 0;
  for (std::size_t i = 0; i < uv.size(); ++i) {
    EXPECT_EQ(uv[i], projective_texcoord(p.frame, s.mesh().positions[i]));
    count += covered[i];
    if (covered[i]) {
      EXPECT_GT(s.mesh().positions[i].z, 0.f);  // never the far side
    }
  }
  EXPECT_GT(count, 0u);
}

}  // namespace
}  // namespace glint
