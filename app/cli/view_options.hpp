#pragma once
// The light, camera and curvature options that `probe` and `render` share.

#include "glint/highlights/halfway.hpp"
#include "glint/highlights/projector.hpp"
#include "glint/mesh/curvature.hpp"

#include "arguments.hpp"
#ifdef GLINT_WITH_RENDER
#include "glint/render/camera_setup.hpp"
#endif

namespace glint::cli {

struct ViewOptions {
  Illumination illumination;
  std::optional<glm::vec3> target;
  CurvatureOptions curvature;              // the per-vertex field (default ball)
  ProjectorOptions projector;              // radius 0 until resolve_projector_radius()
  std::optional<double> projector_radius;  // --radius
#ifdef GLINT_WITH_RENDER
  CameraSetup camera;
#endif
};

// --size W,H of a rendered image: whole numbers in 16–8192; 960×720 without it.
struct ImageSize {
  int width = 960, height = 720;
};
ImageSize image_size_from(const Arguments& args);

// --light, --point-light, --view | --eye [--target], --sigma, --radius.
ViewOptions view_options_from(const Arguments& args);

// Projectors measure curvature at the highlight's scale: --radius, or by default a fraction of
// the model's size (kDefaultProjectorRadius × the bounding-box diagonal).
inline constexpr double kDefaultProjectorRadius = 0.05;
void resolve_projector_radius(ViewOptions& view, double bbox_diagonal);

}  // namespace glint::cli
