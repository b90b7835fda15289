// The renderer is equivariant under the model's units and placement: the teddy bear scaled from
// ×0.001 to ×1000 and moved far from the origin, framed the same way, draws the same projected
// highlight, the same halfway-vector highlight and the same silhouettes as at unit scale.
// Everything that places a highlight (projector centre and size, light position, eye) is scaled
// and moved with the model, so every image must match the unit-scale image up to rasterisation.

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

#include <gtest/gtest.h>

#include "glint/highlights/maximal_intensity.hpp"
#include "glint/highlights/projector.hpp"
#include "glint/io/mesh_io.hpp"
#include "glint/render/highlight_textures.hpp"

#include "image_compare.hpp"
#include "models.hpp"
#include "scene_fixture.hpp"

namespace glint::test {
namespace {

constexpr int kWidth = 256, kHeight = 256;

struct Placement {
  const char* name;
  double scale;
  glm::dvec3 offset;
};

void PrintTo(const Placement& p, std::ostream* os) {
  *os << p.name;
}

const Placement kPlacements[] = {
    {"x0_001", 0.001, {0, 0, 0}},
    {"x0_01", 0.01, {0, 0, 0}},
    {"x30", 30.0, {0, 0, 0}},
    {"x100", 100.0, {0, 0, 0}},
    {"x1000", 1000.0, {0, 0, 0}},
    {"far", 1.0, {10000, -5000, 2000}},
    {"cm_far", 100.0, {10000, -5000, 2000}},
    {"mm_far", 1000.0, {-40000, 25000, 90000}},
};

glm::vec3 place(const glm::vec3& p, const Placement& at) {
  return glm::vec3(at.scale * glm::dvec3(p) + at.offset);
}

TriangleMesh placed_mesh(const TriangleMesh& unit, const Placement& at) {
  TriangleMesh m = unit;
  for (glm::vec3& p : m.positions)
    p = place(p, at);
  return m;
}

ProjectorFrame placed_frame(ProjectorFrame f, const Placement& at) {
  f.center = place(f.center, at);
  f.size *= float(at.scale);
  f.depth_range *= float(at.scale);
  return f;
}

const TriangleMesh& bear() {
  static const TriangleMesh mesh = load_mesh(model_path("cgal/bear.off")).mesh;
  return mesh;
}

// What one placement draws: the projected layer's mask, the halfway-vector layer's mask and the
// plain toon image with silhouettes, for an orthographic view with a directional light and for
// a perspective eye with a point light.
struct Pictures {
  Image projected, halfway, outlines;
};

struct Lighting {
  bool perspective;
  glm::vec3 light;  // direction, or the point light's position at unit scale
  glm::vec3 eye;    // direction towards the viewer, or the eye at unit scale
};

Pictures draw(const Placement& at, const Lighting& lighting, const ProjectorFrame& unit_frame) {
  const Surface s(placed_mesh(bear(), at));
  const CurvatureField& c = s.curvature({});
  CameraSetup camera = CameraSetup::orthographic(lighting.eye);
  if (lighting.perspective) {
    camera.perspective = true;
    camera.vector = place(lighting.eye, at);
  }
  RenderedScene r(s, c, kWidth, kHeight, camera);
  r.scene.set_light(lighting.perspective ? Light::point(place(lighting.light, at))
                                         : Light::directional(lighting.light));
  Pictures out;
  const Image star = make_builtin_texture("star");
  RenderLayer projected;
  projected.projector = placed_frame(unit_frame, at);
  projected.texture = &star;
  r.scene.set_layers({&projected, 1});
  out.projected = r.render_mask();
  RenderLayer halfway;
  halfway.method = HighlightMethod::HalfwayVector;
  halfway.threshold = 0.95f;
  r.scene.set_layers({&halfway, 1});
  out.halfway = r.render_mask();
  r.scene.set_layers({});
  out.outlines = r.render();
  return out;
}

// Silhouette pixels: the outline colour (near black) on the light background.
Image outline_mask(const Image& image) {
  Image mask = make_image(image.width, image.height, 0, 0, 0, 255);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      const bool dark = p[0] < 60 && p[1] < 60 && p[2] < 60;
      std::uint8_t* q = mask.pixel(x, y);
      q[0] = q[1] = q[2] = dark ? 255 : 0;
    }
  return mask;
}

class UnitsAndPlacement : public ::testing::TestWithParam<Placement> {};

void expect_same_pictures(const Placement& at, const Lighting& lighting, const char* label) {
  // The unit-scale maximum and its projector; the placed scenes get it scaled and moved (the
  // core's own equivariance is tested with `glint probe` on placed meshes).
  const Surface unit(bear());
  const CurvatureField& uc = unit.curvature({});
  const Viewer viewer =
      lighting.perspective ? Viewer::perspective(lighting.eye) : Viewer::orthographic(lighting.eye);
  const Light light =
      lighting.perspective ? Light::point(lighting.light) : Light::directional(lighting.light);
  MaximaFinder finder;
  const auto& maxima = finder.find(unit, {light, viewer});
  ASSERT_FALSE(maxima.empty());
  ProjectorOptions options;
  options.radius = 0.05 * bounding_box(bear()).diagonal();
  // The broadest footprint, as `glint render` picks its first layer.
  ProjectorFrame frame;
  for (const IntensityMaximum& m : maxima) {
    const ProjectorFrame f = make_projector(m, uc, unit, options);
    if (std::min(f.size.x, f.size.y) > std::min(frame.size.x, frame.size.y) || &m == &maxima[0])
      frame = f;
  }

  const Pictures reference = draw({"unit", 1.0, {0, 0, 0}}, lighting, frame);
  const Pictures placed = draw(at, lighting, frame);
  const Image ref_outline = outline_mask(reference.outlines);
  const Image placed_outline = outline_mask(placed.outlines);
  ASSERT_GT(covered_pixels(reference.projected), 100u)
      << label << ": the unit-scale star is missing";
  ASSERT_GT(covered_pixels(reference.halfway), 100u) << label;
  ASSERT_GT(covered_pixels(ref_outline), 300u) << label;
  const double projected = intersection_over_union(placed.projected, reference.projected);
  const double halfway = intersection_over_union(placed.halfway, reference.halfway);
  const double outlines = intersection_over_union(placed_outline, ref_outline);
  std::cout << "[ IoU      ] " << at.name << " " << label << ": projected " << projected << " ("
            << covered_pixels(placed.projected) << " px), halfway " << halfway << ", outlines "
            << outlines << "\n";
  // Same triangles and the same interpolants: only rasterisation of the float positions
  // differs, a fraction of a pixel along the highlight's rim (about 1 % of a 20-pixel disc).
  // Silhouette lines are 1–2 pixels wide, so a sub-pixel shift costs them more.
  if (projected < 0.95 || halfway < 0.95 || outlines < 0.85) {
    const std::string stem = std::string("units-") + at.name + "-" + label;
    write_png(placed.projected, test_output_path(stem + "-projected.png"));
    write_png(reference.projected, test_output_path(stem + "-projected-unit.png"));
    write_png(placed.outlines, test_output_path(stem + "-outlines.png"));
  }
  EXPECT_GE(projected, 0.95) << label;
  EXPECT_GE(halfway, 0.95) << label;
  EXPECT_GE(outlines, 0.85) << label;
}

TEST_P(UnitsAndPlacement, OrthographicDirectionalLight) {
  expect_same_pictures(GetParam(), {false, {0.4f, 0.6f, 1.f}, {0.f, 0.f, 1.f}}, "ortho");
}

TEST_P(UnitsAndPlacement, PerspectivePointLight) {
  expect_same_pictures(GetParam(), {true, {1.5f, 2.f, 3.f}, {0.3f, 0.4f, 3.f}}, "perspective");
}

INSTANTIATE_TEST_SUITE_P(Bear, UnitsAndPlacement, ::testing::ValuesIn(kPlacements),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

}  // namespace
}  // namespace glint::test
