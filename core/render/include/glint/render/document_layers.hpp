#pragma once
// One frame of a highlight document as renderer layers: the layers it draws (visible, and only
// solo layers when any is solo), each projected layer at its solved frame fitted to its
// texture's aspect, the halfway-vector layers with their operators and region. The one mapping
// Studio's views and `glint render --sidecar` share.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "glint/highlights/highlight_solver.hpp"
#include "glint/render/render_layer.hpp"

namespace glint {

// The texture a layer names (builtin:NAME or a file), with a version that changes when its
// pixels do; a null image draws the default disc.
struct TextureRef {
  const Image* image = nullptr;
  std::uint64_t version = 0;
};
using TextureLookup = std::function<TextureRef(const std::string& id)>;

struct DocumentLayers {
  std::vector<RenderLayer> layers;  // at most kMaxRenderLayers
  int not_drawn = 0;                // drawable layers beyond kMaxRenderLayers
};

// `document` is the still document of the frame (document_at_frame) and must outlive the
// layers (halfway-vector layers point at its regions); `solved` has one entry per document
// layer and receives the texture-fitted frames (the gizmo shows what the texture is drawn with).
DocumentLayers document_layers(const HighlightDocument& document, std::vector<SolvedLayer>& solved,
                               const TextureLookup& textures);

}  // namespace glint
