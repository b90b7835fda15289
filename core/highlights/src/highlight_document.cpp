#include "glint/highlights/highlight_document.hpp"

#include <algorithm>

namespace glint {

const char* to_string(HighlightMethod method) {
  return method == HighlightMethod::ProjectedTexture ? "projected-texture" : "halfway-vector";
}

const char* to_string(BlendMode blend) {
  switch (blend) {
    case BlendMode::Normal:
      return "normal";
    case BlendMode::Add:
      return "add";
    case BlendMode::Screen:
      return "screen";
  }
  return "normal";
}

const char* to_string(AnchorMode mode) {
  return mode == AnchorMode::Surface ? "surface" : "maximum";
}

Viewer viewer_of(const CameraState& camera) {
  if (camera.perspective) return Viewer::perspective(camera.position);
  return Viewer::orthographic(camera.position - camera.focal_point);
}

bool LayerKeys::empty() const {
  return count() == 0;
}

std::size_t LayerKeys::count() const {
  std::size_t n = color.size() + visible.size() + texture.size() + pin.size();
  for (const Track<double>& t : channels)
    n += t.size();
  return n;
}

bool HighlightDocument::animated() const {
  if (!light_keys.empty() || !camera_keys.empty() || !timeline.clip.empty()) return true;
  return std::any_of(layers.begin(), layers.end(),
                     [](const HighlightLayer& l) { return !l.keys.empty(); });
}

const HighlightLayer* find_layer(const HighlightDocument& document, std::uint32_t id) {
  for (const HighlightLayer& l : document.layers)
    if (l.id == id) return &l;
  return nullptr;
}

HighlightLayer* find_layer(HighlightDocument& document, std::uint32_t id) {
  for (HighlightLayer& l : document.layers)
    if (l.id == id) return &l;
  return nullptr;
}

std::uint32_t next_layer_id(const HighlightDocument& document) {
  std::uint32_t largest = 0;
  for (const HighlightLayer& l : document.layers)
    largest = std::max(largest, l.id);
  return largest + 1;
}

void assign_layer_ids(HighlightDocument& document) {
  std::uint32_t next = next_layer_id(document);
  for (HighlightLayer& l : document.layers)
    if (l.id == 0) l.id = next++;
}

}  // namespace glint
