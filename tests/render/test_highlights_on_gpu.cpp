// The shaders against their CPU definitions: the projected highlight lands where the core puts
// the maximum, and the halfway-vector highlight covers the same pixels as the CPU reference
// (anjyo_halfway() evaluated per pixel by a reference rasterizer) to IoU ≥ 0.98.

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include "glint/highlights/halfway.hpp"
#include "glint/highlights/maximal_intensity.hpp"
#include "glint/highlights/projector.hpp"
#include "glint/highlights/toon_ramp.hpp"
#include "glint/render/highlight_textures.hpp"

#include "image_compare.hpp"
#include "scene_fixture.hpp"
#include "shapes.hpp"

namespace glint::test {
namespace {

constexpr int kSize = 256;

// The position and the (unit) interpolated normal at barycentrics b of face f, as the
// rasterizer interpolates them.
struct SurfaceSample {
  glm::vec3 position, normal;
};
SurfaceSample sample_at(const Surface& s, Index f, const glm::dvec3& b) {
  const TriangleMesh& m = s.mesh();
  const glm::uvec3 t = m.triangles[f];
  glm::vec3 p(0.f), n(0.f);
  for (int k = 0; k < 3; ++k) {
    p += float(b[k]) * m.positions[t[k]];
    n += float(b[k]) * s.vertex_normals()[t[k]];
  }
  return {p, glm::normalize(n)};
}

TEST(ProjectedHighlight, LandsOnTheMaximalIntensityPoint) {
  const Surface s(make_icosphere(5, 1.0));
  const CurvatureField& c = s.curvature({});
  for (const glm::vec3 light :
       {glm::vec3(0.3f, 0.4f, 1.f), glm::vec3(-0.6f, 0.2f, 0.8f), glm::vec3(0.1f, -0.7f, 0.6f)}) {
    SCOPED_TRACE(testing::Message() << "light " << light.x << "," << light.y << "," << light.z);
    RenderedScene r(s, c, kSize, kSize, CameraSetup::orthographic({0, 0, 1}));
    const Illumination il{Light::directional(light), r.scene.viewer()};
    r.scene.set_light(il.light);
    MaximaFinder finder;
    const auto& maxima = finder.find(s, il);
    ASSERT_EQ(maxima.size(), 1u);
    ProjectorOptions options;
    options.radius = 0.1;  // a disc of about 0.2 R
    RenderLayer layer;
    layer.projector = make_projector(maxima[0], c, s, options);
    const Image disc = make_builtin_texture("disc");
    layer.texture = &disc;
    r.scene.set_layers({&layer, 1});
    const Image mask = r.render_mask();
    const glm::dvec3 at = r.raster().to_window(maxima[0].position);
    const int px = int(at.x), py = kSize - 1 - int(at.y);
    EXPECT_TRUE(covered(mask, px, py)) << "p_max projects to " << px << "," << py;
    double sx = 0, sy = 0, n = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x)
        if (covered(mask, x, y)) {
          sx += x + 0.5;
          sy += kSize - y - 0.5;
          ++n;
        }
    ASSERT_GT(n, 50.0);
    // The disc sits on a cap curving away from the camera; its centroid stays within 2 pixels.
    EXPECT_NEAR(sx / n, at.x, 2.0);
    EXPECT_NEAR(sy / n, at.y, 2.0);
  }
}

// A unit sphere seen along z under a directional light, and its one intensity maximum.
struct LitSphere {
  Surface surface{make_icosphere(5, 1.0)};
  const CurvatureField& curvature = surface.curvature({});
  RenderedScene r{surface, curvature, kSize, kSize, CameraSetup::orthographic({0, 0, 1})};
  Illumination illumination;
  std::vector<IntensityMaximum> maxima;

