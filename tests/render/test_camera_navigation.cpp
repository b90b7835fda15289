#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include "glint/render/camera_navigation.hpp"

namespace glint {
namespace {

glm::dvec3 vec(const double* v) {
  return {v[0], v[1], v[2]};
}

struct Camera {
  vtkNew<vtkCamera> camera;
  Camera() {
    camera->SetFocalPoint(1, 2, 3);
    camera->SetPosition(1, 2, 13);
    camera->SetViewUp(0, 1, 0);
    camera->ParallelProjectionOn();
    camera->SetParallelScale(2.0);
  }
  glm::dvec3 eye_direction() const {  // unit, from focal point to eye
    return glm::normalize(vec(camera->GetPosition()) - vec(camera->GetFocalPoint()));
  }
};

TEST(CameraNavigation, OrbitTurnsAboutTheFocalPointWithoutRoll) {
  Camera c;
  orbit_camera(c.camera, 90.0, 0.0, {0, 1, 0});
  // Azimuth +90° (a drag to the right) moves the eye from +Z to −X: the side that faced the
  // viewer turns to the right of the screen, the model turns with the cursor.
  EXPECT_NEAR(glm::length(c.eye_direction() - glm::dvec3(-1, 0, 0)), 0.0, 1e-9);
  EXPECT_NEAR(c.camera->GetDistance(), 10.0, 1e-9);
  EXPECT_NEAR(glm::length(vec(c.camera->GetFocalPoint()) - glm::dvec3(1, 2, 3)), 0.0, 1e-12);
  orbit_camera(c.camera, 0.0, 30.0, {0, 1, 0});
  EXPECT_NEAR(std::asin(c.eye_direction().y) * 180 / M_PI, 30.0, 1e-9);
  // No roll: the view up lies in the plane of world up and the view direction.
  const glm::dvec3 up = vec(c.camera->GetViewUp());
  EXPECT_NEAR(glm::dot(up, glm::cross(glm::dvec3(0, 1, 0), c.eye_direction())), 0.0, 1e-9);
  EXPECT_GT(up.y, 0.0);
}

TEST(CameraNavigation, OrbitStopsShortOfThePole) {
  Camera c;
  orbit_camera(c.camera, 0.0, 200.0, {0, 1, 0});
  EXPECT_NEAR(std::asin(c.eye_direction().y) * 180 / M_PI, 89.0, 1e-9);
  orbit_camera(c.camera, 0.0, -400.0, {0, 1, 0});
  EXPECT_NEAR(std::asin(c.eye_direction().y) * 180 / M_PI, -89.0, 1e-9);
}

TEST(CameraNavigation, PanMovesContentWithTheCursor) {
  // Orthographic, parallel scale 2: a 400-pixel-tall view shows 4 units, 0.01 per pixel.
  Camera c;
  pan_camera(c.camera, 100.0, -50.0, 400);
  // Content moves right by 1 unit and down by 0.5: the camera moves left and up.
  EXPECT_NEAR(glm::length(vec(c.camera->GetFocalPoint()) - glm::dvec3(0, 2.5, 3)), 0.0, 1e-9);
  EXPECT_NEAR(c.camera->GetDistance(), 10.0, 1e-9);
}

TEST(CameraNavigation, ProjectionSwitchKeepsTheSizeAtTheFocalPoint) {
  Camera c;
  set_perspective(c.camera, true);
  const double half_height =
      c.camera->GetDistance() * std::tan(0.5 * c.camera->GetViewAngle() * M_PI / 180);
  EXPECT_NEAR(half_height, 2.0, 1e-9);
  set_perspective(c.camera, false);
  EXPECT_NEAR(c.camera->GetParallelScale(), 2.0, 1e-9);
}

TEST(CameraNavigation, StateRoundTrips) {
  Camera c;
  orbit_camera(c.camera, 33.0, 12.0, {0, 1, 0});
  const CameraState s = camera_state(c.camera);
  vtkNew<vtkCamera> other;
  apply_camera_state(other, s);
  EXPECT_EQ(camera_state(other), s);
}

TEST(CameraNavigation, StandardViewsLookAlongTheAxes) {
  vtkNew<vtkRenderer> renderer;
  const BoundingBox box{{-1, -1, -1}, {1, 1, 1}};
  struct Case {
    StandardView view;
    glm::dvec3 eye;
  };
  for (const Case& k :
       {Case{StandardView::Front, {0, 0, 1}}, Case{StandardView::Back, {0, 0, -1}},
        Case{StandardView::Right, {1, 0, 0}}, Case{StandardView::Left, {-1, 0, 0}},
        Case{StandardView::Top, {0, 1, 0}}, Case{StandardView::Bottom, {0, -1, 0}}}) {
    look_from(renderer, k.view, box, {0, 1, 0});
    vtkCamera* camera = renderer->GetActiveCamera();
    const glm::dvec3 dir =
        glm::normalize(vec(camera->GetPosition()) - vec(camera->GetFocalPoint()));
    EXPECT_NEAR(glm::length(dir - k.eye), 0.0, 1e-9) << int(k.view);
  }
}

// Needs a render window for its size (no rendering): the display ray and the projection of
// world points are each other's inverse.
TEST(CameraNavigation, DisplayRayAndProjectionAgree) {
  vtkNew<vtkRenderWindow> window;
  window->SetSize(320, 200);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  for (const bool perspective : {false, true}) {
    look_from(renderer, StandardView::Front, {{-1, -1, -1}, {1, 1, 1}}, {0, 1, 0});
    orbit_camera(renderer->GetActiveCamera(), 20, 10, {0, 1, 0});
    set_perspective(renderer->GetActiveCamera(), perspective);
    const Ray ray = display_ray(renderer, 250.0, 40.0);
    for (const float t : {0.1f, 0.5f, 0.9f}) {
      const glm::vec3 d = world_to_display(renderer, ray.origin + t * ray.direction);
      EXPECT_NEAR(d.x, 250.0, 1e-2) << perspective;
      EXPECT_NEAR(d.y, 40.0, 1e-2) << perspective;
    }
    // The focal point projects to the viewport's centre.
    const double* f = renderer->GetActiveCamera()->GetFocalPoint();
    const glm::vec3 c = world_to_display(renderer, glm::vec3(f[0], f[1], f[2]));
    EXPECT_NEAR(c.x, 160.0, 1e-2);
    EXPECT_NEAR(c.y, 100.0, 1e-2);
  }
}

}  // namespace
}  // namespace glint
