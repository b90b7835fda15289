#include "view_options.hpp"

#include <cmath>

#include <glm/geometric.hpp>

namespace glint::cli {

ViewOptions view_options_from(const Arguments& args) {
  ViewOptions o;
  const auto light = args.vector3("--light");
  if (!light) throw UsageError("--light", "is required (direction towards the light, X,Y,Z)");
  const auto view = args.vector3("--view");
  const auto eye = args.vector3("--eye");
  if (view.has_value() == eye.has_value())
    throw UsageError("--view", "give exactly one of --view X,Y,Z (orthographic) and --eye X,Y,Z");
  o.target = args.vector3("--target");
  if (o.target && !eye) throw UsageError("--target", "needs --eye");
  if (args.flag("--point-light")) {
    o.illumination.light = Light::point(*light);
  } else {
    if (!(glm::length(*light) > 0.f)) throw UsageError("--light", "direction must not be zero");
    o.illumination.light = Light::directional(*light);
  }
  if (view) {
    if (!(glm::length(*view) > 0.f)) throw UsageError("--view", "direction must not be zero");
    o.illumination.viewer = Viewer::orthographic(*view);
  } else {
    if (o.target && !(glm::length(*o.target - *eye) > 0.f))
      throw UsageError("--target", "must differ from --eye");
    o.illumination.viewer = Viewer::perspective(*eye);
  }
  if (const auto s = args.number("--sigma")) {
    if (!(*s > 0 && *s < 1)) throw UsageError("--sigma", "must lie between 0 and 1");
    o.projector.sigma = *s;
  }
  if (const auto r = args.number("--radius")) {
    if (!(*r > 0)) throw UsageError("--radius", "must be positive");
    o.projector_radius = *r;
  }
#ifdef GLINT_WITH_RENDER
  o.camera.perspective = eye.has_value();
  o.camera.vector = o.illumination.viewer.vector;
  o.camera.target = o.target;
  if (const auto up = args.vector3("--up")) {
    if (!(glm::length(*up) > 0.f)) throw UsageError("--up", "direction must not be zero");
    o.camera.up = *up;
  }
#endif
  return o;
}

void resolve_projector_radius(ViewOptions& view, double bbox_diagonal) {
  view.projector.radius = view.projector_radius.value_or(kDefaultProjectorRadius * bbox_diagonal);
}

ImageSize image_size_from(const Arguments& args) {
  ImageSize out;
  if (const auto size = args.numbers("--size", 2)) {
    if ((*size)[0] < 16 || (*size)[1] < 16 || (*size)[0] > 8192 || (*size)[1] > 8192
        || (*size)[0] != std::floor((*size)[0]) || (*size)[1] != std::floor((*size)[1]))
      throw UsageError("--size", "expected whole W,H between 16 and 8192");
    out.width = int((*size)[0]);
    out.height = int((*size)[1]);
  }
  return out;
}

}  // namespace glint::cli