  explicit LitSphere(const glm::vec3& towards_light)
      : illumination{Light::directional(towards_light), r.scene.viewer()} {
    r.scene.set_light(illumination.light);
    MaximaFinder finder;
    maxima = finder.find(surface, illumination);
  }
  ProjectorFrame projector(const ProjectorOptions& options) const {
    return make_projector(maxima.at(0), curvature, surface, options);
  }
  // The coverage mask of one layer with a fully opaque texture at the maximum's projector.
  Image opaque_mask(const ProjectorOptions& options, RenderLayer& layer) {
    static const Image opaque = make_image(64, 64, 255, 255, 255, 255);
    layer.projector = projector(options);
    layer.texture = &opaque;
    r.scene.set_layers({&layer, 1});
    return r.render_mask();
  }
};

// An opaque texture (a painted highlight filled to its edges) covers exactly the projector's
// footprint: outside [0,1]² the sampler answers with a transparent border, never the edge texels.
TEST(ProjectedHighlight, OpaqueTextureCoversOnlyItsFootprint) {
  LitSphere sphere({0.3f, 0.4f, 1.f});
  ASSERT_EQ(sphere.maxima.size(), 1u);
  const Surface& s = sphere.surface;
  RenderedScene& r = sphere.r;
  ProjectorOptions options;
  options.radius = 0.15;
  RenderLayer layer;
  const Image gpu = sphere.opaque_mask(options, layer);
  const TriangleMesh& m = s.mesh();
  const Image cpu = rasterize_mask(m, r.raster(), [&](Index f, const glm::dvec3& b) {
    const SurfaceSample at = sample_at(s, f, b);
    return projector_covers(layer.projector, at.position, at.normal);
  });
  std::size_t lit = 0, lit_gpu = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      lit += covered(cpu, x, y);
      lit_gpu += covered(gpu, x, y);
    }
  EXPECT_GT(lit, 200u);
  EXPECT_LT(lit_gpu, std::size_t(kSize * kSize / 8))
      << "the texture's edge smeared over the sphere";
  // Only the footprint's one-pixel rim may differ (linear filtering against the border).
  EXPECT_GE(intersection_over_union(gpu, cpu), 0.95);
}

// A projected highlight near the terminator is cut where the toon ramp's shadow band begins
// (N·L = shadow_band_end()), as the ramp's own band edge is: with light from the side, a large
// opaque projector on a sphere reaches far across it, and nothing of it may show in the shadow.
TEST(ProjectedHighlight, StopsWhereTheShadowBandBegins) {
  const glm::vec3 towards_light = glm::normalize(glm::vec3(1.f, 0.f, 0.1f));
  LitSphere sphere(towards_light);
  ASSERT_EQ(sphere.maxima.size(), 1u);
  const Surface& s = sphere.surface;
  RenderedScene& r = sphere.r;
  const ToonRamp ramp = builtin_ramp("two-band");
  r.scene.set_ramp(ramp);
  const float band_end = shadow_band_end(ramp);
  ASSERT_GT(band_end, 0.1f);
  ProjectorOptions options;
  options.sigma = 0.6;   // a wide footprint (its edge where N·N_max = 0.6, 53° out) ...
  options.radius = 0.8;  // ... that reaches from N = H (47° from the light) past the band edge
  RenderLayer layer;
  const Image gpu = sphere.opaque_mask(options, layer);
  const TriangleMesh& m = s.mesh();
  // Where the footprint lies in the shadow band (away from the edge by a margin of N·L that
  // is more than a pixel at this size), and where it lies in the lit band.
  auto footprint_where = [&](auto condition) {
    return rasterize_mask(m, r.raster(), [&](Index f, const glm::dvec3& b) {
      const SurfaceSample at = sample_at(s, f, b);
      return projector_covers(layer.projector, at.position, at.normal)
             && condition(glm::dot(at.normal, towards_light));
    });
  };
  const Image shadowed = footprint_where([&](float nl) { return nl < band_end - 0.03f; });
  const Image lit = footprint_where([&](float nl) { return nl > band_end + 0.03f; });
  std::size_t in_shadow = 0, shown_in_shadow = 0, in_light = 0, shown_in_light = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      in_shadow += covered(shadowed, x, y);
      shown_in_shadow += covered(shadowed, x, y) && covered(gpu, x, y);
      in_light += covered(lit, x, y);
      shown_in_light += covered(lit, x, y) && covered(gpu, x, y);
    }
  ASSERT_GT(in_shadow, 300u) << "the projector does not reach the shadow: no test";
  EXPECT_EQ(shown_in_shadow, 0u);
  EXPECT_GT(in_light, 300u);
  EXPECT_GE(double(shown_in_light), 0.99 * double(in_light));  // the lit part is all there
}

