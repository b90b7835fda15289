// The halfway-vector operators on shapes whose answer is known. A sphere is umbilic everywhere:
// its principal directions are noise, and a frame built from them alone scatters the translated,
// split and squared highlights (the issue seen on real characters too). With the tangent frame's
// fallback (anjyo.hpp) du is the camera's right vector projected into the tangent plane, so on a
// unit sphere seen and lit head-on (L = V = z) the operators act as in the paper's figures:
//  * translate by ±α along du: N·H' peaks where N = normalize(z ± α du), i.e. at x = ±α/√(1+α²)
//    on the sphere; the two spots mirror each other about the centre;
//  * split by γ: the four quadrant pushes of eq. 4 along du alone give two spots, mirrored,
//    apart (the highlight's centre column stays dark);
//  * squaring (σ, n): the spot's area fills more of its bounding box than the disc's π/4.

#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "glint/highlights/anjyo.hpp"
#include "glint/render/image.hpp"

#include "image_compare.hpp"
#include "scene_fixture.hpp"
#include "shapes.hpp"

namespace glint::test {
namespace {

constexpr int kSize = 400;

struct Spot {
  std::size_t pixels = 0;
  double x = 0, y = 0;  // centroid, window pixels from the image centre (x right, y down)
  int min_x = kSize, max_x = -1, min_y = kSize, max_y = -1;
  double box_fill() const {
    return double(pixels) / (double(max_x - min_x + 1) * double(max_y - min_y + 1));
  }
};

Spot measure(const Image& mask, int x0 = 0, int x1 = kSize) {
  Spot s;
  for (int y = 0; y < mask.height; ++y)
    for (int x = x0; x < x1; ++x)
      if (covered(mask, x, y)) {
        ++s.pixels;
        s.x += x + 0.5 - 0.5 * kSize;
        s.y += y + 0.5 - 0.5 * kSize;
        s.min_x = std::min(s.min_x, x), s.max_x = std::max(s.max_x, x);
        s.min_y = std::min(s.min_y, y), s.max_y = std::max(s.max_y, y);
      }
  if (s.pixels) s.x /= double(s.pixels), s.y /= double(s.pixels);
  return s;
}

struct HeadOnSphere {
  Surface surface{make_icosphere(6, 1.0)};
  RenderedScene r{surface, surface.curvature({}), kSize, kSize,
                  CameraSetup::orthographic({0, 0, 1})};
  double pixels_per_unit = 0;

  HeadOnSphere() {
    r.scene.set_light(Light::directional({0, 0, 1}));
    const RasterCamera cam = r.raster();
    pixels_per_unit = cam.to_window({1, 0, 0}).x - cam.to_window({0, 0, 0}).x;
  }

