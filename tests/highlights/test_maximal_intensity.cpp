// Maximal-intensity points against closed forms (the sphere), an independent solve (a triangle
// built so the answer is known), and brute force as the oracle for the culled search.

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <thread>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "glint/highlights/maximal_intensity.hpp"
#include "glint/io/mesh_io.hpp"
#include "glint/io/mesh_report.hpp"
#include "glint/mesh/parallel.hpp"

#include "models.hpp"
#include "shapes.hpp"

namespace glint {
namespace {

glm::vec3 random_unit(std::mt19937& rng) {
  std::normal_distribution<float> g;
  return glm::normalize(glm::vec3(g(rng), g(rng), g(rng)));
}

// A light and viewer pair that is not nearly opposed (H is then well defined).
Illumination random_orthographic(std::mt19937& rng) {
  glm::vec3 l, v;
  do {
    l = random_unit(rng);
    v = random_unit(rng);
  } while (glm::dot(l, v) < -0.8f);
  return {Light::directional(l), Viewer::orthographic(v)};
}

double sphere_error(int level, const Illumination& il, double R) {
  const Surface s(test::make_icosphere(level, R));
  MaximaFinder finder;
  const auto& maxima = finder.find(s, il);
  EXPECT_EQ(maxima.size(), 1u) << "level " << level;
  if (maxima.empty()) return 1e9;
  const glm::dvec3 expected = R * glm::normalize(glm::dvec3(il.light.vector + il.viewer.vector));
  // The highlight's normal equals H there.
  EXPECT_GT(
      glm::dot(maxima[0].normal, glm::normalize(glm::dvec3(il.light.vector + il.viewer.vector))),
      std::cos(0.02));
  return glm::length(maxima[0].position - expected);
}

TEST(MaximalIntensity, SphereHasOneMaximumAtTheClosedForm) {
  std::mt19937 rng(1);
  const double R = 1.7;
  for (int trial = 0; trial < 8; ++trial) {
    const Illumination il = random_orthographic(rng);
    EXPECT_LT(sphere_error(5, il, R), 0.01 * R);  // 20,480 faces
  }
}

TEST(MaximalIntensity, SphereErrorConvergesUnderRefinement) {
  std::mt19937 rng(2);
  for (int trial = 0; trial < 4; ++trial) {
    const Illumination il = random_orthographic(rng);
    double previous = 1e9;
    for (int level = 3; level <= 6; ++level) {
      const double e = sphere_error(level, il, 1.0);
      // The point lies on a chord triangle whose distance to the sphere is O(h²): each level
      // halves h, so the error falls by about four; allow a margin for where the point lands.
      EXPECT_LT(e, std::max(0.6 * previous, 2e-5)) << "level " << level;
      previous = e;
    }
  }
}

TEST(MaximalIntensity, ExactRefinementSatisfiesTheNormalisedCondition) {
  std::mt19937 rng(3);
  const Surface s(test::make_icosphere(4));
  MaximaFinder finder;
  MaximaOptions exact;
  exact.exact = true;
  for (int trial = 0; trial < 6; ++trial) {
    const Illumination il = random_orthographic(rng);
    const auto& maxima = finder.find(s, il, exact);
    ASSERT_EQ(maxima.size(), 1u);
    EXPECT_LE(maxima[0].residual, kExactResidual);
    EXPECT_NEAR(glm::dot(maxima[0].normal, maxima[0].halfway), 1.0, 1e-9);
  }
}

TEST(MaximalIntensity, PointLightAndPerspectiveEyeOnASphere) {
  // The exact mode finds a point where the interpolated normal equals the interpolated halfway
  // vector; on the sphere the true normal there (the radius) must point along H(p) too.
  const Surface s(test::make_icosphere(5));
  MaximaFinder finder;
  MaximaOptions exact;
  exact.exact = true;
  const Illumination il{Light::point({4, 3, 2}), Viewer::perspective({-1, 2, 5})};
  const auto& maxima = finder.find(s, il, exact);
  ASSERT_EQ(maxima.size(), 1u);
  const glm::dvec3 p = maxima[0].position;
  const glm::dvec3 h = glm::dvec3(halfway_vector(il, glm::vec3(p)));
  EXPECT_GT(glm::dot(glm::normalize(p), h), std::cos(0.01));
  EXPECT_LT(std::abs(glm::length(p) - 1.0), 1e-3);
}

// A triangle whose exact maximum is known from an independent 3×3 solve.
TEST(MaximalIntensity, ExactSolveMatchesAnIndependentSolution) {
  FaceSample s;
  s.p[0] = {0, 0, 0};
  s.p[1] = {1, 0, 0};
  s.p[2] = {0, 1, 0};
  const glm::dvec3 u[3] = {{-0.1, -0.1, 1}, {0.2, 0, 1}, {0, 0.2, 1}};
  for (int k = 0; k < 3; ++k) {
    s.n[k] = glm::normalize(u[k]);
    s.h[k] = {0, 0, 1};
  }
  s.face_normal = {0, 0, 1};
  // normalize(Σλ Ni) = z  ⇔  Σλ Ni.x = 0, Σλ Ni.y = 0, Σλ = 1 (Cramer's rule).
  const double m[3][3] = {
      {s.n[0].x, s.n[1].x, s.n[2].x}, {s.n[0].y, s.n[1].y, s.n[2].y}, {1, 1, 1}};
  auto det3 = [](const double a[3][3]) {
    return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
           - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
           + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  };
  double replaced[3][3];
  std::copy(&m[0][0], &m[0][0] + 9, &replaced[0][0]);
  for (int r = 0; r < 3; ++r)
    replaced[r][1] = r == 2 ? 1 : 0;
  const double alpha = det3(replaced) / det3(m);
  std::copy(&m[0][0], &m[0][0] + 9, &replaced[0][0]);
  for (int r = 0; r < 3; ++r)
    replaced[r][2] = r == 2 ? 1 : 0;
  const double beta = det3(replaced) / det3(m);

  const auto exact = solve_face(s, 0, true);
  ASSERT_TRUE(exact.has_value());
  EXPECT_NEAR(exact->alpha, alpha, 1e-9);
  EXPECT_NEAR(exact->beta, beta, 1e-9);
  // The linear least-squares solution (eq. 8) is close but not equal: the unit normals'
  // interpolant is shorter than 1 where H is.
  const auto linear = solve_face(s, 0, false);
  ASSERT_TRUE(linear.has_value());
  EXPECT_NEAR(linear->alpha, alpha, 0.02);
  EXPECT_NEAR(linear->beta, beta, 0.02);
  EXPECT_GT(linear->residual, 1e-4);
  EXPECT_LE(linear->residual, acceptance_tolerance(s));
  // Moving H outside the normals' cone leaves no maximum, and the direction test says so.
  for (int k = 0; k < 3; ++k)
    s.h[k] = glm::normalize(glm::dvec3(0.5, 0.5, 1));
  EXPECT_FALSE(solve_face(s, 0, false).has_value());
  EXPECT_TRUE(direction_test_culls(s));
}

TEST(MaximalIntensity, CullingTestsNeverRejectAnAcceptedRandomFace) {
  // Random triangles with normals scattered around random halfway vectors: whenever either solve
  // accepts, neither culling test may reject.
  std::mt19937 rng(4);
  std::normal_distribution<double> g;
  int accepted = 0;
  for (int trial = 0; trial < 200000; ++trial) {
    FaceSample s;
    const glm::dvec3 axis = glm::dvec3(random_unit(rng));
    const double spread =
        std::pow(10.0, -2.5 + 2.5 * std::uniform_real_distribution<double>()(rng));
    for (int k = 0; k < 3; ++k) {
      s.p[k] = glm::dvec3(g(rng), g(rng), g(rng));
      s.n[k] = glm::normalize(axis + spread * glm::dvec3(g(rng), g(rng), g(rng)));
      s.h[k] = glm::normalize(axis + 0.3 * spread * glm::dvec3(g(rng), g(rng), g(rng)));
    }
    s.face_normal = glm::normalize(glm::cross(s.p[1] - s.p[0], s.p[2] - s.p[0]));
    for (bool exact : {false, true}) {
      if (!solve_face(s, 0, exact)) continue;
      ++accepted;
      ASSERT_FALSE(facing_test_culls(s)) << "trial " << trial;
      ASSERT_FALSE(direction_test_culls(s)) << "trial " << trial;
    }
  }
  EXPECT_GT(accepted, 10000);
}

void expect_culling_sound(const Surface& s, const Illumination& il, bool exact,
                          const std::string& what) {
  MaximaFinder brute, culled;
  MaximaOptions b, c;
  b.cull = false;
  b.exact = c.exact = exact;
  brute.find(s, il, b);
  culled.find(s, il, c);
  const Array<Index>& survivors = culled.solved_faces();
  for (const IntensityMaximum& m : brute.accepted())
    ASSERT_TRUE(std::binary_search(survivors.begin(), survivors.end(), m.face))
        << what << ": culling dropped face " << m.face << " that brute force accepts";
  ASSERT_EQ(culled.maxima().size(), brute.maxima().size()) << what;
  for (std::size_t i = 0; i < brute.maxima().size(); ++i) {
    EXPECT_EQ(culled.maxima()[i].face, brute.maxima()[i].face) << what;
    EXPECT_EQ(culled.maxima()[i].position, brute.maxima()[i].position) << what;
  }
  const MaximaStats& st = culled.stats();
  EXPECT_EQ(st.faces, s.mesh().face_count());
  EXPECT_GE(st.faces, st.after_facing_test);
  EXPECT_GE(st.after_facing_test, st.after_direction_test);
  EXPECT_EQ(st.after_direction_test, st.solved);
  EXPECT_GE(st.solved, st.accepted);
  EXPECT_GE(st.accepted, culled.maxima().size());
}

class RealModelCulling : public ::testing::TestWithParam<std::string> {};

TEST_P(RealModelCulling, IsSoundAgainstBruteForce) {
  const Surface s(load_mesh(test::model_path(GetParam())).mesh);
  const BoundingBox box = bounding_box(s.mesh());
  const glm::vec3 centre = 0.5f * (box.min + box.max);
  const float size = box.diagonal();
  std::mt19937 rng(5);
  for (int trial = 0; trial < 6; ++trial) {
    expect_culling_sound(s, random_orthographic(rng), trial % 2 == 1, GetParam() + " orthographic");
    const Illumination perspective{Light::point(centre + 2.f * size * random_unit(rng)),
                                   Viewer::perspective(centre + 1.5f * size * random_unit(rng))};
    expect_culling_sound(s, perspective, trial % 2 == 0, GetParam() + " perspective");
  }
}

INSTANTIATE_TEST_SUITE_P(Models, RealModelCulling, ::testing::ValuesIn(test::real_models()),
                         [](const auto& model) { return test::model_test_name(model.param); });

// Studio's orbit runs the search beside the silhouettes' worker, which takes chunks of the
// cull and the solve once it is done (ThreadLoan): the maxima, the faces solved and the counts
// must be the search's own, whoever ran which chunk.
TEST(MaximalIntensity, ASearchSharedWithALentThreadFindsTheSameMaxima) {
  const Surface s(load_mesh(test::model_path("glmark2/bunny.obj")).mesh);
  const BoundingBox box = bounding_box(s.mesh());
  const glm::vec3 centre = 0.5f * (box.min + box.max);
  const float size = box.diagonal();
  MaximaFinder alone, shared;
  std::size_t helped = 0;
  for (int frame = 0; frame < 8; ++frame) {
    const float a = 0.7f * float(frame);
    const Illumination il{
        Light::point(centre + 3.f * size * glm::vec3(std::cos(a), 0.5f, std::sin(a))),
        Viewer::perspective(centre + glm::vec3(0.3f, 0.2f, 2.f) * size)};
    const std::vector<IntensityMaximum> expected = alone.find(s, il);
    std::vector<IntensityMaximum> found;
    ThreadLoan loan;  // a new worker each frame, as Studio's
    std::thread helper([&] { loan.help(); });
    {
      const ThreadLoan::Use use(&loan);
      found = shared.find(s, il);
    }
    helper.join();  // the Use's end released it
    helped += loan.chunks_helped();
    ASSERT_FALSE(expected.empty()) << "frame " << frame;
    ASSERT_EQ(found.size(), expected.size()) << "frame " << frame;
    for (std::size_t i = 0; i < found.size(); ++i) {
      ASSERT_EQ(found[i].face, expected[i].face) << "frame " << frame;
      ASSERT_EQ(found[i].position, expected[i].position) << "frame " << frame;
      ASSERT_EQ(found[i].residual, expected[i].residual) << "frame " << frame;
    }
    EXPECT_EQ(shared.solved_faces(), alone.solved_faces()) << "frame " << frame;
    EXPECT_EQ(shared.stats().after_facing_test, alone.stats().after_facing_test);
    EXPECT_EQ(shared.stats().after_direction_test, alone.stats().after_direction_test);
    EXPECT_EQ(shared.stats().accepted, alone.stats().accepted);
  }
  RecordProperty("chunks_helped", int(helped));
}

TEST(MaximalIntensity, FewFacesOfASphereReachTheSolve) {
  const Surface s(test::make_icosphere(6));  // 81,920 faces
  MaximaFinder finder;
  std::mt19937 rng(6);
  for (int trial = 0; trial < 4; ++trial) {
    finder.find(s, random_orthographic(rng));
    EXPECT_LT(finder.stats().solved, s.mesh().face_count() / 100);
    EXPECT_GT(finder.stats().solved, 0u);
    // Half the sphere faces away from H.
    EXPECT_NEAR(double(finder.stats().after_facing_test), 0.5 * double(s.mesh().face_count()),
                0.02 * double(s.mesh().face_count()));
  }
}

TEST(MaximalIntensity, FaceMaskLimitsTheSearchToARegion) {
  const Surface s(test::make_icosphere(4));
  const Illumination il{Light::directional({0, 0, 1}),
                        Viewer::orthographic({0, 0, 1})};  // max at +z
  Array<std::uint8_t> upper(s.mesh().face_count()), lower(s.mesh().face_count());
  for (std::size_t f = 0; f < s.mesh().face_count(); ++f) {
    const glm::uvec3 t = s.mesh().triangles[f];
    const float z =
        s.mesh().positions[t.x].z + s.mesh().positions[t.y].z + s.mesh().positions[t.z].z;
    upper[f] = z > 0;
    lower[f] = z <= 0;
  }
  MaximaFinder finder;
  MaximaOptions o;
  o.face_mask = &upper;
  EXPECT_EQ(finder.find(s, il, o).size(), 1u);
  o.face_mask = &lower;
  EXPECT_TRUE(finder.find(s, il, o).empty());
  EXPECT_EQ(finder.stats().faces, std::size_t(std::count(lower.begin(), lower.end(), 1)));
  o.cull = false;
  EXPECT_TRUE(finder.find(s, il, o).empty());
}

}  // namespace
}  // namespace glint
