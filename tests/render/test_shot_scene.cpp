// ShotScene: the one step from a document to a view's layers. A keyed shot's frame is the same
// whether it was tracked ahead while idle, reached by stepping, or asked for directly.

#include <gtest/gtest.h>

#include "glint/io/mesh_io.hpp"
#include "glint/io/sidecar.hpp"
#include "glint/render/shot_scene.hpp"
#include "glint/shot/document_at_frame.hpp"

#include "models.hpp"

namespace glint {
namespace {

TEST(ShotScene, AFrameTrackedAheadIsTheFrameAskedForDirectly) {
  const Surface surface(load_mesh(test::model_path("cgal/bear.off")).mesh);
  const CurvatureField curvature = surface.curvature(CurvatureOptions{});
  const HighlightDocument shot =
      load_sidecar(std::filesystem::path(GLINT_EXAMPLES_DIR) / "bear-turntable.glint.json");
  ASSERT_TRUE(shot.animated());
  const TextureLookup none = [](const std::string&) { return TextureRef{}; };
  const auto at = [&](ShotScene& scene, int f) {
    const HighlightDocument still = document_at_frame(shot, f);
    return scene.prepare(shot, still, f, still.camera, viewer_of(still.camera), none);
  };
  ShotScene idle(surface, curvature);
  EXPECT_TRUE(at(idle, 1).searched);
  // With no time to spare each call still tracks one frame: frames 2 to 95 return "more to
  // come", the call that tracks the last frame does not.
  int slices = 0;
  while (idle.track_ahead(0.0))
    ++slices;
  EXPECT_EQ(slices, shot.timeline.frame_count() - 2);
  const ShotScene::Frame late = at(idle, 90);
  EXPECT_FALSE(late.searched);  // already tracked

  ShotScene direct(surface, curvature);
  const ShotScene::Frame asked = at(direct, 90);
  EXPECT_TRUE(asked.searched);
  ASSERT_EQ(late.solved.size(), asked.solved.size());
  for (std::size_t i = 0; i < asked.solved.size(); ++i) {
    EXPECT_EQ(late.solved[i].found, asked.solved[i].found);
    EXPECT_EQ(late.solved[i].maximum.face, asked.solved[i].maximum.face);
    EXPECT_EQ(late.solved[i].frame.center, asked.solved[i].frame.center);
    EXPECT_EQ(late.solved[i].frame.right, asked.solved[i].frame.right);
  }
  EXPECT_EQ(late.layers.layers.size(), asked.layers.layers.size());
  // A still document needs no tracking.
  const HighlightDocument still = document_at_frame(shot, 10);
  direct.prepare(still, still, 10, still.camera, viewer_of(still.camera), none);
  EXPECT_FALSE(direct.track_ahead(5.0));
}

}  // namespace
}  // namespace glint
