#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "glint/mesh/surface.hpp"

#include "shapes.hpp"

namespace glint {
namespace {

double angle(const glm::dvec3& a, const glm::dvec3& b) {
  // atan2 keeps small angles accurate where acos of a dot product near 1 would not.
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

TEST(Normals, SphereNormalsAreRadial) {
  // Vertices lie on the sphere; the angle-weighted normal of a symmetric-ish fan deviates from the
  // radius by a small fraction of the edge angle h/R (second-order on the icosphere).
  const Surface s(test::make_icosphere(4, 3.0));
  const double edge_angle = s.mean_edge_length() / 3.0;
  for (std::size_t v = 0; v < s.mesh().vertex_count(); ++v)
    ASSERT_LT(angle(s.vertex_normals()[v], s.mesh().positions[v]), 0.1 * edge_angle);
  // A chord triangle's plane is perpendicular to the radius through its circumcentre.
  for (std::size_t f = 0; f < s.mesh().face_count(); ++f) {
    const glm::uvec3& t = s.mesh().triangles[f];
    const glm::dvec3 a = s.mesh().positions[t.x], b = s.mesh().positions[t.y],
                     c = s.mesh().positions[t.z];
    const glm::dvec3 ab = b - a, ac = c - a, n = glm::cross(ab, ac);
    const glm::dvec3 centre =
        a
        + (glm::dot(ac, ac) * glm::cross(n, ab) + glm::dot(ab, ab) * glm::cross(ac, n))
              / (2.0 * glm::dot(n, n));
    ASSERT_LT(angle(s.face_normals()[f], centre), 1e-5) << "face " << f;  // outward
  }
}

TEST(Normals, CubeCornerIsTheDiagonalWhateverTheTriangulation) {
  // Each of the three faces at a cube corner meets it with a right angle in total, so the
  // angle-weighted normal is (1,1,1)/√3 however the square faces are split.
  for (bool other_diagonal : {false, true}) {
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                   {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    const unsigned quads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                  {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
    for (const auto& q : quads) {
      if (!other_diagonal) {
        m.triangles.emplace_back(q[0], q[1], q[2]);
        m.triangles.emplace_back(q[0], q[2], q[3]);
      } else {
        m.triangles.emplace_back(q[0], q[1], q[3]);
        m.triangles.emplace_back(q[1], q[2], q[3]);
      }
    }
    const Surface s(std::move(m));
    EXPECT_LT(angle(s.vertex_normals()[6], glm::vec3(1, 1, 1)), 1e-6);
    EXPECT_LT(angle(s.vertex_normals()[0], glm::vec3(-1, -1, -1)), 1e-6);
  }
}

TEST(Normals, NewPoseRecomputesNormals) {
  Surface s(test::make_icosphere(2));
  Array<glm::vec3> flipped = s.mesh().positions;
  for (glm::vec3& p : flipped)
    p.z = -p.z;  // mirror: normals mirror too, winding now inward
  const glm::vec3 before = s.vertex_normals()[0];
  s.set_positions(flipped);
  const glm::vec3 after = s.vertex_normals()[0];
  EXPECT_NEAR(after.x, -before.x, 1e-6);
  EXPECT_NEAR(after.z, before.z, 1e-6);
}

}  // namespace
}  // namespace glint
