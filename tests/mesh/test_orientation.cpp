// Faces that disagree with their neighbours are turned, and closed inside-out parts are turned
// outward (orientation.hpp), so that normals point out and the highlight lands where the light
// and the viewer say: a sphere with its x > 0 faces reversed, a fully inside-out sphere and
// CGAL's inside-out tetrahedron all get the closed-form maximum centre + R·normalize(L + V).

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "glint/highlights/maximal_intensity.hpp"
#include "glint/io/mesh_io.hpp"
#include "glint/io/mesh_report.hpp"
#include "glint/mesh/surface.hpp"

#include "models.hpp"
#include "shapes.hpp"

namespace glint {
namespace {

// Every face normal points away from the centre (the shapes here are star-shaped about it).
void expect_outward(const Surface& s, const glm::vec3& centre) {
  const TriangleMesh& m = s.mesh();
  for (std::size_t f = 0; f < m.face_count(); ++f) {
    const glm::uvec3 t = m.triangles[f];
    const glm::vec3 c = (m.positions[t.x] + m.positions[t.y] + m.positions[t.z]) / 3.f;
    ASSERT_GT(glm::dot(s.face_normals()[f], c - centre), 0.f) << "face " << f;
  }
  EXPECT_EQ(s.topology().inconsistent_edges, 0u);
}

TriangleMesh reversed_where(TriangleMesh m, bool (*reverse)(const glm::vec3&)) {
  for (glm::uvec3& t : m.triangles)
    if (reverse((m.positions[t.x] + m.positions[t.y] + m.positions[t.z]) / 3.f))
      std::swap(t.y, t.z);
  return m;
}

void expect_sphere_maximum(const Surface& s) {
  const Illumination il{Light::directional({0.3f, 0.4f, 1.f}), Viewer::orthographic({0, 0, 1})};
  MaximaFinder finder;
  const auto& maxima = finder.find(s, il);
  ASSERT_EQ(maxima.size(), 1u);
  const glm::dvec3 expected = glm::normalize(glm::dvec3(il.light.vector + il.viewer.vector));
  EXPECT_LT(glm::length(maxima[0].position - expected), 0.01);
}

TEST(Orientation, HalfReversedSphereIsMadeConsistentAndOutward) {
  const TriangleMesh sphere = test::make_icosphere(4, 1.0);
  const Surface s(reversed_where(sphere, [](const glm::vec3& c) { return c.x > 0.f; }));
  EXPECT_GT(s.orientation().faces_flipped, sphere.face_count() / 3);
  EXPECT_LT(s.orientation().faces_flipped, 2 * sphere.face_count() / 3);
  EXPECT_EQ(s.orientation().non_orientable_patches, 0u);
  expect_outward(s, glm::vec3(0.f));
  expect_sphere_maximum(s);
}

TEST(Orientation, InsideOutSphereIsTurnedOutward) {
  const TriangleMesh sphere = test::make_icosphere(4, 1.0);
  const Surface s(reversed_where(sphere, [](const glm::vec3&) { return true; }));
  EXPECT_EQ(s.orientation().patches_turned_outward, 1u);
  EXPECT_EQ(s.orientation().faces_flipped, sphere.face_count());
  expect_outward(s, glm::vec3(0.f));
  expect_sphere_maximum(s);
  // An outward sphere is left exactly as it is.
  const Surface untouched{TriangleMesh(sphere)};
  EXPECT_EQ(untouched.orientation().faces_flipped, 0u);
  EXPECT_EQ(untouched.mesh().triangles, sphere.triangles);
}

TEST(Orientation, CgalTetrahedronIsInsideOutAndTurnedAndSaysSo) {
  LoadedMesh loaded = load_mesh(test::model_path("cgal/tetrahedron.off"));
  const LoadReport load = loaded.report;
  const Surface s(std::move(loaded.mesh));
  EXPECT_EQ(s.orientation().patches_turned_outward, 1u);
  expect_outward(s, glm::vec3(0.25f));
  const MeshReport report = describe_mesh(s.mesh(), s.topology(), load, s.orientation());
  bool said = false;
  for (const std::string& w : report.warnings)
    said |= w.find("inside out") != std::string::npos;
  EXPECT_TRUE(said);
  // Lit from the front, the face towards the viewer holds a maximum now.
  const glm::vec3 out = glm::normalize(glm::vec3(1, 1, 1));
  MaximaFinder finder;
  MaximaOptions exact;
  exact.exact = true;
  EXPECT_FALSE(finder.find(s, {Light::directional(out), Viewer::orthographic(out)}, exact).empty());
}

TEST(Orientation, OpenConsistentMeshesAndRealModelsAreLeftAlone) {
  for (const char* name : {"cgal/bear.off", "cgal/mannequin-devil.off", "cgal/armadillo.off",
                           "cgal/open_cube.off", "glmark2/bunny.obj"}) {
    SCOPED_TRACE(name);
    const TriangleMesh mesh = load_mesh(test::model_path(name)).mesh;
    const Surface s{TriangleMesh(mesh)};
    EXPECT_EQ(s.orientation().faces_flipped, 0u);
    EXPECT_EQ(s.mesh().triangles, mesh.triangles);
  }
}

}  // namespace
}  // namespace glint
