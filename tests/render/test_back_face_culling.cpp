// Back faces of a closed surface are culled while the eye is outside it (on a dense mesh llvmpipe
// then skips half the triangles). From outside, every line of sight meets a front face of a
// closed, outward surface before any back face, so the picture is the one drawn with every
// face, except where a back face showed through at the rim: there culling leaves the front
// face. Open surfaces, and cameras inside or cutting a closed one, draw every face as before.

#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <vtkCamera.h>

#include "glint/io/mesh_io.hpp"

#include "image_compare.hpp"
#include "models.hpp"
#include "scene_fixture.hpp"
#include "shapes.hpp"

namespace glint::test {
namespace {

constexpr int kSize = 240;

// Pixels of [x0, x1) × [y0, y1), every `step`-th in each direction, that are not black (the
// background these tests set) within the comparison's tolerance of 16.
int drawn_pixels(const Image& image, int x0, int y0, int x1, int y1, int step = 1) {
  int drawn = 0;
  for (int y = y0; y < y1; y += step)
    for (int x = x0; x < x1; x += step) {
      const std::uint8_t* p = image.pixel(x, y);
      drawn += p[0] > 16 || p[1] > 16 || p[2] > 16 ? 1 : 0;
    }
  return drawn;
}

struct View {
  const char* name;
  CameraSetup camera;
};

// Two orthographic views and an eye close to the model (just outside its box).
std::vector<View> views(const BoundingBox& box) {
  CameraSetup front = CameraSetup::orthographic({0.2f, 0.3f, 1.f});
  CameraSetup below = CameraSetup::orthographic({0.1f, -1.f, 0.3f});
  CameraSetup close;
  close.perspective = true;
  close.vector = 0.5f * (box.min + box.max)
                 + 0.9f * box.diagonal() * glm::normalize(glm::vec3(-0.6f, 0.4f, 1.1f));
  return {{"front", front}, {"below", below}, {"close perspective", close}};
}

class ClosedModels : public ::testing::TestWithParam<const char*> {};

// Without silhouettes the depth test alone decides, and from outside a front face is always
// nearer than any back face on the same line of sight: the pictures are the same. With them,
// the surface steps back by its depth slope so that the lines' inner half stays in front, and
// where a back face is less steep than the front face before it (at the rim, in thin parts) it
// stepped in front of it in specks, which culling removes.
TEST_P(ClosedModels, LookAsWithEveryFaceDrawn) {
  const Surface s(load_mesh(model_path(GetParam())).mesh);
  ASSERT_EQ(s.topology().boundary_edges, 0u) << "a closed model";
  for (const View& view : views(bounding_box(s.mesh()))) {
    SCOPED_TRACE(view.name);
    RenderedScene r(s, s.curvature({}), kSize, kSize, view.camera);
    r.scene.set_light(Light::directional({0.5f, 0.7f, 1.f}));
    for (const bool lines : {false, true}) {
      SCOPED_TRACE(lines ? "silhouettes" : "no silhouettes");
      SilhouetteStyle style;
      style.enabled = lines;
      r.scene.set_silhouettes(style);
      r.scene.set_back_face_culling(true);
      const Image culled = r.render();
      EXPECT_TRUE(r.scene.culls_back_faces());
      r.scene.set_back_face_culling(false);
      const Image every_face = r.render();
      EXPECT_FALSE(r.scene.culls_back_faces());
      const std::size_t different = compare_images(culled, every_face, 16).failing_pixels;
      // Without lines a pixel or two may tie (VTK's own coincident-topology offset of one
      // slope); with them, specks of at most a fifth of a percent.
      EXPECT_LE(different, std::size_t(lines ? kSize * kSize / 500 : kSize * kSize / 10000))
          << different << " pixels differ";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(RealModels, ClosedModels,
                         ::testing::Values("cgal/bear.off", "cgal/bunny00.off", "cgal/cow.off",
                                           "cgal/armadillo.off"),
                         [](const ::testing::TestParamInfo<const char*>& param) {
                           std::string name = param.param;
                           name = name.substr(name.find('/') + 1);
                           return name.substr(0, name.find('.'));
                         });

// An icosphere with its top cap cut away, seen from above: the inside shows through the hole.
TEST(BackFaceCulling, AnOpenSurfaceShowsItsInside) {
  TriangleMesh sphere = make_icosphere(4);
  TriangleMesh open;
  open.positions = sphere.positions;
  for (const glm::uvec3& t : sphere.triangles)
    if (sphere.positions[t.x].y + sphere.positions[t.y].y + sphere.positions[t.z].y < 3 * 0.5f)
      open.triangles.push_back(t);
  const Surface s(std::move(open));
  ASSERT_GT(s.topology().boundary_edges, 0u);
  RenderedScene r(s, s.curvature({}), kSize, kSize, CameraSetup::orthographic({0.f, 1.f, 0.2f}));
  r.scene.set_light(Light::directional({0.f, 1.f, 0.3f}));
  r.scene.set_background({0.f, 0.f, 0.f});
  r.scene.set_back_face_culling(true);
  const Image image = r.render();
  EXPECT_FALSE(r.scene.culls_back_faces());
  // The middle of the picture looks into the hole onto the inside of the bowl, not through it.
  const int c = kSize / 2;
  EXPECT_EQ(drawn_pixels(image, c - 10, c - 10, c + 10, c + 10), 400)
      << "the inside is drawn where the hole is";
}

// The eye inside a closed sphere: every face it sees is a back face, and all are drawn.
TEST(BackFaceCulling, ACameraInsideAClosedSurfaceSeesItsInside) {
  const Surface s(make_icosphere(4, 10.0));
  CameraSetup inside;
  inside.perspective = true;
  inside.vector = glm::vec3(0.f, 0.f, 1.f);
  RenderedScene r(s, s.curvature({}), kSize, kSize, inside);
  vtkCamera* camera = r.scene.camera();
  camera->SetPosition(0.0, 0.0, 2.0);
  camera->SetFocalPoint(0.0, 0.0, -5.0);
  r.scene.set_light(Light::directional({0.f, 0.f, 1.f}));
  r.scene.set_background({0.f, 0.f, 0.f});
  r.scene.set_back_face_culling(true);
  const Image image = r.render();
  EXPECT_FALSE(r.scene.culls_back_faces());
  EXPECT_EQ(drawn_pixels(image, 0, 0, kSize, kSize, 4), (kSize / 4) * (kSize / 4))
      << "the sphere's inside fills the view";
  // Backed out until the sphere lies wholly beyond the near plane, it is culled again.
  camera->SetPosition(0.0, 0.0, 60.0);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  r.render();
  EXPECT_TRUE(r.scene.culls_back_faces());
}

}  // namespace
}  // namespace glint::test
