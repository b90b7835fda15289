// Zooming and orbiting never slice the model: the near and far planes follow the camera at every
// frame. Zooming in and out again gives back the picture framed at the start, in any units.

#include <gtest/gtest.h>
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include "glint/io/mesh_io.hpp"
#include "glint/render/camera_navigation.hpp"

#include "image_compare.hpp"
#include "models.hpp"
#include "scene_fixture.hpp"

namespace glint::test {
namespace {

constexpr int kSize = 200;

// Every corner of the model's box lies between the near and far planes.
void expect_box_inside_clipping_range(vtkCamera* camera, const BoundingBox& box) {
  double range[2];
  camera->GetClippingRange(range);
  double p[3], dop[3];
  camera->GetPosition(p);
  camera->GetDirectionOfProjection(dop);
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 c((corner & 1 ? box.max : box.min).x, (corner & 2 ? box.max : box.min).y,
                       (corner & 4 ? box.max : box.min).z);
    const double depth = (c.x - p[0]) * dop[0] + (c.y - p[1]) * dop[1] + (c.z - p[2]) * dop[2];
    if (depth <= 0) continue;  // behind the eye: the camera is inside the box
    EXPECT_LE(range[0], depth * (1 + 1e-6)) << "corner " << corner;
    EXPECT_GE(range[1], depth * (1 - 1e-6)) << "corner " << corner;
  }
}

class CameraClipping : public ::testing::TestWithParam<double> {};

TEST_P(CameraClipping, ZoomInOrbitAndBackKeepsTheWholeModel) {
  TriangleMesh mesh = load_mesh(model_path("cgal/bear.off")).mesh;
  for (glm::vec3& p : mesh.positions)
    p *= float(GetParam());
  const Surface s(std::move(mesh));
  const BoundingBox box = bounding_box(s.mesh());
  CameraSetup setup;
  setup.perspective = true;
  setup.vector = glm::vec3(0.f, 0.f, 3.f * float(GetParam()));
  RenderedScene r(s, s.curvature({}), kSize, kSize, setup);
  r.scene.set_light(Light::directional({0.4f, 0.6f, 1.f}));
  frame_all(r.scene.renderer(), box);
  const Image framed = r.render();
  vtkCamera* camera = r.scene.camera();
  // Three wheel notches in (Studio zooms by 1.1 a notch), a turn, and back.
  for (int notch = 0; notch < 3; ++notch) {
    zoom_camera(camera, 1.1);
    r.render();
    expect_box_inside_clipping_range(camera, box);
  }
  orbit_camera(camera, 40.0, 25.0, {0.f, 1.f, 0.f});
  r.render();
  expect_box_inside_clipping_range(camera, box);
  orbit_camera(camera, -40.0, -25.0, {0.f, 1.f, 0.f});
  for (int notch = 0; notch < 3; ++notch)
    zoom_camera(camera, 1.0 / 1.1);
  const Image back = r.render();
  expect_box_inside_clipping_range(camera, box);
  const ImageDifference d = compare_images(back, framed, 16);
  EXPECT_LE(d.failing_fraction, 0.002) << d.failing_pixels << " pixels differ";
}

INSTANTIATE_TEST_SUITE_P(Units, CameraClipping, ::testing::Values(1.0, 100.0, 0.01));

}  // namespace
}  // namespace glint::test
