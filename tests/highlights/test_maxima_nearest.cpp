// The maximum nearest a point, searched in growing balls (MaximaFinder::nearest), against brute
// force: every face solved, the nearest of all maxima taken by the same order (distance, then
// residual, then face). Real models, ridges (a cylinder's line of maxima merges across many
// faces) and regions.

#include <cmath>
#include <optional>
#include <random>
#include <string>
#include <tuple>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "glint/highlights/maximal_intensity.hpp"
#include "glint/io/mesh_io.hpp"
#include "glint/io/mesh_report.hpp"

#include "models.hpp"
#include "shapes.hpp"

namespace glint {
namespace {

glm::vec3 random_unit(std::mt19937& rng) {
  std::normal_distribution<float> g;
  return glm::normalize(glm::vec3(g(rng), g(rng), g(rng)));
}

std::optional<IntensityMaximum> brute_nearest(const Surface& s, const Illumination& il,
                                              const glm::dvec3& target,
                                              const Array<std::uint8_t>* mask = nullptr) {
  MaximaFinder brute;
  MaximaOptions o;
  o.cull = false;
  o.face_mask = mask;
  std::optional<IntensityMaximum> best;
  auto key = [&](const IntensityMaximum& m) {
    return std::tuple(glm::length(m.position - target), m.residual, m.face);
  };
  for (const IntensityMaximum& m : brute.find(s, il, o))
    if (!best || key(m) < key(*best)) best = m;
  return best;
}

void expect_same(const std::optional<IntensityMaximum>& got,
                 const std::optional<IntensityMaximum>& want, const std::string& what) {
  ASSERT_EQ(got.has_value(), want.has_value()) << what;
  if (!want) return;
  EXPECT_EQ(got->face, want->face) << what;
  EXPECT_EQ(got->position, want->position) << what;
}

// Targets near and far: corners of the mesh, points inside its box, and points just off the
// maxima (where tracking looks from the previous frame).
std::vector<glm::dvec3> targets_for(const Surface& s, const Illumination& il, std::mt19937& rng) {
  const BoundingBox box = bounding_box(s.mesh());
  std::uniform_real_distribution<float> u(0.f, 1.f);
  std::uniform_int_distribution<std::size_t> vertex(0, s.mesh().vertex_count() - 1);
  std::vector<glm::dvec3> targets;
  for (int k = 0; k < 3; ++k)
    targets.push_back(glm::dvec3(s.mesh().positions[vertex(rng)]));
  for (int k = 0; k < 2; ++k)
    targets.push_back(
        glm::dvec3(box.min + glm::vec3(u(rng), u(rng), u(rng)) * (box.max - box.min)));
  MaximaFinder finder;
  const auto& maxima = finder.find(s, il);
  for (std::size_t k = 0; k < maxima.size() && k < 3; ++k)
    targets.push_back(maxima[k].position
                      + 0.01 * double(box.diagonal()) * glm::dvec3(random_unit(rng)));
  return targets;
}

class NearestMaximum : public ::testing::TestWithParam<std::string> {};

TEST_P(NearestMaximum, IsTheNearestOfABruteForceSearch) {
  const Surface s(load_mesh(test::model_path(GetParam())).mesh);
  const BoundingBox box = bounding_box(s.mesh());
  const glm::vec3 centre = 0.5f * (box.min + box.max);
  const double diagonal = box.diagonal();
  std::mt19937 rng(11);
  MaximaFinder finder;
  for (int trial = 0; trial < 4; ++trial) {
    const Illumination il =
        trial % 2 == 0
            ? Illumination{Light::directional(random_unit(rng)),
                           Viewer::orthographic(random_unit(rng))}
            : Illumination{Light::point(centre + 2.f * float(diagonal) * random_unit(rng)),
                           Viewer::perspective(centre + 1.5f * float(diagonal) * random_unit(rng))};
    for (const glm::dvec3& target : targets_for(s, il, rng)) {
      const auto want = brute_nearest(s, il, target);
      for (const double r : {1e-4, 0.05}) {
        expect_same(
            finder.nearest(s, il, target, r * diagonal), want,
            GetParam() + " trial " + std::to_string(trial) + " radius " + std::to_string(r));
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Models, NearestMaximum, ::testing::ValuesIn(test::real_models()),
                         [](const auto& model) { return test::model_test_name(model.param); });

TEST(NearestMaximumShapes, ARidgeMergedAcrossTheBallsEdgeIsTheFullSearchsPoint) {
  // Lit across its axis, a cylinder's maxima lie on one line along it, with residual 0 on most
  // faces: they merge into one maximum, the lowest such face. The faces are renumbered so that
  // it lies at z = 6 and the second lowest at z = 2: a ball around z = 2 sees a merged point
  // inside it that is only part of the line, and must not take it.
  TriangleMesh mesh = test::make_cylinder(1.0, 8.0, 48, 64);  // z from 0 to 8
  const Illumination il{Light::directional(glm::normalize(glm::vec3(1, 0.2f, 0))),
                        Viewer::orthographic(glm::normalize(glm::vec3(1, -0.2f, 0)))};
  {
    const Surface before{TriangleMesh(mesh)};
    MaximaFinder brute;
    MaximaOptions o;
    o.cull = false;
    brute.find(before, il, o);
    auto exact_face_near = [&](double z) {
      Index best = kNoIndex;
      for (const IntensityMaximum& m : brute.accepted())
        if (m.residual == 0
            && (best == kNoIndex
                || std::abs(m.position.z - z) < std::abs(brute.accepted()[best].position.z - z)))
          best = Index(&m - brute.accepted().data());
      return brute.accepted()[best].face;
    };
    const Index at6 = exact_face_near(6.0), at2 = exact_face_near(2.0);
    std::swap(mesh.triangles[0], mesh.triangles[at6]);
    std::swap(mesh.triangles[1], mesh.triangles[at2 == 0 ? at6 : at2]);
  }
  const Surface s(std::move(mesh));
  const auto whole = brute_nearest(s, il, glm::dvec3(1.05, 0, 2.0));
  ASSERT_TRUE(whole);
  ASSERT_EQ(whole->face, 0u);  // the line is one maximum, at z = 6
  ASSERT_NEAR(whole->position.z, 6.0, 0.1);
  MaximaFinder finder;
  for (const double z : {2.0, 4.0, 6.0}) {
    const glm::dvec3 target(1.05, 0.0, z);
    for (const double r : {0.01, 0.3, 1.0})
      expect_same(finder.nearest(s, il, target, r), whole,
                  "z " + std::to_string(z) + " radius " + std::to_string(r));
  }
}

TEST(NearestMaximumShapes, ANoisySphereWithManyMaximaAtEveryBallSize) {
  // Bumps whose slopes reach 30° give dozens of maxima around the specular point, so balls of
  // every size cut through groups and leave nearer maxima just outside them.
  TriangleMesh mesh = test::make_icosphere(6);
  for (glm::vec3& p : mesh.positions)
    p *= 1.f + 0.03f * std::sin(20.f * p.x) * std::sin(20.f * p.y) * std::sin(20.f * p.z);
  const Surface s(std::move(mesh));
  std::mt19937 rng(8);
  MaximaFinder finder;
  for (int trial = 0; trial < 3; ++trial) {
    const Illumination il{Light::point(3.f * random_unit(rng)),
                          Viewer::perspective(2.5f * random_unit(rng))};
    // Targets among the maxima, where most balls see several of them.
    const std::vector<IntensityMaximum> maxima = finder.find(s, il);
    ASSERT_GE(maxima.size(), 6u);
    for (std::size_t k = 0; k < 16; ++k) {
      const glm::dvec3 target = maxima[k % maxima.size()].position
                                + (0.05 + 0.05 * double(k % 4)) * glm::dvec3(random_unit(rng));
      const auto want = brute_nearest(s, il, target);
      ASSERT_TRUE(want);
      for (const double r : {0.003, 0.02, 0.05, 0.1})
        expect_same(finder.nearest(s, il, target, r), want,
                    "trial " + std::to_string(trial) + " target " + std::to_string(k) + " radius "
                        + std::to_string(r));
    }
  }
}

TEST(NearestMaximumShapes, ASmallBallSearchesFewFacesAndARegionIsHonoured) {
  const Surface s(test::make_icosphere(6));  // 81,920 faces
  const glm::vec3 h = glm::normalize(glm::vec3(0.3f, 0.5f, 1.f));
  const Illumination il{Light::directional(h), Viewer::orthographic(h)};  // maximum at h
  MaximaFinder finder;
  const glm::dvec3 near = 1.02 * glm::dvec3(h) + glm::dvec3(0.01, 0, 0);
  const auto m = finder.nearest(s, il, near, 0.05);
  ASSERT_TRUE(m);
  EXPECT_LT(glm::length(m->position - glm::dvec3(h)), 0.02);
  EXPECT_LT(finder.stats().faces, s.mesh().face_count() / 20);
  // A region without the maximum: none, whatever the ball.
  Array<std::uint8_t> lower(s.mesh().face_count(), 0);
  for (std::size_t f = 0; f < s.mesh().face_count(); ++f)
    lower[f] = s.mesh().positions[s.mesh().triangles[f].x].z < 0;
  MaximaOptions o;
  o.face_mask = &lower;
  EXPECT_FALSE(finder.nearest(s, il, near, 0.05, o));
  expect_same(finder.nearest(s, il, near, 0.05, o), brute_nearest(s, il, near, &lower), "region");
}

}  // namespace
}  // namespace glint
