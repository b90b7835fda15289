// Silhouette lines are as wide as their setting: the half of a line that falls inside the
// model's outline must not sink behind the surface next to it, and the width must not depend on
// where the camera sits along its axis (which moves the near and far planes).

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <vtkCamera.h>

#include "glint/io/mesh_io.hpp"

#include "models.hpp"
#include "scene_fixture.hpp"
#include "shapes.hpp"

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

namespace glint::test {
namespace {

// Where silhouette segments meet at an angle, a line keeps its width: GL wide lines are
// rectangles whose outer corners part at a join, leaving a notch at 1080p and a background speck
// at 4000×3000. On a sphere drawn with 20-pixel lines (silhouette segments turning by about 3°:
// slivers about a pixel wide), the outline measured along every ray from the centre (0.1° apart)
// is never crossed by a gap and never much thicker than its width (round joins, not blobs).
TEST(SilhouetteJoins, TheOutlineKeepsItsWidthRoundTheWholeSilhouette) {
  constexpr int kBig = 1200;
  const float width = 20.f;
  const Surface surface(make_icosphere(4, 1.0));
  RenderedScene r(surface, surface.curvature({}), kBig, kBig, CameraSetup::orthographic({0, 0, 1}));
  r.scene.set_light(Light::directional({0.f, 0.f, 1.f}));
  SilhouetteStyle style;
  style.color = {1.f, 0.f, 0.f};
  style.width = width;
  r.scene.set_silhouettes(style);
  const Image image = r.render();
  auto red = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= kBig || y >= kBig) return false;
    const std::uint8_t* p = image.pixel(x, y);
    return p[0] > 200 && p[1] < 50 && p[2] < 50;
  };
  const RasterCamera cam = r.raster();
  const double radius = cam.to_window({1, 0, 0}).x - cam.to_window({0, 0, 0}).x;
  ASSERT_GT(radius, 300.0);
  double thinnest = 1e9, thickest = 0;
  for (int step = 0; step < 3600; ++step) {
    const double a = step * std::numbers::pi / 1800.0;
    const double dx = std::cos(a), dy = std::sin(a);
    // From outside inwards: the first red pixel, then the run of red along the ray.
    double t = radius + 3 * width;
    auto at = [&](double d) {
      return red(int(std::floor(0.5 * kBig + d * dx)), int(std::floor(0.5 * kBig - d * dy)));
    };
    while (t > radius - 3 * width && !at(t))
      t -= 0.25;
    double run = 0;
    while (t - run > 0 && at(t - run))
      run += 0.25;
    thinnest = std::min(thinnest, run);
    thickest = std::max(thickest, run);
  }
  // Without round joins a ray through a join's sliver crosses almost no line (0.5 px measured);
  // with them the thinnest crossing is the line less what the surface hides of its inner half
  // where the facets next to the silhouette are not steep (about 0.7 w here).
  EXPECT_GT(thinnest, 0.6 * width);
  EXPECT_LT(thickest, 1.6 * width);
}

}  // namespace
}  // namespace glint::test
