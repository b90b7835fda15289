#include "glint/shot/document_at_frame.hpp"

#include <glm/geometric.hpp>

#include "glint/shot/document_channels.hpp"

namespace glint {

namespace {

// The keyed channels of one layer at a frame, written into `layer`.
void evaluate_layer(const HighlightLayer& keyed, double frame, HighlightLayer& layer) {
  const LayerKeys& keys = keyed.keys;
  for (const LayerChannelInfo& c : layer_channels()) {
    const Track<double>& track = keys[c.channel];
    if (track.empty()) continue;
    float& value = c.field(layer);
    value = float(c.from_file(evaluate_scalar(track, frame, c.to_file(value), c.angle ? 360 : 0)));
  }
  if (!keys.color.empty())
    layer.color = glm::vec3(
        glm::clamp(evaluate_components(keys.color, frame, glm::dvec3(layer.color)), 0.0, 1.0));
  layer.visible = evaluate_stepped(keys.visible, frame, keyed.visible);
  if (!keys.pin.empty()) {
    // The earlier key's point and the way to the next one; the solver blends their positions on
    // the mesh (a surface path needs the surface).
    const TrackPosition at = locate(keys.pin, frame);
    layer.anchor = keys.pin[at.key].value;
    layer.pin_segment.reset();
    if (at.between) {
      const Key<SurfacePoint>& k = keys.pin[at.key];
      const Interpolation how =
          k.interpolation == Interpolation::Smooth ? Interpolation::Ease : k.interpolation;
      layer.pin_segment = PinSegment{keys.pin[at.key + 1].value, float(eased(how, at.t))};
    }
  }
  if (!keys.texture.empty()) layer.texture = evaluate_stepped(keys.texture, frame, keyed.texture);
}

}  // namespace

HighlightDocument document_at_frame(const HighlightDocument& document, double frame) {
  HighlightDocument out = document;
  out.light_keys.clear();
  out.camera_keys.clear();
  if (!document.light_keys.empty()) {
    const glm::dvec3 v(document.light.vector);
    out.light.vector = glm::vec3(document.light.kind == Light::Kind::Directional
                                     ? evaluate_direction(document.light_keys, frame, v)
                                     : evaluate_components(document.light_keys, frame, v));
  }
  if (!document.camera_keys.empty())
    apply_orbit(evaluate_orbit(document.camera_keys, frame, orbit_of(document.camera)), out.camera);
  for (std::size_t i = 0; i < document.layers.size(); ++i) {
    HighlightLayer& layer = out.layers[i];
    evaluate_layer(document.layers[i], frame, layer);
    layer.keys = {};
  }
  return out;
}

}  // namespace glint
