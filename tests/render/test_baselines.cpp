// Baseline images of the four methods on a real character (CGAL's teddy bear), compared with
// the images in tests/render/baselines. Each one was looked at when it was accepted.

#include <numbers>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include "glint/highlights/maximal_intensity.hpp"
#include "glint/highlights/projector.hpp"
#include "glint/io/mesh_io.hpp"
#include "glint/render/highlight_textures.hpp"

#include "image_compare.hpp"
#include "models.hpp"
#include "scene_fixture.hpp"

namespace glint::test {
namespace {

constexpr int kSize = 240;

class BearScene : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    surface_ = new Surface(load_mesh(model_path("cgal/bear.off")).mesh);
    surface_->curvature({});
  }
  static void TearDownTestSuite() {
    delete surface_;
    surface_ = nullptr;
  }

  // The bear seen from the front and a little above, key light from the upper right.
  struct Setup {
    RenderedScene scene;
    Illumination illumination;
    explicit Setup(int width)
        : scene(*surface_, surface_->curvature({}), width, kSize,
                CameraSetup::orthographic(glm::normalize(glm::vec3(0.15f, 0.25f, 1.f)))) {
      illumination = {Light::directional({0.5f, 0.7f, 1.f}), scene.scene.viewer()};
      scene.scene.set_light(illumination.light);
      scene.scene.set_ramp(builtin_ramp("three-band"));
      scene.scene.set_background({0.94f, 0.93f, 0.90f});
    }
  };

  std::vector<RenderLayer> projected(const Setup& setup, const Image& texture,
                                     const ProjectorOffsets& offsets = {}) {
    MaximaFinder finder;
    ProjectorBuilder builder(*surface_, surface_->curvature({}));
    ProjectorOptions options;
    options.radius = 0.05 * bounding_box(surface_->mesh()).diagonal();
    std::vector<RenderLayer> layers;
    for (const IntensityMaximum& m : finder.find(*surface_, setup.illumination)) {
      if (layers.size() == 3) break;
      RenderLayer layer;
      layer.projector = apply_offsets(builder.build(m, options), offsets);
      layer.texture = &texture;
      layer.color = {1.f, 0.98f, 0.9f};
      layers.push_back(layer);
    }
    return layers;
  }

  static RenderLayer halfway(const AnjyoParams& params) {
    RenderLayer layer;
    layer.method = HighlightMethod::HalfwayVector;
    layer.anjyo = params;
    layer.threshold = 0.93f;
    layer.color = {1.f, 0.98f, 0.9f};
    return layer;
  }

  static inline Surface* surface_ = nullptr;
};

TEST_F(BearScene, Toon) {
  Setup setup(kSize);
  EXPECT_TRUE(matches_baseline(setup.scene.render(), "bear-toon"));
}

TEST_F(BearScene, ToonWithoutSilhouettes) {
  Setup setup(kSize);
  SilhouetteStyle style;
  style.enabled = false;
  setup.scene.scene.set_silhouettes(style);
  EXPECT_TRUE(matches_baseline(setup.scene.render(), "bear-toon-no-lines"));
}

TEST_F(BearScene, ProjectedTextures) {
  for (const char* name : {"star", "sparkle", "split-2", "ring"}) {
    Setup setup(kSize);
    const Image texture = make_builtin_texture(name);
    const auto layers = projected(setup, texture);
    setup.scene.scene.set_layers(layers);
    EXPECT_TRUE(matches_baseline(setup.scene.render(), std::string("bear-projective-") + name));
  }
}

TEST_F(BearScene, ProjectedTextureWithArtistOffsets) {
  Setup setup(kSize);
  const Image texture = make_builtin_texture("streak");
  ProjectorOffsets offsets;
  offsets.translate_u = 0.3f;
  offsets.rotation = std::numbers::pi_v<float> / 6.f;
  offsets.scale_u = 1.8f;
  offsets.scale_v = 0.8f;
  setup.scene.scene.set_layers(projected(setup, texture, offsets));
  EXPECT_TRUE(matches_baseline(setup.scene.render(), "bear-projective-streak-offsets"));
}

TEST_F(BearScene, HalfwayVectorOperators) {
  struct Case {
    const char* name;
    AnjyoParams params;
  };
  std::vector<Case> cases(6);
  cases[0].name = "plain";
  cases[1].name = "translate";
  cases[1].params.translate_u = 0.2f;
  cases[1].params.translate_v = 0.1f;
  cases[2].name = "rotate-scale";
  cases[2].params.rotation = std::numbers::pi_v<float> / 4.f;
  cases[2].params.scale_u = 0.6f;
  cases[3].name = "scale";
  cases[3].params.scale_v = -0.8f;
  cases[4].name = "split";
  cases[4].params.split_u = 0.12f;
  cases[5].name = "square";
  cases[5].params.square_sigma = 0.7f;
  cases[5].params.square_n = 2;
  for (const Case& c : cases) {
    Setup setup(kSize);
    const RenderLayer layer = halfway(c.params);
    setup.scene.scene.set_layers({&layer, 1});
    EXPECT_TRUE(matches_baseline(setup.scene.render(), std::string("bear-anjyo-") + c.name));
  }
}

TEST_F(BearScene, CompareSideBySide) {
  // Two renderers in one window with one camera, as `glint render --method compare` draws it.
  Setup setup(2 * kSize);
  ToonRenderer right;
  right.set_surface(*surface_, surface_->curvature({}));
  right.set_light(setup.illumination.light);
  right.set_ramp(builtin_ramp("three-band"));
  right.set_background({0.94f, 0.93f, 0.90f});
  setup.scene.scene.renderer()->SetViewport(0, 0, 0.5, 1);
  right.renderer()->SetViewport(0.5, 0, 1, 1);
  right.renderer()->SetActiveCamera(setup.scene.scene.camera());
  setup.scene.window.add_renderer(right.renderer());
  const Image texture = make_builtin_texture("disc");
  const auto left_layers = projected(setup, texture);
  setup.scene.scene.set_layers(left_layers);
  const RenderLayer layer = halfway({});
  right.set_layers({&layer, 1});
  EXPECT_TRUE(matches_baseline(setup.scene.render(), "bear-compare"));
  // The mask pass of the same window: white highlights on black.
  setup.scene.scene.set_mask_mode(true);
  right.set_mask_mode(true);
  const Image mask = setup.scene.render();
  EXPECT_TRUE(matches_baseline(mask, "bear-compare-mask"));
}

}  // namespace
}  // namespace glint::test
