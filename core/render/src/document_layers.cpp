#include "glint/render/document_layers.hpp"

namespace glint {

DocumentLayers document_layers(const HighlightDocument& d, std::vector<SolvedLayer>& solved,
                               const TextureLookup& textures) {
  bool any_solo = false;
  for (const HighlightLayer& l : d.layers)
    any_solo = any_solo || (l.solo && l.visible);
  DocumentLayers out;
  for (std::size_t i = 0; i < d.layers.size(); ++i) {
    const HighlightLayer& l = d.layers[i];
    if (!l.visible || (any_solo && !l.solo)) continue;
    RenderLayer r;
    r.method = l.method;
    r.color = l.color;
    r.intensity = l.intensity;
    r.blend = l.blend;
    if (l.method == HighlightMethod::ProjectedTexture) {
      if (i >= solved.size() || !solved[i].found) continue;  // no maximum in the region
      const TextureRef texture = textures(l.texture);
      r.texture = texture.image;
      r.texture_version = texture.version;
      if (r.texture)
        solved[i].frame = fit_texture_aspect(solved[i].frame, r.texture->width, r.texture->height);
      r.projector = solved[i].frame;
    } else {
      r.anjyo = l.anjyo;
      r.threshold = l.threshold;
      r.softness = l.softness;
      r.region = &l.region;
    }
    if (int(out.layers.size()) == kMaxRenderLayers) {
      ++out.not_drawn;
      continue;
    }
    out.layers.push_back(r);
  }
  return out;
}

}  // namespace glint