// A wide or tall texture keeps its aspect in the footprint: on a sphere lit and seen head-on the
// automatic footprint is square, so an opaque 2:1 texture covers a 2:1 patch and a 1:2 one a
// 1:2 patch, both as wide (or tall) as the square one.
TEST(ProjectedHighlight, KeepsTheTexturesAspect) {
  LitSphere sphere({0.f, 0.f, 1.f});
  ASSERT_EQ(sphere.maxima.size(), 1u);
  RenderedScene& r = sphere.r;
  ProjectorOptions options;
  options.radius = 0.5;  // s = (2/κ)√(1 − σ²) ≈ 0.87: about 60 pixels
  ProjectorFrame automatic = sphere.projector(options);
  ASSERT_NEAR(automatic.size.x, automatic.size.y, 0.02 * automatic.size.x);
  // e_min is any tangent direction on a sphere: turn the frame to the screen's axes to read
  // its sides off the image.
  automatic.right = {1, 0, 0};
  automatic.up = {0, 1, 0};
  auto extent = [&](int width, int height) {
    const Image texture = make_image(width, height, 255, 255, 255, 255);
    RenderLayer layer;
    layer.projector = fit_texture_aspect(automatic, width, height);
    layer.texture = &texture;
    r.scene.set_layers({&layer, 1});
    const Image mask = r.render_mask();
    int x0 = kSize, x1 = -1, y0 = kSize, y1 = -1;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x)
        if (covered(mask, x, y)) {
          x0 = std::min(x0, x), x1 = std::max(x1, x);
          y0 = std::min(y0, y), y1 = std::max(y1, y);
        }
    return glm::dvec2(x1 - x0 + 1, y1 - y0 + 1);
  };
  const glm::dvec2 square = extent(64, 64), wide = extent(128, 64), tall = extent(64, 128);
  // Projector and camera both look along −z: the footprint reaches the image undistorted, to
  // a pixel at each edge.
  ASSERT_GT(square.x, 50.0);
  EXPECT_NEAR(square.x / square.y, 1.0, 2.0 / square.y);
  EXPECT_NEAR(wide.x / wide.y, 2.0, 4.0 / wide.y);
  EXPECT_NEAR(tall.x / tall.y, 0.5, 1.0 / tall.y);
  EXPECT_NEAR(wide.x, square.x, 1.0);  // the longer side spans the footprint
  EXPECT_NEAR(tall.y, square.y, 1.0);
}

// A texture larger than the renderer draws (kMaxDisplayTextureSide) is drawn from its reduced
// copy: a 4096² disc covers the pixels the same disc at 1024² covers.
TEST(ProjectedHighlight, ALargeTextureDrawsLikeASmallOne) {
  LitSphere sphere({0.2f, 0.1f, 1.f});
  ASSERT_EQ(sphere.maxima.size(), 1u);
  RenderedScene& r = sphere.r;
  ProjectorOptions options;
  options.radius = 0.4;
  RenderLayer layer;
  layer.projector = sphere.projector(options);
  auto draw = [&](const Image& texture) {
    layer.texture = &texture;
    r.scene.set_layers({&layer, 1});
    return r.render_mask();
  };
  const Image large = draw(make_builtin_texture("disc", 2 * kMaxDisplayTextureSide));
  const Image small = draw(make_builtin_texture("disc", 1024));
  EXPECT_GT(covered_pixels(small), 500u);
  EXPECT_GE(intersection_over_union(large, small), 0.99);
}

// Each blend mode at the highlight's centre (texture alpha 1) against its formula, with the toon
// colour under it taken from the same pixel rendered without the layer.
TEST(ProjectedHighlight, BlendModesFollowTheirFormulas) {
  const Surface s(make_icosphere(5, 1.0));
  const CurvatureField& c = s.curvature({});
  RenderedScene r(s, c, kSize, kSize, CameraSetup::orthographic({0, 0, 1}));
  const Illumination il{Light::directional({0.3f, 0.4f, 1.f}), r.scene.viewer()};
  r.scene.set_light(il.light);
  r.scene.set_silhouettes(SilhouetteStyle{false});
  MaximaFinder finder;
  const auto& maxima = finder.find(s, il);
  ASSERT_EQ(maxima.size(), 1u);
  ProjectorOptions options;
  options.radius = 0.15;
  const Image disc = make_builtin_texture("disc");
  RenderLayer layer;
  layer.projector = make_projector(maxima[0], c, s, options);
  layer.texture = &disc;
  layer.color = {0.2f, 0.5f, 0.9f};
  layer.intensity = 0.6f;
  const glm::dvec3 at = r.raster().to_window(maxima[0].position);
  const int px = int(at.x), py = kSize - 1 - int(at.y);
  r.scene.set_layers({});
  const Image base_image = r.render();
  const std::uint8_t* base_pixel = base_image.pixel(px, py);
  const glm::vec3 base(base_pixel[0] / 255.f, base_pixel[1] / 255.f, base_pixel[2] / 255.f);
  const glm::vec3 col = layer.color;
  const float a = layer.intensity;
  const struct {
    BlendMode mode;
    glm::vec3 expected;
  } cases[] = {
      {BlendMode::Normal, base + (col - base) * a},
      {BlendMode::Add, glm::min(base + col * a, glm::vec3(1.f))},
      {BlendMode::Screen, glm::vec3(1.f) - (glm::vec3(1.f) - base) * (glm::vec3(1.f) - col * a)}};
  for (const auto& k : cases) {
    SCOPED_TRACE(to_string(k.mode));
    layer.blend = k.mode;
    r.scene.set_layers({&layer, 1});
    const Image image = r.render();
    for (int ch = 0; ch < 3; ++ch)  // 8-bit output of both renders: two steps of rounding
      EXPECT_NEAR(image.pixel(px, py)[ch] / 255.0, k.expected[ch], 2.5 / 255.0) << "channel " << ch;
  }
}

