// Silhouettes found ahead of the render on a worker (ToonRenderer::prefetch_silhouettes, which
// Studio calls before its highlight search) draw exactly what the render would have found
// itself: after an orbit, when the camera moves again between the prefetch and the render, and
// when the style changes meanwhile.

#include <gtest/gtest.h>
#include <vtkCamera.h>

#include "glint/io/mesh_io.hpp"

#include "image_compare.hpp"
#include "models.hpp"
#include "scene_fixture.hpp"

namespace glint::test {
namespace {

CameraSetup close_perspective(const Surface& s) {
  const BoundingBox box = bounding_box(s.mesh());
  CameraSetup close;
  close.perspective = true;
  close.vector = 0.5f * (box.min + box.max)
                 + 1.4f * box.diagonal() * glm::normalize(glm::vec3(-0.6f, 0.4f, 1.1f));
  return close;
}

struct Pair {
  Pair(const Surface& s, const CameraSetup& camera)
      : ahead(s, s.curvature({}), 320, 240, camera), plain(s, s.curvature({}), 320, 240, camera) {
    for (RenderedScene* r : {&ahead, &plain}) {
      r->scene.set_light(Light::directional({0.5f, 0.7f, 1.f}));
      r->render();
    }
  }
  void orbit(double degrees) {
    ahead.scene.camera()->Azimuth(degrees);
    plain.scene.camera()->Azimuth(degrees);
  }
  // Both frames drawn; the number of pixels that differ.
  std::size_t differing() {
    const Image a = ahead.render(), b = plain.render();
    EXPECT_EQ(ahead.scene.silhouette_edge_count(), plain.scene.silhouette_edge_count());
    EXPECT_EQ(ahead.scene.silhouette_segment_count(), plain.scene.silhouette_segment_count());
    return compare_images(a, b, 0).failing_pixels;
  }
  RenderedScene ahead, plain;
};

TEST(PrefetchedSilhouettes, DrawWhatTheRenderWouldFind) {
  const Surface s(load_mesh(model_path("cgal/cow.off")).mesh);
  Pair p(s, close_perspective(s));
  // Nothing moved: nothing to find.
  EXPECT_FALSE(p.ahead.scene.prefetch_silhouettes());
  p.orbit(12.0);
  EXPECT_TRUE(p.ahead.scene.prefetch_silhouettes());
  EXPECT_FALSE(p.ahead.scene.prefetch_silhouettes());  // one at a time
  EXPECT_EQ(p.differing(), 0u);
  EXPECT_GT(p.plain.scene.silhouette_segment_count(), 0u);
  // Both found this frame's silhouettes, one on the worker; the plain render waited for none.
  EXPECT_GT(p.ahead.scene.silhouette_timing().find_ms, 0.0);
  EXPECT_GT(p.plain.scene.silhouette_timing().find_ms, 0.0);
  EXPECT_EQ(p.plain.scene.silhouette_timing().wait_ms, 0.0);
}

TEST(PrefetchedSilhouettes, CameraMovedBeforeTheRender) {
  const Surface s(load_mesh(model_path("cgal/cow.off")).mesh);
  Pair p(s, close_perspective(s));
  p.orbit(12.0);
  ASSERT_TRUE(p.ahead.scene.prefetch_silhouettes());
  p.orbit(25.0);  // the prefetched edges are another viewer's
  EXPECT_EQ(p.differing(), 0u);
  // A zoom keeps the viewer of an orthographic camera but not the size of a pixel.
  Pair q(s, CameraSetup::orthographic({0.2f, 0.3f, 1.f}));
  q.orbit(10.0);
  ASSERT_TRUE(q.ahead.scene.prefetch_silhouettes());
  for (RenderedScene* r : {&q.ahead, &q.plain})
    r->scene.camera()->SetParallelScale(r->scene.camera()->GetParallelScale() / 3.0);
  EXPECT_EQ(q.differing(), 0u);
}

TEST(PrefetchedSilhouettes, StyleChangedBeforeTheRender) {
  const Surface s(load_mesh(model_path("cgal/cow.off")).mesh);
  Pair p(s, close_perspective(s));
  p.orbit(-15.0);
  ASSERT_TRUE(p.ahead.scene.prefetch_silhouettes());
  SilhouetteStyle every_edge;
  every_edge.simplify_px = 0.f;
  every_edge.color = {1.f, 0.f, 0.f};
  p.ahead.scene.set_silhouettes(every_edge);
  p.plain.scene.set_silhouettes(every_edge);
  EXPECT_EQ(p.differing(), 0u);
  EXPECT_EQ(p.ahead.scene.silhouette_segment_count(), p.ahead.scene.silhouette_edge_count());
}

}  // namespace
}  // namespace glint::test
