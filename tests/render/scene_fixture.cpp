#include "scene_fixture.hpp"

namespace glint::test {

RenderedScene::RenderedScene(const Surface& surface, const CurvatureField& curvature, int w, int h,
                             const CameraSetup& camera)
    : width(w), height(h), window(w, h, "the render tests") {
  scene.set_surface(surface, curvature);
  window.add_renderer(scene.renderer());
  apply_camera(scene.renderer(), camera, bounding_box(surface.mesh()));
}

Image RenderedScene::render_mask() {
  scene.set_mask_mode(true);
  Image mask = window.render();
  scene.set_mask_mode(false);
  return mask;
}

}  // namespace glint::test