struct OperatorCase {
  const char* name;
  AnjyoParams params;
};

void PrintTo(const OperatorCase& c, std::ostream* os) {
  *os << c.name;
}

AnjyoParams make(float tu, float tv, float rot_deg, float su, float sv, float gu, float gv,
                 float sq, int n) {
  AnjyoParams p;
  p.translate_u = tu;
  p.translate_v = tv;
  p.rotation = rot_deg * std::numbers::pi_v<float> / 180.f;
  p.scale_u = su;
  p.scale_v = sv;
  p.split_u = gu;
  p.split_v = gv;
  p.square_sigma = sq;
  p.square_n = n;
  return p;
}

const OperatorCase kOperators[] = {
    {"plain", make(0, 0, 0, 0, 0, 0, 0, 0, 1)},
    {"translate", make(0.15f, -0.1f, 0, 0, 0, 0, 0, 0, 1)},
    {"rotate_and_scale", make(0, 0, 35, 0.6f, -0.4f, 0, 0, 0, 1)},
    {"scale", make(0, 0, 0, 0.7f, 0, 0, 0, 0, 1)},
    {"split", make(0, 0, 0, 0, 0, 0.12f, 0.06f, 0, 1)},
    {"square", make(0, 0, 0, 0, 0, 0, 0, 0.6f, 2)},
    {"all_together", make(0.05f, 0.05f, 20, 0.4f, 0.2f, 0.08f, 0.04f, 0.5f, 1)},
};

// One halfway-vector layer rendered on the GPU and evaluated on the CPU.
double gpu_cpu_iou(const Surface& s, const CurvatureField& c, const Array<glm::vec3>* tangents,
                   const AnjyoParams& params, const std::string& name) {
  RenderedScene r(s, c, kSize, kSize,
                  CameraSetup::orthographic(glm::normalize(glm::vec3(0.2f, 0.3f, 1.f))));
  const Light light = Light::directional({0.5f, 0.6f, 1.f});
  r.scene.set_light(light);
  if (tangents) r.scene.set_tangents(*tangents);
  RenderLayer layer;
  layer.method = HighlightMethod::HalfwayVector;
  layer.anjyo = params;
  layer.threshold = 0.93f;
  r.scene.set_layers({&layer, 1});
  const Image gpu = r.render_mask();

  const Illumination il{light, r.scene.viewer()};
  double dop[3], up[3];
  r.scene.camera()->GetDirectionOfProjection(dop);
  r.scene.camera()->GetViewUp(up);
  const glm::vec3 camera_right =
      glm::normalize(glm::cross(glm::vec3(dop[0], dop[1], dop[2]), glm::vec3(up[0], up[1], up[2])));
  const TriangleMesh& m = s.mesh();
  const Array<glm::vec3>& directions = r.scene.tangent_directions();
  auto direction = [&](Index v) { return directions[v]; };
  const Image cpu = rasterize_mask(m, r.raster(), [&](Index f, const glm::dvec3& b) {
    const glm::uvec3 t = m.triangles[f];
    glm::vec3 p(0.f), n(0.f), tangent(0.f);
    SymmetricTensor tensor;
    for (int k = 0; k < 3; ++k) {
      const float w = float(b[k]);
      p += w * m.positions[t[k]];
      n += w * s.vertex_normals()[t[k]];
      tangent += w * direction(t[k]);
      const SymmetricTensor d = direction_tensor(direction(t[k]));
      tensor.xx += w * d.xx, tensor.xy += w * d.xy, tensor.xz += w * d.xz;
      tensor.yy += w * d.yy, tensor.yz += w * d.yz, tensor.zz += w * d.zz;
    }
    n = glm::normalize(n);
    const TangentFrame frame =
        tangent_frame_from_tensor(tensor, n, tangents ? tangent : camera_right);
    const glm::vec3 h = anjyo_halfway(halfway_vector(il, p), n, frame, params);
    return anjyo_coverage(n, h, layer.threshold) > 0.5f;
  });
  const double iou = intersection_over_union(gpu, cpu);
  std::size_t lit = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x)
      lit += covered(cpu, x, y);
  // A real highlight: neither empty nor the whole object (which would make the IoU trivial).
  EXPECT_GT(lit, 200u) << name;
  EXPECT_LT(lit, std::size_t(kSize * kSize / 4)) << name;
  std::cout << "[ IoU      ] " << name << ": " << iou << " over " << lit << " lit pixels\n";
  if (iou < 0.98) {
    write_png(gpu, test_output_path("anjyo-" + name + "-gpu.png"));
    write_png(cpu, test_output_path("anjyo-" + name + "-cpu.png"));
  }
  return iou;
}

