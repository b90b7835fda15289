// A character's clip on a document's timeline: frames solved on their poses, and a highlight
// carried through the deformation. The character is two unit spheres, Head at (−1.5, 0, 0) and
// Sword at (1.5, 0, 0); its clip "Leap" (1 s) holds the Sword still until 0.5 s, then moves it
// within 1/24 s to (−1.5, 4, 0), above the Head. Lit and seen from +z, each sphere has its
// maximal-intensity point at its front pole, centre + (0, 0, 1).
//
// A layer on the sword follows it: after the leap its previous point lies 3 units from the
// Head's pole and 5 from the Sword's new one, so a layer that looked for the maximum nearest the
// old place in space would land on the Head. Carried through the pose (the same face and
// barycentric point), it stays on the Sword.

#include <atomic>
#include <chrono>
#include <fstream>
#include <thread>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "glint/character/clip_poses.hpp"
#include "glint/io/document_check.hpp"
#include "glint/io/open_model.hpp"
#include "glint/io/sidecar.hpp"
#include "glint/mesh/closest_point.hpp"
#include "glint/shot/background_shot.hpp"
#include "glint/shot/shot_solver.hpp"

#include "gltf_writer.hpp"
#include "models.hpp"

namespace glint {
namespace {

namespace fs = std::filesystem;

fs::path leaping_folder() {
  const fs::path dir = test::scratch_folder("character-shots");
  std::ofstream(dir / "leap.gltf") << test::leaping_sword_character(3);
  return dir;
}

HighlightDocument leap_document(const SceneContents& scene) {
  return test::leaping_sword_document(scene);
}

TEST(CharacterShots, TheClipsRangeIsTheTimelines) {
  const fs::path dir = leaping_folder();
  const std::unique_ptr<LoadedModel> model = open_model(dir / "leap.gltf");
  ASSERT_EQ(model->scene.clips.size(), 1u);
  const AnimationClip& leap = model->scene.clips[0];
  EXPECT_NEAR(leap.duration_seconds(), 1.0, 1e-6);
  Timeline t;
  t.first = 10;
  t.fps = 24;
  t.current = 500;
  const Timeline played = timeline_for_clip(leap, t);
  EXPECT_EQ(played.clip, "Leap");
  EXPECT_EQ(played.first, 10);
  EXPECT_EQ(played.last, 34);     // 1 s at 24 frames/s after frame 10
  EXPECT_EQ(played.current, 34);  // moved into the range
  // Frame 22 is 0.5 s in; past the end the last pose holds.
  EXPECT_NEAR(clip_ticks(leap, played, 22) / leap.ticks_per_second, 0.5, 1e-9);
  EXPECT_NEAR(clip_ticks(leap, played, 1000), leap.duration_ticks, 1e-9);
  EXPECT_EQ(clip_ticks(leap, played, 0), 0.0);
  EXPECT_EQ(find_clip(model->scene, "Walk"), std::nullopt);
}

TEST(CharacterShots, AHighlightOnTheSwordStaysOnTheSwordThroughTheLeap) {
  const fs::path dir = leaping_folder();
  const std::unique_ptr<LoadedModel> model = open_model(dir / "leap.gltf");
  const HighlightDocument d = leap_document(model->scene);
  ASSERT_EQ(d.timeline.last, 25);
  const std::vector<std::uint32_t> steel = faces_named(model->scene, "Steel");
  const auto on_sword = [&](std::uint32_t face) {
    return std::binary_search(steel.begin(), steel.end(), face);
  };
  ShotSolver shot(*model->surface, model->scene);
  for (int f = d.timeline.first; f <= d.timeline.last; ++f) {
    SCOPED_TRACE(f);
    const TrackedLayer& layer = shot.solve(d, f).layers.at(0);
    ASSERT_TRUE(layer.solved.found);
    EXPECT_TRUE(on_sword(layer.solved.maximum.face)) << "face " << layer.solved.maximum.face;
    EXPECT_FALSE(layer.jumped) << "carried by the pose, the maximum has not moved";
    // Frame 13 is 0.5 s in, the last before the leap; frame 14 is 1/24 s later.
    const glm::dvec3 pole = f <= 13 ? glm::dvec3(1.5, 0, 1) : glm::dvec3(-1.5, 4, 1);
    // The pole of a level-3 icosphere (edges ≈ 0.1) is found to within a hundredth of it.
    EXPECT_LT(glm::length(layer.solved.maximum.position - pole), 1e-3);
  }
}

TEST(CharacterShots, TheSurfaceIsLeftInThePoseOfTheFrameShown) {
  const fs::path dir = leaping_folder();
  const std::unique_ptr<LoadedModel> model = open_model(dir / "leap.gltf");
  const HighlightDocument d = leap_document(model->scene);
  Surface& surface = *model->surface;
  const Array<glm::vec3> rest = surface.mesh().positions;
  ShotSolver shot(surface, model->scene);
  shot.solve(d, 25);  // solves frames 1 to 25, the surface last in frame 25's pose
  const std::uint32_t sword_vertex =
      surface.mesh().triangles[faces_named(model->scene, "Steel")[0]].x;
  EXPECT_NEAR(surface.mesh().positions[sword_vertex].y - rest[sword_vertex].y, 4.f, 1e-5f);
  EXPECT_TRUE(shot.pose(d, 5));
  EXPECT_FALSE(shot.pose(d, 5)) << "already there";
  EXPECT_EQ(surface.mesh().positions[sword_vertex], rest[sword_vertex]);
  // The solver's search runs on the pose: its maximum lies on the posed surface.
  shot.pose(d, 20);
  const TrackedLayer& layer = shot.solve(d, 20).layers.at(0);
  const IntensityMaximum& m = layer.solved.maximum;
  const glm::dvec3 at =
      surface_position(surface.mesh(), SurfacePoint{m.face, float(m.alpha), float(m.beta)}).value();
  EXPECT_LT(glm::length(at - m.position), 1e-5);
  // Without a clip every frame is the rest pose.
  HighlightDocument still = d;
  still.timeline.clip.clear();
  shot.solve(still, 20);
  shot.pose(still, 20);
  EXPECT_EQ(surface.mesh().positions, rest);
}

TEST(CharacterShots, TheClipIsSavedByNameAndAMissingOneIsNamed) {
  const fs::path dir = leaping_folder();
  std::unique_ptr<LoadedModel> model = open_model(dir / "leap.gltf");
  HighlightDocument d = leap_document(model->scene);
  save_sidecar(d, dir / "leap.glint.json");
  model = open_model(dir / "leap.glint.json");
  ASSERT_TRUE(model->highlights);
  EXPECT_EQ(model->highlights->timeline, d.timeline);
  EXPECT_TRUE(model->highlights->animated()) << "a clip plays even with no key";
  EXPECT_TRUE(
      check_document_fits_model(d, model->surface->mesh().face_count(), 2, model->scene).empty());
  d.timeline.clip = "Walk";
  const std::vector<DocumentWarning> w =
      check_document_fits_model(d, model->surface->mesh().face_count(), 2, model->scene);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].pointer, "/timeline/clip");
  EXPECT_NE(w[0].reason.find("'Walk'"), std::string::npos) << w[0].reason;
  EXPECT_NE(w[0].reason.find("'Leap'"), std::string::npos) << w[0].reason;
}

