#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "glint/highlights/highlight_solver.hpp"
#include "glint/io/mesh_io.hpp"
#include "glint/mesh/closest_point.hpp"

#include "models.hpp"
#include "shapes.hpp"

namespace glint {
namespace {

// Two unit spheres, one at the origin (component 0) and one at x = 4 (component 1).
TriangleMesh two_spheres() {
  TriangleMesh a = test::make_icosphere(4, 1.0);
  const TriangleMesh b = test::make_icosphere(4, 1.0);
  const Index offset = static_cast<Index>(a.positions.size());
  for (const glm::vec3& p : b.positions)
    a.positions.push_back(p + glm::vec3(4, 0, 0));
  for (const glm::uvec3& t : b.triangles)
    a.triangles.push_back(t + glm::uvec3(offset));
  return a;
}

struct Scene {
  Surface surface{two_spheres()};
  const CurvatureField& curvature = surface.curvature(CurvatureOptions{});
  HighlightSolver solver{surface, curvature};
  HighlightDocument document;
  Viewer viewer = Viewer::orthographic({0, 0, 1});

  Scene() { document.light = Light::directional(glm::normalize(glm::vec3(1, 1, 1))); }
  glm::vec3 expected_on(const glm::vec3& centre) const {
    return centre + glm::normalize(document.light.vector + viewer.vector);
  }
};

HighlightLayer layer_on_component(std::uint32_t component) {
  HighlightLayer layer;
  layer.region.kind = LayerRegion::Kind::Component;
  layer.region.component = component;
  return layer;
}

// The maximum on a unit sphere lies at centre + normalize(L + V); the level-4 icosphere's
// maxima are within 1 % of R of it (the foundation's sphere test), so 0.02 is the tolerance.
TEST(HighlightSolver, EachLayerFindsTheMaximumOnItsOwnComponent) {
  Scene scene;
  const std::uint32_t second =
      scene.surface.topology().face_component[scene.surface.mesh().face_count() - 1];
  const std::uint32_t first = scene.surface.topology().face_component[0];
  ASSERT_NE(first, second);
  scene.document.layers = {layer_on_component(first), layer_on_component(second)};
  const auto& solved = scene.solver.solve(scene.document, scene.viewer);
  ASSERT_EQ(solved.size(), 2u);
  ASSERT_TRUE(solved[0].found);
  ASSERT_TRUE(solved[1].found);
  EXPECT_LT(glm::length(solved[0].frame.center - scene.expected_on({0, 0, 0})), 0.02f);
  EXPECT_LT(glm::length(solved[1].frame.center - scene.expected_on({4, 0, 0})), 0.02f);
  EXPECT_TRUE(scene.solver.stats().searched);
}

TEST(HighlightSolver, OffsetsAloneDoNotSearchAgainAndMoveTheFrameBySizeUnits) {
  Scene scene;
  scene.document.layers = {layer_on_component(0)};
  const ProjectorFrame automatic = scene.solver.solve(scene.document, scene.viewer)[0].frame;
  scene.document.layers[0].offsets.translate_u = 0.5f;
  scene.document.layers[0].offsets.scale_v = 2.f;
  const SolvedLayer moved = scene.solver.solve(scene.document, scene.viewer)[0];
  EXPECT_FALSE(scene.solver.stats().searched);
  EXPECT_EQ(scene.solver.stats().search_ms, 0.0);
  const glm::vec3 shift = moved.frame.center - automatic.center;
  EXPECT_NEAR(glm::dot(shift, automatic.right), 0.5f * automatic.size.x, 1e-5f);
  EXPECT_NEAR(glm::dot(shift, automatic.up), 0.f, 1e-5f);
  EXPECT_NEAR(moved.frame.size.y, 2.f * automatic.size.y, 1e-5f);
  // The automatic frame is untouched by offsets.
  EXPECT_EQ(moved.automatic.center, automatic.center);
}

TEST(HighlightSolver, ANewLightSearchesAgainAndTheMaximumFollows) {
  Scene scene;
  scene.document.layers = {layer_on_component(0)};
  scene.solver.solve(scene.document, scene.viewer);
  scene.document.light = Light::directional(glm::normalize(glm::vec3(-1, 0.2f, 1)));
  const SolvedLayer s = scene.solver.solve(scene.document, scene.viewer)[0];
  EXPECT_TRUE(scene.solver.stats().searched);
  EXPECT_LT(glm::length(s.frame.center - scene.expected_on({0, 0, 0})), 0.02f);
}

SurfacePoint anchor_at(const IntensityMaximum& m) {
  return {m.face, float(m.alpha), float(m.beta)};
}

TEST(HighlightSolver, AnchoredLayerKeepsFollowingTheMaximumItWasOn) {
  // Over the whole model both spheres hold a maximum. A layer anchored where it sat on one
  // sphere (its region was that component) and widened to the whole model stays there, on
  // either sphere, and keeps following it as the light moves, instead of jumping to the other.
  for (const std::uint32_t start : {0u, 1u}) {
    Scene scene;
    scene.document.layers = {layer_on_component(start)};
    const SolvedLayer first = scene.solver.solve(scene.document, scene.viewer)[0];
    const bool on_second = first.frame.center.x > 2.f;
    scene.document.layers[0].region = {};
    scene.document.layers[0].anchor = anchor_at(first.maximum);
    for (int step = 0; step <= 5; ++step) {
      const float a = 0.05f * static_cast<float>(step);
      scene.document.light = Light::directional(glm::normalize(glm::vec3(1 - a, 1, 1 + a)));
      const SolvedLayer s = scene.solver.solve(scene.document, scene.viewer)[0];
      ASSERT_TRUE(s.found);
      EXPECT_EQ(s.frame.center.x > 2.f, on_second) << "start " << start << " step " << step;
      const glm::vec3 centre = on_second ? glm::vec3(4, 0, 0) : glm::vec3(0);
      EXPECT_LT(glm::length(s.frame.center - scene.expected_on(centre)), 0.02f);
    }
  }
}

TEST(HighlightSolver, TheChoiceDependsOnTheDocumentLightAndViewerOnly) {
  // Whatever was solved before (another region, other lights, other viewers), the same
  // document, light and viewer give the same maximum as a fresh solver.
  Scene fresh;
  fresh.document.layers = {HighlightLayer{}};
  const SolvedLayer expected = fresh.solver.solve(fresh.document, fresh.viewer)[0];
  ASSERT_TRUE(expected.found);
  for (const std::uint32_t start : {0u, 1u}) {
    Scene scene;
    scene.document.layers = {layer_on_component(start)};
    scene.solver.solve(scene.document, scene.viewer);
    scene.document.layers[0].region = {};
    scene.solver.solve(scene.document, Viewer::orthographic({0.3f, 0.1f, 1.f}));
    const Light light = scene.document.light;
    scene.document.light = Light::directional({-1.f, 0.5f, 1.f});
    scene.solver.solve(scene.document, scene.viewer);
    scene.document.light = light;
    const SolvedLayer again = scene.solver.solve(scene.document, scene.viewer)[0];
    ASSERT_TRUE(again.found);
    EXPECT_EQ(again.maximum.face, expected.maximum.face) << "start " << start;
    EXPECT_EQ(again.frame.center, expected.frame.center) << "start " << start;
  }
}

// Two whole-model layers without anchors take the two spheres' maxima, one each (the first in
// document order the broader, i.e. either: both spheres are alike, so the lower face decides),
// instead of stacking two stars on one; a third has no free maximum left and shares one. An
// anchored layer keeps its maximum and the unanchored one moves off it.
TEST(HighlightSolver, LayersWithoutAnchorsShowDifferentMaxima) {
  Scene scene;
  scene.document.layers = {HighlightLayer{}, HighlightLayer{}};
  const auto solved = scene.solver.solve(scene.document, scene.viewer);
  ASSERT_TRUE(solved[0].found && solved[1].found);
  EXPECT_NE(solved[0].frame.center.x > 2.f, solved[1].frame.center.x > 2.f);
  for (const SolvedLayer& s : solved) {
    const glm::vec3 centre = s.frame.center.x > 2.f ? glm::vec3(4, 0, 0) : glm::vec3(0);
    EXPECT_LT(glm::length(s.frame.center - scene.expected_on(centre)), 0.02f);
  }
  // A fresh solver with a third layer: the first two in the same places (the choice is a
  // function of the document).
  Scene other;
  other.document.layers = {HighlightLayer{}, HighlightLayer{}, HighlightLayer{}};
  const auto three = other.solver.solve(other.document, other.viewer);
  EXPECT_EQ(three[0].maximum.face, solved[0].maximum.face);
  EXPECT_EQ(three[1].maximum.face, solved[1].maximum.face);
  EXPECT_TRUE(three[2].found);  // nothing free: it shares the broadest one
  EXPECT_EQ(three[2].maximum.face, solved[0].maximum.face);

  // The second layer anchored on the first layer's maximum: the anchored one chooses first and
  // keeps it, the first layer takes the other sphere.
  scene.document.layers[1].anchor = anchor_at(solved[0].maximum);
  const auto anchored = scene.solver.solve(scene.document, scene.viewer);
  EXPECT_EQ(anchored[1].maximum.face, solved[0].maximum.face);
  EXPECT_EQ(anchored[0].maximum.face, solved[1].maximum.face);
}

// Layers searching the same region under the same light share one search: the faces
// searched are those of the distinct regions, and each layer's maximum is the one it finds
// alone.
TEST(HighlightSolver, LayersWithTheSameRegionShareOneSearch) {
  auto faces_searched = [](const std::vector<HighlightLayer>& layers) {
    Scene alone;
    alone.document.layers = layers;
    alone.solver.solve(alone.document, alone.viewer);
    return alone.solver.stats().faces;
  };
  const std::size_t whole = faces_searched({HighlightLayer{}});
  const std::size_t first = faces_searched({layer_on_component(0)});
  ASSERT_GT(whole, first);
  Scene scene;
  scene.document.layers = {HighlightLayer{}, layer_on_component(0), HighlightLayer{},
                           layer_on_component(0)};
  const auto solved = scene.solver.solve(scene.document, scene.viewer);
  EXPECT_EQ(scene.solver.stats().faces, whole + first);
  ASSERT_TRUE(solved[1].found && solved[3].found);
  EXPECT_LT(glm::length(solved[1].frame.center - scene.expected_on({0, 0, 0})), 0.02f);
  EXPECT_EQ(solved[3].maximum.face, solved[1].maximum.face);  // nothing else on that sphere
  // The two whole-model layers still take the two spheres, one each.
  ASSERT_TRUE(solved[0].found && solved[2].found);
  EXPECT_NE(solved[0].frame.center.x > 2.f, solved[2].frame.center.x > 2.f);
}

// On the cow (a real model with many maxima), the default document's layers never put their
// stars on one another, from several views.
TEST(HighlightSolver, TwoLayersOnTheCowDoNotOverlap) {
  const LoadedMesh cow = load_mesh(test::model_path("cgal/cow.off"));
  const Surface surface(TriangleMesh(cow.mesh));
  HighlightSolver solver(surface, surface.curvature(CurvatureOptions{}));
  HighlightDocument document;
  document.layers = {HighlightLayer{}, HighlightLayer{}};
  for (const glm::vec3 view : {glm::vec3(0, 0, 1), glm::vec3(1, 1, 1), glm::vec3(-1, 0.5f, 0.3f)}) {
    const auto& solved = solver.solve(document, Viewer::orthographic(glm::normalize(view)));
    ASSERT_TRUE(solved[0].found && solved[1].found);
    const ProjectorFrame& a = solved[0].frame;
    const ProjectorFrame& b = solved[1].frame;
    const glm::vec3 d = b.center - a.center;
    const bool inside = std::abs(glm::dot(d, a.right)) <= 0.5f * a.size.x
                        && std::abs(glm::dot(d, a.up)) <= 0.5f * a.size.y;
    EXPECT_FALSE(inside) << "view " << view.x << "," << view.y << "," << view.z;
  }
}

TEST(HighlightSolver, AnAnchorOffTheMeshIsIgnored) {
  Scene scene;
  scene.document.layers = {HighlightLayer{}};
  const SolvedLayer plain = scene.solver.solve(scene.document, scene.viewer)[0];
  scene.document.layers[0].anchor = SurfacePoint{std::uint32_t(1) << 30, 0.2f, 0.2f};
  const SolvedLayer anchored = scene.solver.solve(scene.document, scene.viewer)[0];
  EXPECT_EQ(anchored.maximum.face, plain.maximum.face);
}

TEST(HighlightSolver, PaintedFacesAwayFromTheHighlightFindNothing) {
  // Faces on the far side of sphere 0 (z < -0.5) cannot hold the maximum of a light and viewer
  // in front: the layer reports no maximum rather than a wrong one.
  Scene scene;
  HighlightLayer layer;
  layer.region.kind = LayerRegion::Kind::Faces;
  const TriangleMesh& mesh = scene.surface.mesh();
  for (Index f = 0; f < mesh.face_count(); ++f)
    if (mesh.positions[mesh.triangles[f].x].z < -0.5f
        && mesh.positions[mesh.triangles[f].x].x < 2.f)
      layer.region.faces.push_back(f);
  scene.document.layers = {layer};
  EXPECT_FALSE(scene.solver.solve(scene.document, scene.viewer)[0].found);
}

TEST(HighlightSolver, HalfwayVectorLayersNeedNoSearch) {
  Scene scene;
  HighlightLayer layer;
  layer.method = HighlightMethod::HalfwayVector;
  scene.document.layers = {layer};
  EXPECT_FALSE(scene.solver.solve(scene.document, scene.viewer)[0].found);
  EXPECT_EQ(scene.solver.stats().faces, 0u);
}

// A layer pinned to the surface stays on its point whatever the light does, with the frame of the
// curvature there; between two pin keys it takes the surface point nearest the blend.
TEST(HighlightSolver, APinnedLayerStaysOnItsSurfacePoint) {
  const Surface surface{test::make_icosphere(4, 2.0)};
  const CurvatureField curvature = surface.curvature(CurvatureOptions{});
  HighlightSolver solver(surface, curvature);
  HighlightDocument d;
  HighlightLayer l;
  l.id = 1;
  l.anchor_mode = AnchorMode::Surface;
  const TriangleMesh& m = surface.mesh();
  const Index face = 100;
  l.anchor = SurfacePoint{face, 0.3f, 0.3f};
  const glm::uvec3 t = m.triangles[face];
  const glm::dvec3 p0 = m.positions[t.x], p1 = m.positions[t.y], p2 = m.positions[t.z];
  const glm::dvec3 pinned = p0 + 0.3 * (p1 - p0) + 0.3 * (p2 - p0);
  d.layers = {l};
  const Viewer viewer = Viewer::orthographic({0, 0, 1});
  for (const glm::vec3 light : {glm::vec3(0, 0, 1), glm::vec3(1, 1, 0.2f), glm::vec3(-1, 0, -1)}) {
    d.light = Light::directional(light);
    const SolvedLayer& s = solver.solve(d, viewer)[0];
    ASSERT_TRUE(s.found);
    EXPECT_EQ(s.maximum.face, face);
    EXPECT_LT(glm::length(glm::dvec3(s.frame.center) - pinned), 1e-6);
    // Looking along the inward normal there (a sphere's normal is radial, to the mesh's accuracy).
    EXPECT_GT(glm::dot(glm::dvec3(-s.frame.look), glm::normalize(pinned)), 0.999);
  }
  // Halfway to a point a quarter turn round: the surface point nearest the chord's midpoint,
  // which on a sphere lies on the radius through it (to the level-4 mesh's 1 % accuracy).
  const glm::dvec3 n = glm::normalize(pinned);
  const glm::dvec3 side = glm::normalize(
      glm::cross(n, std::abs(n.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(1, 0, 0)));
  const SurfacePoint far = closest_surface_point(m, 2.0 * side);
  const glm::uvec3 tf = m.triangles[far.face];
  const glm::dvec3 f0 = m.positions[tf.x], f1 = m.positions[tf.y], f2 = m.positions[tf.z];
  const glm::dvec3 q = f0 + double(far.alpha) * (f1 - f0) + double(far.beta) * (f2 - f0);
  EXPECT_LT(glm::length(q - 2.0 * side), 0.02 * 2.0);
  d.layers[0].pin_segment = PinSegment{far, 0.5f};
  const SolvedLayer& half = solver.solve(d, viewer)[0];
  ASSERT_TRUE(half.found);
  const glm::dvec3 expected = 2.0 * glm::normalize(0.5 * (pinned + q));
  EXPECT_LT(glm::length(glm::dvec3(half.frame.center) - expected), 0.02 * 2.0);
  // No anchor: nothing to show.
  d.layers[0].anchor.reset();
  d.layers[0].pin_segment.reset();
  EXPECT_FALSE(solver.solve(d, viewer)[0].found);
}

TEST(ClosestPoint, MatchesTheTrianglesRegions) {
  const glm::dvec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  const glm::dvec2 above = closest_on_triangle({0.2, 0.3, 5}, a, b, c);  // over the face
  EXPECT_NEAR(above.x, 0.2, 1e-12);
  EXPECT_NEAR(above.y, 0.3, 1e-12);
  EXPECT_EQ(closest_on_triangle({-1, -1, 0}, a, b, c), glm::dvec2(0, 0));     // corner a
  EXPECT_EQ(closest_on_triangle({3, -1, 0}, a, b, c), glm::dvec2(1, 0));      // corner b
  EXPECT_EQ(closest_on_triangle({0.5, -2, 1}, a, b, c), glm::dvec2(0.5, 0));  // edge ab
  const glm::dvec2 hyp = closest_on_triangle({1, 1, 0}, a, b, c);             // edge bc
  EXPECT_NEAR(hyp.x, 0.5, 1e-12);
  EXPECT_NEAR(hyp.y, 0.5, 1e-12);
}

}  // namespace
}  // namespace glint