  Image mask(const AnjyoParams& params, float threshold) {
    RenderLayer layer;
    layer.method = HighlightMethod::HalfwayVector;
    layer.anjyo = params;
    layer.threshold = threshold;
    r.scene.set_layers({&layer, 1});
    return r.render_mask();
  }
};

TEST(AnjyoOnASphere, TranslationMovesTheSpotSymmetricallyAlongTheScreensRight) {
  HeadOnSphere sphere;
  ASSERT_GT(sphere.pixels_per_unit, 50.0);
  const float alpha = 0.3f, threshold = 0.97f;
  AnjyoParams right, left;
  right.translate_u = alpha;
  left.translate_u = -alpha;
  const Spot centre = measure(sphere.mask({}, threshold));
  const Spot r = measure(sphere.mask(right, threshold));
  const Spot l = measure(sphere.mask(left, threshold));
  ASSERT_GT(centre.pixels, 500u);
  // The peak moves to x = ±α/√(1+α²) on the unit sphere; the spot's centroid sits within a
  // few pixels of it (the spot is a cap seen slightly obliquely: its centroid lies a little
  // inward of the peak).
  const double expected = alpha / std::sqrt(1.0 + alpha * alpha) * sphere.pixels_per_unit;
  EXPECT_NEAR(centre.x, 0.0, 1.5);
  EXPECT_NEAR(r.x, expected, 0.06 * expected);
  EXPECT_NEAR(l.x, -expected, 0.06 * expected);
  EXPECT_NEAR(r.x + l.x, 0.0, 2.0);  // mirrored
  EXPECT_NEAR(r.y, 0.0, 2.0);        // along du = the screen's right, not elsewhere
  EXPECT_NEAR(l.y, 0.0, 2.0);
  // Neither erased nor hollow: the same size both ways, a little smaller than head-on (the cap
  // is foreshortened by cos 17°).
  EXPECT_NEAR(double(r.pixels), double(l.pixels), 0.03 * double(l.pixels));
  EXPECT_GT(double(r.pixels), 0.85 * double(centre.pixels));
  EXPECT_NEAR(r.box_fill(), std::numbers::pi / 4, 0.05);  // a whole disc, not a ring
}

// How far the covered run reaches from the image centre along the ray at `degrees` (counter-
// clockwise from the screen's right), in pixels.
double reach(const Image& mask, double degrees) {
  const double a = degrees * std::numbers::pi / 180.0;
  double t = 0;
  while (t < kSize / 2.0) {
    const double x = 0.5 * kSize + (t + 0.25) * std::cos(a),
                 y = 0.5 * kSize - (t + 0.25) * std::sin(a);
    if (!covered(mask, int(std::floor(x)), int(std::floor(y)))) break;
    t += 0.25;
  }
  return t;
}

// The covered runs of the centre row (or column), as [first, last] pixels.
std::vector<std::pair<int, int>> runs_through_the_centre(const Image& mask, bool column = false) {
  std::vector<std::pair<int, int>> runs;
  const int c = kSize / 2;
  for (int x = 0; x < kSize; ++x)
    if (column ? covered(mask, c, x) : covered(mask, x, c)) {
      if (runs.empty() || runs.back().second != x - 1)
        runs.push_back({x, x});
      else
        runs.back().second = x;
    }
  return runs;
}

// Eq. 4 with γv = 0 on the unit sphere under L = V = z: at x on the centre row, H = z,
// H·du = −x, and N·H' = √(1 − x²) / √(1 + γ² − 2γ|x|), which peaks (= 1) at |x| = γ and is
// 1/√(1 + γ²) at the centre. Above that value the two lobes are apart, below it they meet.
// The same along dv = N × du (the screen's up at the centre) with γv.
TEST(AnjyoOnASphere, SplitGivesTwoSpotsWhereTheClosedFormSaysAndJoinsThemBelowIt) {
  HeadOnSphere sphere;
  const double gamma = 0.2;
  AnjyoParams split;
  split.split_u = float(gamma);
  const double ppu = sphere.pixels_per_unit, c = 0.5 * kSize;
  {
    AnjyoParams vertical;
    vertical.split_v = float(gamma);
    const Image mask = sphere.mask(vertical, 0.99f);
    ASSERT_EQ(runs_through_the_centre(mask, true).size(), 2u) << "two spots one above the other";
    ASSERT_EQ(runs_through_the_centre(mask, false).size(), 0u) << "nothing on the centre row";
  }

  const double theta = 0.99;  // > 1/√1.04 ≈ 0.9806: apart
  const Image apart = sphere.mask(split, float(theta));
  // N·H' = θ on the row: x² − 2θ²γ x + θ²(1 + γ²) − 1 = 0.
  const double t2 = theta * theta;
  const double root = std::sqrt(t2 * t2 * gamma * gamma - t2 * (1 + gamma * gamma) + 1);
  const double inner = t2 * gamma - root, outer = t2 * gamma + root;
  const auto runs = runs_through_the_centre(apart);
  ASSERT_EQ(runs.size(), 2u) << "two separate spots on the centre row";
  EXPECT_NEAR(runs[0].first, c - outer * ppu, 1.5);
  EXPECT_NEAR(runs[0].second + 1, c - inner * ppu, 1.5);
  EXPECT_NEAR(runs[1].first, c + inner * ppu, 1.5);
  EXPECT_NEAR(runs[1].second + 1, c + outer * ppu, 1.5);
  const Spot left = measure(apart, 0, kSize / 2), right = measure(apart, kSize / 2, kSize);
  EXPECT_NEAR(double(left.pixels), double(right.pixels), 0.03 * double(right.pixels));
  EXPECT_NEAR(left.x + right.x, 0.0, 1.5);
  EXPECT_NEAR(left.y, 0.0, 1.5);
  EXPECT_NEAR(right.y, 0.0, 1.5);

  const Image joined = sphere.mask(split, 0.97f);  // < 0.9806: one spot across the centre
  ASSERT_EQ(runs_through_the_centre(joined).size(), 1u);
}

// Eq. 5 under L = V = z: H's tangent part at a point at distance s from the centre has length s
// (small s: the sphere's sine), and N·H' = √(1 − s²) / √(1 − k s²) with k = 2σw − σ²w²,
// w = sin(2θ)ⁿ. The covered reach is s = √((1 − t²) / (1 − t² k)): √(1 − t²) on the axes
// (w = 0), longer towards the diagonals (w = 1). The frame's dv is N × du, not ŷ projected, so
// the diagonals of the tangent frame lean a few degrees off the screen's at this distance; the
// tips are looked for within ±8° of them.
TEST(AnjyoOnASphere, SquaringReachesTheClosedFormOnAxesAndDiagonals) {
  HeadOnSphere sphere;
  const double sigma = 0.5, t = 0.97, ppu = sphere.pixels_per_unit;
  AnjyoParams square;
  square.square_sigma = float(sigma);
  square.square_n = 4;
  const Image disc = sphere.mask({}, float(t)), squared = sphere.mask(square, float(t));
  const double on_axis = std::sqrt(1 - t * t);
  const double k = 2 * sigma - sigma * sigma;
  const double on_diagonal = std::sqrt((1 - t * t) / (1 - t * t * k));
  for (int quadrant = 0; quadrant < 4; ++quadrant) {
    SCOPED_TRACE(testing::Message() << "quadrant " << quadrant);
    const double axis = 90.0 * quadrant;
    // A round disc without squaring, the same reach every way.
    EXPECT_NEAR(reach(disc, axis), on_axis * ppu, 1.5);
    EXPECT_NEAR(reach(disc, axis + 45), on_axis * ppu, 1.5);
    // Axes untouched by the squaring: sin(2θ) = 0 there.
    EXPECT_NEAR(reach(squared, axis), on_axis * ppu, 1.5);
    double tip = 0;
    for (double d = axis + 37; d <= axis + 53; d += 0.5)
      tip = std::max(tip, reach(squared, d));
    // s is the sine of the angle from the centre; the window sees the sphere's sin too.
    EXPECT_NEAR(tip, on_diagonal * ppu, 0.04 * on_diagonal * ppu);
  }
  // Squarer: the diagonals reach further than the axes, where a disc reaches as far.
  EXPECT_GT(on_diagonal / on_axis, 1.4);
  const Spot s = measure(squared);
  EXPECT_NEAR(s.x, 0.0, 1.0);
  EXPECT_NEAR(s.y, 0.0, 1.0);
}

}  // namespace
}  // namespace glint::test