// What a view does until its frame is ready: asks, and takes it once it can (30 s at most).
std::optional<TrackedFrame> wait_for(BackgroundShot& shot, const HighlightDocument& d, int frame,
                                     Surface& view) {
  for (int i = 0; i < 30000; ++i) {
    shot.request(d, frame, view.pose_tag());
    if (std::optional<TrackedFrame> t = shot.take(d, frame, view)) return t;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return std::nullopt;
}

void expect_same_frame(const TrackedFrame& a, const TrackedFrame& b) {
  ASSERT_EQ(a.frame, b.frame);
  ASSERT_EQ(a.layers.size(), b.layers.size());
  for (std::size_t i = 0; i < a.layers.size(); ++i) {
    const TrackedLayer &x = a.layers[i], &y = b.layers[i];
    ASSERT_EQ(x.solved.found, y.solved.found);
    EXPECT_EQ(x.solved.maximum.face, y.solved.maximum.face);
    EXPECT_EQ(x.solved.maximum.alpha, y.solved.maximum.alpha);
    EXPECT_EQ(x.solved.maximum.beta, y.solved.maximum.beta);
    EXPECT_EQ(x.solved.maximum.position, y.solved.maximum.position);
    EXPECT_EQ(x.solved.automatic.right, y.solved.automatic.right);
    EXPECT_EQ(x.solved.automatic.up, y.solved.automatic.up);
    EXPECT_EQ(x.solved.automatic.size, y.solved.automatic.size);
    EXPECT_EQ(x.jumped, y.jumped);
    EXPECT_EQ(x.slide, y.slide);
  }
}

// The shot tracked on a thread of its own gives the frames ShotSolver gives on the caller's, to
// the bit, in whatever order they are asked for; the view's surface takes each frame's pose with
// it; a frame of a document changed since is never handed over; and while the thread has not
// got to a frame, the view's surface stays as it was.
TEST(CharacterShots, TrackedInTheBackgroundTheFramesAreTheSolversToTheBit) {
  const fs::path dir = leaping_folder();
  const std::unique_ptr<LoadedModel> reference = open_model(dir / "leap.gltf");
  const std::unique_ptr<LoadedModel> view = open_model(dir / "leap.gltf");
  HighlightDocument d = leap_document(reference->scene);
  ShotSolver shot(*reference->surface, reference->scene);
  std::atomic<int> ready{0};
  BackgroundShot background(*view->surface, view->scene, [&] { ++ready; });
  for (const int f : {25, 3, 14, 14, 1, 20}) {
    SCOPED_TRACE(f);
    const std::optional<TrackedFrame> got = wait_for(background, d, f, *view->surface);
    ASSERT_TRUE(got);
    expect_same_frame(*got, shot.solve(d, f));
    shot.pose(d, f);
    EXPECT_EQ(view->surface->mesh().positions, reference->surface->mesh().positions);
    EXPECT_EQ(view->surface->vertex_normals(), reference->surface->vertex_normals());
    EXPECT_EQ(view->surface->pose_tag(), reference->surface->pose_tag());
  }
  EXPECT_GE(ready.load(), 5);

  // Another light: frame 10 of the old document is never taken for it, nor the other way.
  const HighlightDocument before = d;
  d.light = Light::directional({0.3f, 0.2f, 1.f});
  const std::optional<TrackedFrame> lit = wait_for(background, d, 10, *view->surface);
  ASSERT_TRUE(lit);
  expect_same_frame(*lit, shot.solve(d, 10));
  EXPECT_FALSE(background.take(before, 10, *view->surface));
  EXPECT_FALSE(background.take(d, 11, *view->surface));

  // Held before its next step, the thread hands nothing over and the view keeps its pose.
  background.set_paused(true);
  const Array<glm::vec3> shown = view->surface->mesh().positions;
  background.request(d, 22, view->surface->pose_tag());
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_FALSE(background.take(d, 22, *view->surface));
  EXPECT_EQ(view->surface->mesh().positions, shown);
  background.set_paused(false);
  const std::optional<TrackedFrame> later = wait_for(background, d, 22, *view->surface);
  ASSERT_TRUE(later);
  expect_same_frame(*later, shot.solve(d, 22));
  EXPECT_TRUE(background.error().empty()) << background.error();
}

}  // namespace
}  // namespace glint
