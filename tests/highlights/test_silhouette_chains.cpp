// Silhouette chains simplified in screen space, against brute force: every vertex of the
// extracted edges lies within the tolerance of the segments drawn, ends and branches stay, and
// no simplification goes below what the tolerance allows on a circle (its sagitta).

#include <cmath>
#include <iostream>
#include <map>
#include <numbers>
#include <random>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "glint/highlights/silhouette_chains.hpp"
#include "glint/highlights/silhouette_edges.hpp"
#include "glint/mesh/surface.hpp"

#include "shapes.hpp"

namespace glint {
namespace {

// The orthographic mapping of an eye on +z looking at the origin, `scale` pixels per unit.
ScreenMapping orthographic(double scale, const glm::dvec3& eye = {0, 0, 5}) {
  ScreenMapping m;
  m.world_to_eye = glm::lookAt(eye, glm::dvec3(0), glm::dvec3(0, 1, 0));
  m.pixels_per_unit = scale;
  return m;
}

// Pixels of a point under an orthographic mapping (the test's own formula), depth pixels
// scaled so that the screen's tolerance stands for the depth's.
glm::dvec3 pixels(const ScreenMapping& m, const glm::vec3& p, const ChainSimplification& o = {}) {
  const glm::dvec3 e = glm::dvec3(m.world_to_eye * glm::dvec4(glm::dvec3(p), 1.0));
  return glm::dvec3(e.x, e.y, e.z * o.tolerance_px / o.depth_tolerance_px) * m.pixels_per_unit;
}

double to_segment(const glm::dvec3& q, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ab = b - a;
  const double t =
      glm::dot(ab, ab) > 0 ? std::clamp(glm::dot(q - a, ab) / glm::dot(ab, ab), 0.0, 1.0) : 0.0;
  return glm::length(q - (a + t * ab));
}

std::map<Index, int> degrees(const Array<glm::uvec2>& edges) {
  std::map<Index, int> d;
  for (const glm::uvec2& e : edges) {
    ++d[e.x];
    ++d[e.y];
  }
  return d;
}

// The sphere's silhouette for an orthographic viewer on +z, made noisy like a raw scan so that
// the chains zigzag and branch.
struct NoisySphere {
  Surface surface;
  Array<glm::uvec2> edges;
  explicit NoisySphere(int level, double noise) : surface(noisy(level, noise)) {
    SilhouetteExtractor extractor(surface.mesh(), surface.topology(), surface.face_normals());
    edges = extractor.extract(Viewer::orthographic({0, 0, 1}));
  }
  static TriangleMesh noisy(int level, double noise) {
    TriangleMesh m = test::make_icosphere(level, 1.0);
    std::mt19937 random(7);
    std::uniform_real_distribution<float> offset(float(-noise), float(noise));
    for (glm::vec3& p : m.positions)
      p *= 1.f + offset(random);
    return m;
  }
};

void expect_covered(const NoisySphere& s, const ScreenMapping& m, const Array<glm::uvec2>& drawn,
                    double tolerance) {
  const Array<glm::vec3>& positions = s.surface.mesh().positions;
  double worst = 0;
  for (const glm::uvec2& e : s.edges)
    for (const Index v : {e.x, e.y}) {
      double nearest = 1e300;
      for (const glm::uvec2& d : drawn)
        nearest = std::min(nearest, to_segment(pixels(m, positions[v]), pixels(m, positions[d.x]),
                                               pixels(m, positions[d.y])));
      worst = std::max(worst, nearest);
    }
  EXPECT_LE(worst, tolerance + 1e-9);
}

TEST(SilhouetteChains, EveryVertexStaysWithinTheToleranceAndEndsAndBranchesStay) {
  const NoisySphere s(4, 0.01);
  ASSERT_GT(s.edges.size(), 200u);
  for (const double scale : {40.0, 150.0, 600.0}) {
    SCOPED_TRACE(scale);
    const ScreenMapping m = orthographic(scale);
    SilhouetteChains chains;
    const Array<glm::uvec2> drawn = chains.simplify(s.edges, s.surface.mesh().positions, m);
    expect_covered(s, m, drawn, ChainSimplification{}.tolerance_px);
    // A kept vertex keeps its degree; only vertices inside a chain (two edges) are dropped.
    const std::map<Index, int> before = degrees(s.edges), after = degrees(drawn);
    for (const auto& [v, d] : after) {
      ASSERT_TRUE(before.count(v)) << "vertex " << v << " is not a silhouette vertex";
      EXPECT_EQ(d, before.at(v)) << "vertex " << v;
    }
    for (const auto& [v, d] : before) {
      if (d == 2) continue;
      EXPECT_TRUE(after.count(v)) << "end or branch " << v << " dropped";
    }
    EXPECT_LE(drawn.size(), s.edges.size());
  }
}

// A smooth sphere of R pixels: a chord whose sagitta is the tolerance τ spans 2√(2Rτ), so its
// outline needs at least πR / √(2Rτ) segments. Small on screen, most edges go.
TEST(SilhouetteChains, ACircleNeedsTheSegmentsItsSagittaAllowsAndNoMore) {
  const NoisySphere s(6, 0.0);
  const double radius_px = 40.0, tolerance = 0.25;
  const ScreenMapping m = orthographic(radius_px);
  SilhouetteChains chains;
  ChainSimplification options;
  options.tolerance_px = tolerance;
  const Array<glm::uvec2> drawn = chains.simplify(s.edges, s.surface.mesh().positions, m, options);
  const double fewest = std::numbers::pi * radius_px / std::sqrt(2.0 * radius_px * tolerance);
  EXPECT_GE(double(drawn.size()), std::floor(fewest)) << s.edges.size() << " edges";
  EXPECT_LE(drawn.size(), s.edges.size() / 4) << "fewest possible " << fewest;
  std::cout << "[ chains   ] circle: " << s.edges.size() << " edges, " << drawn.size()
            << " segments\n";
  expect_covered(s, m, drawn, tolerance);
}

// Depth counts as much as the screen: a segment passing 3 pixels behind a vertex could sink
// behind the surface it outlines, though it is straight on screen.
TEST(SilhouetteChains, ARunStraightOnScreenButBentInDepthIsKept) {
  // Five vertices on a line across the screen, the middle one 3 pixels nearer the eye.
  TriangleMesh line;
  line.positions = {{-2, 0, 0}, {-1, 0, 0}, {0, 0, 0.3f}, {1, 0, 0}, {2, 0, 0}};
  Array<glm::uvec2> edges = {{0, 1}, {1, 2}, {2, 3}, {3, 4}};
  const ScreenMapping m = orthographic(10.0);
  SilhouetteChains chains;
  const Array<glm::uvec2>& drawn = chains.simplify(edges, line.positions, m);
  EXPECT_TRUE(degrees(drawn).count(2)) << "the bent vertex was dropped";
  // Flat, the same five become one segment.
  line.positions[2].z = 0.f;
  EXPECT_EQ(chains.simplify(edges, line.positions, m).size(), 1u);
}

TEST(SilhouetteChains, AClosedLoopSmallerThanTheToleranceIsADot) {
  TriangleMesh loop;
  for (int k = 0; k < 6; ++k) {
    const double a = k * std::numbers::pi / 3.0;
    loop.positions.push_back(glm::vec3(0.01 * std::cos(a), 0.01 * std::sin(a), 0.0));
  }
  Array<glm::uvec2> edges;
  for (Index k = 0; k < 6; ++k)
    edges.push_back({k, (k + 1) % 6});
  SilhouetteChains chains;
  const Array<glm::uvec2>& dot = chains.simplify(edges, loop.positions, orthographic(10.0));
  ASSERT_EQ(dot.size(), 1u);  // 0.1 px across at 10 px per unit
  EXPECT_EQ(dot[0].x, dot[0].y);
  // At 1000 px per unit it is 10 px across: a hexagon again.
  EXPECT_EQ(chains.simplify(edges, loop.positions, orthographic(1000.0)).size(), 6u);
}

// Perspective: the chain is simplified in the pixels of x/−z, y/−z; the vertices stay within
// the tolerance there too.
TEST(SilhouetteChains, PerspectiveKeepsEveryVertexWithinTheToleranceOnScreen) {
  const Surface surface(NoisySphere::noisy(6, 0.0));
  const glm::dvec3 eye(0.5, 0.3, 4.0);
  SilhouetteExtractor extractor(surface.mesh(), surface.topology(), surface.face_normals());
  const Array<glm::uvec2> edges = extractor.extract(Viewer::perspective(glm::vec3(eye)));
  ScreenMapping m;
  m.world_to_eye = glm::lookAt(eye, glm::dvec3(0), glm::dvec3(0, 1, 0));
  m.perspective = true;
  m.pixels_per_unit = 200.0;  // focal length in pixels: the sphere 100 px across
  SilhouetteChains chains;
  const Array<glm::uvec2> drawn = chains.simplify(edges, surface.mesh().positions, m);
  auto on_screen = [&](Index v) {
    const glm::dvec3 e =
        glm::dvec3(m.world_to_eye * glm::dvec4(glm::dvec3(surface.mesh().positions[v]), 1.0));
    return glm::dvec3(e.x / -e.z, e.y / -e.z, 0.0) * m.pixels_per_unit;
  };
  double worst = 0;
  for (const glm::uvec2& e : edges)
    for (const Index v : {e.x, e.y}) {
      double nearest = 1e300;
      for (const glm::uvec2& d : drawn)
        nearest = std::min(nearest, to_segment(on_screen(v), on_screen(d.x), on_screen(d.y)));
      worst = std::max(worst, nearest);
    }
  EXPECT_LE(worst, 0.25 + 1e-9);
  EXPECT_LT(drawn.size(), edges.size() / 2) << edges.size();
  std::cout << "[ chains   ] perspective: " << edges.size() << " edges, " << drawn.size()
            << " segments\n";
}

}  // namespace
}  // namespace glint
