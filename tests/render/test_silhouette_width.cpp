// Silhouette lines are as wide as their setting: the half of a line that falls inside the
// model's outline must not sink behind the surface next to it, and the width must not depend on
// where the camera sits along its axis (which moves the near and far planes).

#include <gtest/gtest.h>
#include <vtkCamera.h>

#include "glint/geometry/mesh_io.hpp"

#include "models.hpp"
#include "scene_fixture.hpp"

namespace glint::test {
namespace {

constexpr int kSize = 400;

// Pixels of the outline colour (pure red here: the toon bands never are).
std::size_t outline_pixels(const Image& image) {
  std::size_t n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      n += p[0] > 200 && p[1] < 50 && p[2] < 50;
    }
  return n;
}

struct Bear {
  Surface surface{load_mesh(model_path("cgal/bear.off")).mesh};
  RenderedScene r{surface, surface.curvature({}), kSize, kSize,
                  CameraSetup::orthographic({0.2f, 0.3f, 1.f})};
  Bear() { r.scene.set_light(Light::directional({0.4f, 0.6f, 1.f})); }
  std::size_t outline_at(float width) {
    SilhouetteStyle style;
    style.color = {1.f, 0.f, 0.f};
    style.width = width;
    r.scene.set_silhouettes(style);
    return outline_pixels(r.render());
  }
};

TEST(SilhouetteWidth, OutlinePixelsGrowWithTheWidthSetting) {
  Bear bear;
  const double one = double(bear.outline_at(1.f));
  const double two = double(bear.outline_at(2.f));
  const double four = double(bear.outline_at(4.f));
  ASSERT_GT(one, 500.0);
  // A line of width w covers about w pixels across; where lines cross or end the count is a
  // little less than proportional.
  EXPECT_GT(two / one, 1.7) << one << " → " << two;
  EXPECT_GT(four / one, 3.2) << one << " → " << four;
}

TEST(SilhouetteWidth, TheSameAfterMovingTheCameraAlongItsAxis) {
  Bear bear;
  const std::size_t near = bear.outline_at(2.f);
  vtkCamera* camera = bear.r.scene.camera();
  double p[3], f[3];
  camera->GetPosition(p);
  camera->GetFocalPoint(f);
  // Ten times farther back, the same parallel scale: the same picture, other clipping planes.
  camera->SetPosition(f[0] + 10 * (p[0] - f[0]), f[1] + 10 * (p[1] - f[1]),
                      f[2] + 10 * (p[2] - f[2]));
  const std::size_t far = bear.outline_at(2.f);
  EXPECT_NEAR(double(far), double(near), 0.03 * double(near));
}

}  // namespace
}  // namespace glint::test
