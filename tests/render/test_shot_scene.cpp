// ShotScene: the one step from a document to a view's layers. A keyed shot's frame is the same
// whether it was tracked ahead while idle, reached by stepping, or asked for directly.

#include <gtest/gtest.h>

#include "glint/highlights/direction_field.hpp"
#include "glint/highlights/silhouette_edges.hpp"
#include "glint/io/mesh_io.hpp"
#include "glint/io/sidecar.hpp"
#include "glint/mesh/bounds.hpp"
#include "glint/render/shot_scene.hpp"
#include "glint/render/toon_renderer.hpp"
#include "glint/shot/document_at_frame.hpp"

#include "models.hpp"
#include "shapes.hpp"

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

// The principal directions that frame halfway-vector highlights are the pose's, made only while
// such a layer is drawn: a character with projected layers alone never has its whole curvature
// evaluated by the renderer (at a million triangles it costs more than the rest of a pose).
TEST(ToonRendererPoses, DirectionsFollowThePoseWhileAHalfwayLayerIsDrawn) {
  Surface s(test::make_torus(1.0, 0.3, 64, 24));
  const BoundingBox box = bounding_box(s.mesh());
  const double size = glm::length(glm::dvec3(box.max) - glm::dvec3(box.min));
  const auto expected = [&] {
    return smooth_directions(s.topology(), weighted_principal_directions(s.curvature({}), size),
                             s.vertex_normals(), ToonRenderer::kDefaultDirectionSmoothing);
  };
  const auto bent = [&](float amount) {
    Array<glm::vec3> p = s.rest_positions();
    for (glm::vec3& v : p)
      v.z += amount * std::sin(2.f * v.x);
    return p;
  };
  ToonRenderer r;
  r.set_surface(s, s.curvature({}));
  RenderLayer projected, halfway;
  halfway.method = HighlightMethod::HalfwayVector;
  r.set_layers({&projected, 1});
  s.set_positions(bent(0.3f));
  r.update_pose();
  EXPECT_TRUE(s.curvature_on_demand({}).on_demand) << "the renderer evaluated the whole field";

  r.set_layers({&halfway, 1});  // now the directions are needed, on this pose
  EXPECT_EQ(r.tangent_directions(), expected());
  s.set_positions(bent(-0.2f));
  r.update_pose();
  EXPECT_EQ(r.tangent_directions(), expected());
}

// Studio poses a character on a thread of its own and the drawn surface adopts each pose, with
// the posing surface's clusters (ordered on its own first pose). The renderer keeps its edges'
// layout across poses; after an adopted pose the outline must still be the posed mesh's:
// as many edges as a fresh extraction on that pose finds for the same camera.
TEST(ToonRendererPoses, AnAdoptedPoseIsOutlinedAsThatPose) {
  const TriangleMesh devil = load_mesh(test::model_path("cgal/mannequin-devil.off")).mesh;
  Surface view(devil);
  ToonRenderer r;
  r.set_surface(view, view.curvature({}));
  r.prepare_frame();
  const auto fresh_count = [&] {
    const SilhouetteStyle style;  // the renderer's, borders and creases too
    SilhouetteOptions options;
    options.border_edges = style.border_edges;
    options.crease_angle_degrees = style.crease_angle_degrees;
    SilhouetteExtractor fresh(view.mesh(), view.topology(), view.face_normals(), options);
    return fresh.extract(r.viewer()).size();
  };
  EXPECT_EQ(r.silhouette_edge_count(), fresh_count());

  const BoundingBox box = bounding_box(devil);
  Array<glm::vec3> bent = devil.positions;
  for (glm::vec3& p : bent)
    p.y += 0.3f * box.diagonal() * std::sin(6.f * (p.x - box.min.x) / box.diagonal());
  Surface posing(devil);
  posing.set_positions(std::move(bent));
  view.adopt_pose(posing.copy_pose({}));
  r.update_pose();
  r.prepare_frame();
  EXPECT_GT(fresh_count(), 100u);
  EXPECT_EQ(r.silhouette_edge_count(), fresh_count());
}

}  // namespace
}  // namespace glint