// A halfway-vector layer lights its region's faces only: the left half of a sphere's faces,
// with a highlight wide enough to cover both halves, against the CPU reference restricted to
// the same faces.
TEST(HalfwayVectorLayer, LightsOnlyItsRegion) {
  const Surface s(make_icosphere(5, 1.0));
  RenderedScene r(s, s.curvature({}), kSize, kSize, CameraSetup::orthographic({0, 0, 1}));
  const Light light = Light::directional({0.f, 0.f, 1.f});
  r.scene.set_light(light);
  const TriangleMesh& m = s.mesh();
  LayerRegion left;
  left.kind = LayerRegion::Kind::Faces;
  for (std::uint32_t f = 0; f < m.face_count(); ++f) {
    const glm::uvec3 t = m.triangles[f];
    if (m.positions[t[0]].x + m.positions[t[1]].x + m.positions[t[2]].x < 0.f)
      left.faces.push_back(f);
  }
  RenderLayer layer;
  layer.method = HighlightMethod::HalfwayVector;
  layer.threshold = 0.8f;
  layer.region = &left;
  r.scene.set_layers({&layer, 1});
  const Image gpu = r.render_mask();
  const Illumination il{light, r.scene.viewer()};
  auto in_left = [&](Index f) {
    return std::binary_search(left.faces.begin(), left.faces.end(), f);
  };
  auto reference = [&](bool with_region) {
    return rasterize_mask(m, r.raster(), [&](Index f, const glm::dvec3& b) {
      const SurfaceSample at = sample_at(s, f, b);
      const bool lit = glm::dot(at.normal, halfway_vector(il, at.position)) > layer.threshold;
      return lit && (!with_region || in_left(f));
    });
  };
  const Image cpu = reference(true), whole = reference(false);
  EXPECT_GT(covered_pixels(whole), 2 * covered_pixels(cpu) - 200) << "the spot spans both halves";
  EXPECT_GT(covered_pixels(cpu), 1000u);
  EXPECT_GE(intersection_over_union(gpu, cpu), 0.98);
  // Without the region the whole spot is back.
  layer.region = nullptr;
  r.scene.set_layers({&layer, 1});
  EXPECT_GE(intersection_over_union(r.render_mask(), whole), 0.98);
}

class AnjyoOnGpu : public ::testing::TestWithParam<OperatorCase> {};

TEST_P(AnjyoOnGpu, SphereWithUvTangentsMatchesTheCpuReference) {
  const Surface s(make_icosphere(5, 1.0));
  // Tangents of circles around the x axis: the poles sit on the silhouette of this view.
  Array<glm::vec3> tangents(s.mesh().vertex_count());
  for (std::size_t v = 0; v < tangents.size(); ++v)
    tangents[v] =
        glm::normalize(glm::cross(glm::vec3(1, 0, 0), s.mesh().positions[v]) + glm::vec3(1e-9f));
  EXPECT_GE(gpu_cpu_iou(s, s.curvature({}), &tangents, GetParam().params,
                        std::string("sphere-") + GetParam().name),
            0.98);
}

TEST_P(AnjyoOnGpu, TorusWithPrincipalDirectionsMatchesTheCpuReference) {
  const Surface s(make_torus(3, 1, 192, 64));
  CurvatureOptions c;
  c.radius = 0.25;
  EXPECT_GE(gpu_cpu_iou(s, s.curvature(c), nullptr, GetParam().params,
                        std::string("torus-") + GetParam().name),
            0.98);
}

INSTANTIATE_TEST_SUITE_P(Operators, AnjyoOnGpu, ::testing::ValuesIn(kOperators),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

}  // namespace
}  // namespace glint::test
