#include <random>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "glint/io/mesh_io.hpp"
#include "glint/io/mesh_report.hpp"
#include "glint/mesh/surface_pick.hpp"

#include "models.hpp"
#include "shapes.hpp"

namespace glint {
namespace {

TEST(SurfacePick, RayThroughTheSphereCentreHitsTheNearSideAtRadius) {
  const Surface s(test::make_icosphere(4, 2.0));
  const Ray ray{{0.3f, -0.2f, 10.f}, {0.f, 0.f, -1.f}};
  const auto hit = pick_surface(s, ray);
  ASSERT_TRUE(hit);
  // The icosphere's flat faces lie inside the sphere by at most R(1 − cos(edge/2R)) ≈ 0.3 % R.
  const float z = std::sqrt(4.f - 0.09f - 0.04f);
  EXPECT_NEAR(hit->position.z, z, 0.01f * 2.f);
  // The interpolated normal points along the radius: within the faces' angular size (~4°).
  EXPECT_GT(glm::dot(hit->normal, glm::vec3(0.3f, -0.2f, z) / 2.f), std::cos(0.07f));
  EXPECT_NEAR(glm::length(hit->normal), 1.f, 1e-5f);
  // Barycentric weights reproduce the position.
  const glm::uvec3 t = s.mesh().triangles[hit->face];
  const glm::vec3 p = (1 - hit->alpha - hit->beta) * s.mesh().positions[t.x]
                      + hit->alpha * s.mesh().positions[t.y] + hit->beta * s.mesh().positions[t.z];
  EXPECT_LT(glm::length(p - hit->position), 1e-5f);
}

TEST(SurfacePick, RayMissingTheModelFindsNothing) {
  const Surface s(test::make_icosphere(3, 1.0));
  EXPECT_FALSE(pick_surface(s, Ray{{1.5f, 0.f, 5.f}, {0.f, 0.f, -1.f}}));
  EXPECT_FALSE(pick_surface(s, Ray{{0.f, 0.f, 5.f}, {0.f, 0.f, 1.f}}));  // pointing away
}

// The cluster-accelerated pick against the brute force on real models: same face (or the same
// distance where the ray meets a shared edge) for random rays aimed at the model.
TEST(SurfacePick, MatchesBruteForceOnRealModels) {
  for (const std::string& name : test::real_models()) {
    const Surface s(load_mesh(test::model_path(name)).mesh);
    const BoundingBox box = bounding_box(s.mesh());
    const glm::vec3 centre = 0.5f * (box.min + box.max);
    const float size = float(box.diagonal());
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1.f, 1.f);
    int hits = 0;
    for (int i = 0; i < 200; ++i) {
      const glm::vec3 from =
          centre + 2.f * size * glm::normalize(glm::vec3(u(rng), u(rng), u(rng)));
      const glm::vec3 to = centre + 0.3f * size * glm::vec3(u(rng), u(rng), u(rng));
      const Ray ray{from, to - from};
      const auto fast = pick_surface(s, ray), slow = pick_surface_brute_force(s, ray);
      ASSERT_EQ(bool(fast), bool(slow)) << name << " ray " << i;
      if (!fast) continue;
      ++hits;
      EXPECT_NEAR(fast->t, slow->t, 1e-6f) << name << " ray " << i;
    }
    EXPECT_GT(hits, 40) << name;
  }
}

// Against brute force: every face of the sphere whose centroid lies in the ball (a small ball
// on a convex closed surface covers one connected patch).
TEST(SurfacePick, BrushCoversExactlyTheFacesWhoseCentroidIsInside) {
  const Surface s(test::make_icosphere(4, 1.0));
  const auto hit = pick_surface(s, Ray{{0.1f, 0.2f, 5.f}, {0.f, 0.f, -1.f}});
  ASSERT_TRUE(hit);
  const float radius = 0.3f;
  const std::vector<Index> painted = faces_under_brush(s, hit->face, hit->position, radius);
  std::vector<Index> expected;
  const TriangleMesh& m = s.mesh();
  for (Index f = 0; f < m.face_count(); ++f) {
    const glm::vec3 c = (m.positions[m.triangles[f].x] + m.positions[m.triangles[f].y]
                         + m.positions[m.triangles[f].z])
                        / 3.f;
    if (glm::length(c - hit->position) <= radius || f == hit->face) expected.push_back(f);
  }
  EXPECT_EQ(painted, expected);
  // About the ball's share of the sphere's area: π r² / 4π R² of the faces (within 25 %).
  const double share = double(m.face_count()) * radius * radius / 4.0;
  EXPECT_NEAR(double(painted.size()), share, 0.25 * share);
}

TEST(SurfacePick, BrushStaysOnThePartItTouches) {
  // Two spheres 2.1 apart: a brush of radius 1.5 at the first one's surface reaches into the
  // second one's volume but paints only the first.
  TriangleMesh a = test::make_icosphere(3, 1.0);
  const TriangleMesh b = test::make_icosphere(3, 1.0);
  const Index offset = Index(a.positions.size());
  for (const glm::vec3& p : b.positions)
    a.positions.push_back(p + glm::vec3(2.1f, 0, 0));
  for (const glm::uvec3& t : b.triangles)
    a.triangles.push_back(t + glm::uvec3(offset));
  const Surface s(std::move(a));
  const auto hit =
      pick_surface(s, Ray{{5.f, 0.f, 0.f}, {-1.f, 0.f, 0.f}});  // second sphere's +x side
  ASSERT_TRUE(hit);
  for (const Index f : faces_under_brush(s, hit->face, {1.f, 0.f, 0.f}, 1.5f))
    EXPECT_GE(f, b.triangles.size()) << "face of the other sphere";
}

}  // namespace
}  // namespace glint
