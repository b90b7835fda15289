// Silhouette lines drawn from simplified chains (runs of edges within a quarter pixel as one
// segment) look as the lines drawn edge by edge: on real models, in orthographic and close
// perspective views, small and large on screen. A zoom changes what a pixel is, so it draws
// other segments without extracting the edges again; a pan keeps them.

#include <iostream>
#include <string>

#include <gtest/gtest.h>
#include <vtkCamera.h>

#include "glint/io/mesh_io.hpp"

#include "image_compare.hpp"
#include "models.hpp"
#include "scene_fixture.hpp"

namespace glint::test {
namespace {

struct Case {
  const char* model;
  int width, height;
};

class SimplifiedSilhouettes : public ::testing::TestWithParam<Case> {};

// A line's edge moves by at most the tolerance, so a pixel changes only where a line's border
// passes within a quarter pixel of its centre: at most half of the border pixels, which are
// about twice the outline's length for lines two pixels wide, that is about the line pixels.
TEST_P(SimplifiedSilhouettes, LookAsEveryEdgeDrawn) {
  const Case c = GetParam();
  const Surface s(load_mesh(model_path(c.model)).mesh);
  const BoundingBox box = bounding_box(s.mesh());
  CameraSetup close;
  close.perspective = true;
  close.vector = 0.5f * (box.min + box.max)
                 + 1.2f * box.diagonal() * glm::normalize(glm::vec3(-0.6f, 0.4f, 1.1f));
  for (const CameraSetup& camera : {CameraSetup::orthographic({0.2f, 0.3f, 1.f}), close}) {
    SCOPED_TRACE(camera.perspective ? "perspective" : "orthographic");
    RenderedScene r(s, s.curvature({}), c.width, c.height, camera);
    r.scene.set_light(Light::directional({0.5f, 0.7f, 1.f}));
    SilhouetteStyle style;
    style.color = {1.f, 0.f, 0.f};
    style.simplify_px = 0.f;
    r.scene.set_silhouettes(style);
    const Image exact = r.render();
    const std::size_t edges = r.scene.silhouette_segment_count();
    ASSERT_EQ(edges, r.scene.silhouette_edge_count());
    std::size_t line_pixels = 0;
    for (int y = 0; y < exact.height; ++y)
      for (int x = 0; x < exact.width; ++x) {
        const std::uint8_t* p = exact.pixel(x, y);
        line_pixels += p[0] > 200 && p[1] < 50 && p[2] < 50;
      }
    style.simplify_px = 0.25f;
    r.scene.set_silhouettes(style);
    const Image simplified = r.render();
    const std::size_t segments = r.scene.silhouette_segment_count();
    EXPECT_EQ(r.scene.silhouette_edge_count(), edges);
    const std::size_t different = compare_images(simplified, exact, 16).failing_pixels;
    std::cout << "[ simplify ] " << c.model << " " << c.width << "×" << c.height
              << (camera.perspective ? " perspective: " : " orthographic: ") << edges << " edges → "
              << segments << " segments, " << different << " of " << line_pixels
              << " line pixels differ\n";
    EXPECT_LE(double(different), 0.25 * double(line_pixels));
    EXPECT_LT(segments, edges);
  }
}

INSTANTIATE_TEST_SUITE_P(RealModels, SimplifiedSilhouettes,
                         ::testing::Values(Case{"cgal/bear.off", 240, 240},
                                           Case{"cgal/bear.off", 1600, 1200},
                                           Case{"cgal/armadillo.off", 640, 480},
                                           Case{"cgal/cow.off", 480, 640}),
                         [](const ::testing::TestParamInfo<Case>& param) {
                           std::string name = param.param.model;
                           name = name.substr(name.find('/') + 1);
                           name = name.substr(0, name.find('.'));
                           return name + "_" + std::to_string(param.param.width) + "x"
                                  + std::to_string(param.param.height);
                         });

// Zooming in draws more segments (a pixel is smaller) from the same edges; panning moves the
// picture and keeps the segments.
TEST(SimplifiedSilhouettes, ZoomRedrawsThePanKeeps) {
  const Surface s(load_mesh(model_path("cgal/armadillo.off")).mesh);
  RenderedScene r(s, s.curvature({}), 400, 400, CameraSetup::orthographic({0.2f, 0.3f, 1.f}));
  r.render();
  const std::size_t edges = r.scene.silhouette_edge_count();
  const std::size_t far = r.scene.silhouette_segment_count();
  vtkCamera* camera = r.scene.camera();
  camera->SetParallelScale(camera->GetParallelScale() / 8.0);
  r.render();
  EXPECT_EQ(r.scene.silhouette_edge_count(), edges);
  const std::size_t near = r.scene.silhouette_segment_count();
  EXPECT_GT(near, far);
  double p[3], f[3];
  camera->GetPosition(p);
  camera->GetFocalPoint(f);
  const double shift = 0.1 * camera->GetParallelScale();
  camera->SetPosition(p[0] + shift, p[1], p[2]);
  camera->SetFocalPoint(f[0] + shift, f[1], f[2]);
  r.render();
  EXPECT_EQ(r.scene.silhouette_segment_count(), near);
}

}  // namespace
}  // namespace glint::test
