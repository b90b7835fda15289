// The tracked automatic frame along a shot: a light sweeping 1° per frame across a sphere (every
// point umbilic: principal directions are arbitrary there, so only tracking keeps the texture
// still), a torus and the demo character; jumps where the maximum really leaves; the same frame
// whatever the order it is reached in.

#include <cmath>
#include <cstdio>
#include <numbers>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "glint/io/mesh_io.hpp"
#include "glint/mesh/surface.hpp"
#include "glint/shot/document_at_frame.hpp"
#include "glint/shot/shot_solver.hpp"

#include "models.hpp"
#include "shapes.hpp"

namespace glint {
namespace {

constexpr double kPi = std::numbers::pi;

// A light in the plane y = 0.3 turning about y by 1° per frame, seen along +z.
HighlightDocument sweep(const glm::vec3& centre, double extent, int frames, double start_degrees) {
  HighlightDocument d;
  d.timeline = {1, frames, 24, 1, {}};
  d.camera.position = centre + glm::vec3(0, 0, float(4 * extent));
  d.camera.focal_point = centre;
  d.camera.parallel_scale = extent;
  for (int f = 1; f <= frames; f += 10) {
    const double a = (start_degrees - (f - 1)) * kPi / 180;
    d.light_keys.push_back({f, {std::sin(a), 0.3, std::cos(a)}, Interpolation::Linear});
  }
  d.layers.resize(1);
  d.layers[0].id = 1;
  return d;
}

struct Stability {
  double worst_degrees = 0;  // outside jumps
  int jumps = 0;
  int found = 0;
};

Stability track(const Surface& surface, const HighlightDocument& d, const char* what) {
  ShotSolver shot(surface, surface.curvature(CurvatureOptions{}));
  Stability s;
  std::optional<ProjectorFrame> previous;
  for (int f = d.timeline.first; f <= d.timeline.last; ++f) {
    const TrackedLayer& l = shot.solve(d, f).layers[0];
    if (!l.solved.found) continue;
    ++s.found;
    s.jumps += l.jumped;
    if (previous && !l.jumped)
      s.worst_degrees = std::max(s.worst_degrees, rotation_degrees(*previous, l.solved.frame));
    previous = l.solved.frame;
  }
  std::printf("%s: %d frames found, %d jumps, largest turn %.2f° per frame outside jumps\n", what,
              s.found, s.jumps, s.worst_degrees);
  return s;
}

// The same shot with every frame solved on its own, as a still document.
double untracked_worst_degrees(const Surface& surface, const HighlightDocument& d) {
  HighlightSolver solver(surface, surface.curvature(CurvatureOptions{}));
  double worst = 0;
  std::optional<ProjectorFrame> previous;
  for (int f = d.timeline.first; f <= d.timeline.last; ++f) {
    const HighlightDocument at = document_at_frame(d, f);
    const SolvedLayer l = solver.solve(at, viewer_of(at.camera))[0];
    if (!l.found) continue;
    if (previous) worst = std::max(worst, rotation_degrees(*previous, l.frame));
    previous = l.frame;
  }
  return worst;
}

TEST(QuarterTurns, KeepHandednessAndFootprint) {
  ProjectorFrame f;
  f.size = {1, 2};
  for (int k = 0; k < 4; ++k) {
    const ProjectorFrame t = quarter_turned(f, k);
    EXPECT_NEAR(glm::length(glm::cross(t.right, t.up) + t.look), 0.0, 1e-6);
    EXPECT_EQ(t.size.x, k % 2 ? 2.f : 1.f);
    EXPECT_EQ(closest_quarter_turn(t, f), (4 - k) % 4);
  }
}

TEST(ShotSolver, ASphereSweepNeverFlipsTheTexture) {
  const glm::vec3 centre(100, -50, 20);
  TriangleMesh mesh = test::make_icosphere(4, 2.0);
  for (glm::vec3& p : mesh.positions)
    p += centre;
  const Surface surface(std::move(mesh));
  const HighlightDocument d = sweep(centre, 2.0, 120, 60);
  const Stability s = track(surface, d, "sphere");
  EXPECT_EQ(s.found, 120);
  EXPECT_EQ(s.jumps, 0);
  // H turns by ½° per frame, and the frame with it.
  EXPECT_LE(s.worst_degrees, 5.0);
  // Without tracking the arbitrary directions of an umbilic surface turn the star at will.
  const double untracked = untracked_worst_degrees(surface, d);
  std::printf("sphere, every frame solved on its own: largest turn %.2f° per frame\n", untracked);
  EXPECT_GT(untracked, 20.0);
}

TEST(ShotSolver, ATorusSweepStaysSmooth) {
  const Surface surface(test::make_torus(1.0, 0.35, 160, 64));
  const Stability s = track(surface, sweep({0, 0, 0}, 1.4, 120, 60), "torus");
  EXPECT_GE(s.found, 100);
  EXPECT_LE(s.worst_degrees, 5.0);
}

TEST(ShotSolver, TheDemoCharacterSweepStaysSmoothOutsideJumps) {
  const Surface surface(load_mesh(test::model_path("cgal/bear.off")).mesh);
  const Stability s = track(surface, sweep({0, 0.1f, 0}, 1.1, 120, 60), "bear");
  EXPECT_GE(s.found, 100);
  EXPECT_LE(s.worst_degrees, 5.0);
}

TEST(ShotSolver, AMaximumThatLeavesItsRegionJumpsAndIsReported) {
  // Two unit spheres at x = −3 and x = +3; the layer's region is the left sphere's half that
  // faces +x and the right sphere's half that faces −x. The light turns from 40° right of the
  // view to 39° left: the maximum of a sphere lies where its normal is H, at azimuth about half
  // the light's, so it is in the left sphere's half until the light passes the view (frame 41)
  // and in the right sphere's half after: the layer follows the left one, loses it, and must
  // take the right one — one jump, reported.
  TriangleMesh mesh = test::make_icosphere(3, 1.0);
  const std::size_t n = mesh.positions.size(), faces = mesh.triangles.size();
  TriangleMesh two;
  for (float side : {-1.f, 1.f})
    for (const glm::vec3& p : mesh.positions)
      two.positions.push_back(p + glm::vec3(3 * side, 0, 0));
  for (int copy = 0; copy < 2; ++copy)
    for (const glm::uvec3& t : mesh.triangles)
      two.triangles.push_back(t + glm::uvec3(Index(copy * n)));
  HighlightDocument d = sweep({0, 0, 0}, 5.0, 80, 40);
  d.layers[0].region.kind = LayerRegion::Kind::Faces;
  for (std::size_t f = 0; f < 2 * faces; ++f) {
    const glm::uvec3 t = two.triangles[f];
    const float x = (two.positions[t.x].x + two.positions[t.y].x + two.positions[t.z].x) / 3;
    if ((f < faces && x > -3.f) || (f >= faces && x < 3.f))
      d.layers[0].region.faces.push_back(Index(f));
  }
  const Surface surface(std::move(two));
  ShotSolver shot(surface, surface.curvature(CurvatureOptions{}));
  int jumps = 0, jump_frame = 0;
  for (int f = 1; f <= 80; ++f) {
    const TrackedLayer& l = shot.solve(d, f).layers[0];
    if (l.jumped) {
      ++jumps;
      jump_frame = f;
    }
  }
  EXPECT_EQ(jumps, 1);
  // Within the frames a face of this sphere spans at the boundary (about 8° of H, 16° of light,
  // half of it on either side of the crossing).
  EXPECT_NEAR(jump_frame, 41, 8);
}

TEST(ShotSolver, AFrameIsTheSameWhicheverWayItIsReached) {
  const Surface surface(load_mesh(test::model_path("cgal/bear.off")).mesh);
  const HighlightDocument d = sweep({0, 0.1f, 0}, 1.1, 60, 60);
  ShotSolver jumped(surface, surface.curvature(CurvatureOptions{}));
  const TrackedLayer at_jump = jumped.solve(d, 50).layers[0];
  ShotSolver played(surface, surface.curvature(CurvatureOptions{}));
  for (int f = 1; f <= 50; ++f)
    played.solve(d, f);
  const TrackedLayer at_play = played.solve(d, 50).layers[0];
  EXPECT_EQ(at_jump.solved.maximum.face, at_play.solved.maximum.face);
  EXPECT_EQ(at_jump.solved.frame.right, at_play.solved.frame.right);
  // Scrubbing back reads the cache; a changed document starts again.
  const TrackedFrame at20 = played.solve(d, 20);
  EXPECT_EQ(at20.frame, 20);
  EXPECT_EQ(played.cached_frames(), 50u);
  // Offsets move the projector off its automatic frame but never change what it tracks: the
  // cache stays and the frame moves by the offsets.
  HighlightDocument moved = d;
  moved.layers[0].offsets.translate_u = 0.2f;
  const SolvedLayer offset = played.solve(moved, 20).layers[0].solved;
  EXPECT_EQ(played.cached_frames(), 50u);
  ASSERT_TRUE(offset.found);
  EXPECT_EQ(offset.automatic.right, at20.layers[0].solved.automatic.right);
  const ProjectorFrame expected = apply_offsets(offset.automatic, moved.layers[0].offsets);
  EXPECT_EQ(offset.frame.center, expected.center);
  EXPECT_GT(glm::length(offset.frame.center - at20.layers[0].solved.frame.center), 0.0);
  // Nor does the frame the artist is on (a scrub moves it on every step).
  moved.timeline.current = 33;
  played.solve(moved, 33);
  EXPECT_EQ(played.cached_frames(), 50u);
  // Anything else starts again.
  HighlightDocument edited = d;
  edited.sigma = 0.8;
  played.solve(edited, 5);
  EXPECT_EQ(played.cached_frames(), 5u);
}

// Pinned to the surface, a layer stays on its point through the whole light sweep: the tracking
// never moves it to a maximum, reports no jump, and its frame never turns.
TEST(ShotSolver, APinnedLayerIsNeverMovedByTheTracking) {
  const Surface surface(load_mesh(test::model_path("cgal/bear.off")).mesh);
  HighlightDocument d = sweep({0, 0.1f, 0}, 1.1, 60, 60);
  d.layers[0].anchor_mode = AnchorMode::Surface;
  d.layers[0].anchor = SurfacePoint{500, 0.2f, 0.3f};
  ShotSolver shot(surface, surface.curvature(CurvatureOptions{}));
  const SolvedLayer first = shot.solve(d, 1).layers[0].solved;
  ASSERT_TRUE(first.found);
  for (int f = 2; f <= 60; ++f) {
    const TrackedLayer& l = shot.solve(d, f).layers[0];
    ASSERT_TRUE(l.solved.found);
    EXPECT_FALSE(l.jumped);
    EXPECT_EQ(l.solved.maximum.face, 500u);
    EXPECT_EQ(l.solved.frame.center, first.frame.center);
    EXPECT_LT(rotation_degrees(l.solved.frame, first.frame), 1e-3);
  }
}

}  // namespace
}  // namespace glint
