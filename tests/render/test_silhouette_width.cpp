// Silhouette lines are as wide as their setting: the half of a line that falls inside the
// model's outline must not sink behind the surface next to it, and the width must not depend on
// where the camera sits along its axis (which moves the near and far planes).

#include <cmath>
#include <iostream>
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
// is its width across everywhere: no gap, no blob, no thinning on the diagonals.
TEST(SilhouetteJoins, TheOutlineKeepsItsWidthRoundTheWholeSilhouette) {
  // Square, and a wide frame whose pixels are not square in normalised device coordinates.
  for (const auto& [w, h] : {std::pair{1200, 1200}, std::pair{1600, 900}}) {
    SCOPED_TRACE(std::to_string(w) + "×" + std::to_string(h));
    const float width = 20.f;
    const Surface surface(make_icosphere(4, 1.0));
    RenderedScene r(surface, surface.curvature({}), w, h, CameraSetup::orthographic({0, 0, 1}));
    r.scene.set_light(Light::directional({0.f, 0.f, 1.f}));
    SilhouetteStyle style;
    style.color = {1.f, 0.f, 0.f};
    style.width = width;
    r.scene.set_silhouettes(style);
    const Image image = r.render();
    auto red = [&](int x, int y) {
      if (x < 0 || y < 0 || x >= w || y >= h) return false;
      const std::uint8_t* p = image.pixel(x, y);
      return p[0] > 200 && p[1] < 50 && p[2] < 50;
    };
    const RasterCamera cam = r.raster();
    const glm::dvec2 centre = cam.to_window({0, 0, 0});
    const double radius = cam.to_window({1, 0, 0}).x - centre.x;
    ASSERT_GT(radius, 250.0);
    double thinnest = 1e9, thickest = 0, least_outside = 1e9, most_outside = 0;
    for (int step = 0; step < 3600; ++step) {
      const double a = step * std::numbers::pi / 1800.0;
      const double dx = std::cos(a), dy = std::sin(a);
      // From outside inwards: the first red pixel, then the run of red along the ray.
      double t = radius + 3 * width;
      auto at = [&](double d) {
        return red(int(std::floor(centre.x + d * dx)), int(std::floor(centre.y - d * dy)));
      };
      while (t > radius - 3 * width && !at(t))
        t -= 0.25;
      least_outside = std::min(least_outside, t - radius);
      most_outside = std::max(most_outside, t - radius);
      double run = 0;
      while (t - run > 0 && at(t - run))
        run += 0.25;
      thinnest = std::min(thinnest, run);
      thickest = std::max(thickest, run);
    }
    // Without round joins a ray through a join's sliver crosses almost no line (0.5 px
    // measured). The inner half stays in front of the surface it lies on (which hid 0.3 w of it
    // while the surface stepped back by w/2 + 1 depth slopes instead of w + 1): the line is its
    // width across, to the pixel grid (0.94–1.05 w measured).
    EXPECT_GT(thinnest, 0.9 * width);
    EXPECT_LT(thickest, 1.15 * width);
    // Outside the rim the line is half its width in every direction: a rectangle across its
    // segment, not GL's aliased wide line, which spans the width along x or y and is thinner
    // by cos 45° on the diagonals. The rim's vertices project up to a pixel inside the sphere's
    // radius (they leave the view plane by up to half an edge's angle).
    EXPECT_GT(least_outside, 0.5 * width - 1.5) << "diagonal lines thinner";
    EXPECT_LT(most_outside, 0.5 * width + 1.0);
    std::cout << "[ outline  ] " << w << "×" << h << ": " << thinnest << " to " << thickest
              << " px across, " << least_outside << " to " << most_outside
              << " px beyond the rim\n";
  }
}

}  // namespace
}  // namespace glint::test
