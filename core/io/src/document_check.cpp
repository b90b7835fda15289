#include "glint/io/document_check.hpp"

#include <algorithm>

#include "glint/character/clip_poses.hpp"

namespace glint {

std::vector<DocumentWarning> check_document_fits_model(const HighlightDocument& document,
                                                       std::size_t face_count,
                                                       std::size_t component_count,
                                                       const SceneContents& scene) {
  std::vector<DocumentWarning> warnings;
  const std::string& clip = document.timeline.clip;
  if (!clip.empty() && !find_clip(scene, clip)) {
    std::string reason = "the model has no clip '" + clip + "'";
    if (scene.clips.empty()) {
      reason += " (it has no animation clips)";
    } else {
      reason += " (its clips:";
      for (std::size_t c = 0; c < scene.clips.size(); ++c)
        reason += (c > 0 ? ", '" : " '") + scene.clips[c].name + "'";
      reason += ")";
    }
    warnings.push_back({"/timeline/clip", reason + "; every frame shows the rest pose"});
  }
  for (std::size_t i = 0; i < document.layers.size(); ++i) {
    const HighlightLayer& l = document.layers[i];
    const std::string layer = "/layers/" + std::to_string(i);
    if (l.region.kind == LayerRegion::Kind::Faces) {
      const auto beyond = std::count_if(l.region.faces.begin(), l.region.faces.end(),
                                        [&](std::uint32_t f) { return f >= face_count; });
      if (beyond > 0)
        warnings.push_back({layer + "/region/faces",
                            std::to_string(beyond) + " of " + std::to_string(l.region.faces.size())
                                + " faces are beyond the model's " + std::to_string(face_count)
                                + " (saved for another version of the model?); they are ignored"});
    } else if (l.region.kind == LayerRegion::Kind::Component
               && l.region.component >= component_count) {
      warnings.push_back({layer + "/region/component",
                          "part " + std::to_string(l.region.component + 1)
                              + " does not exist, the model has " + std::to_string(component_count)
                              + "; the layer has no lit point until another region is chosen"});
    } else if (l.region.kind == LayerRegion::Kind::Part
               && faces_named(scene, l.region.part).empty()) {
      std::string reason = "no part of the model is named '" + l.region.part + "'";
      if (scene.empty()) {
        reason += " (the model has no named parts: a mesh file)";
      } else {
        reason += " (materials:";
        std::vector<std::string> listed;
        for (const ScenePart& p : scene.parts)
          if (std::find(listed.begin(), listed.end(), p.material) == listed.end()) {
            listed.push_back(p.material);
            reason += (listed.size() > 1 ? ", '" : " '") + p.material + "'";
          }
        reason += ")";
      }
      warnings.push_back({layer + "/region/name",
                          reason + "; the layer has no lit point until another region is chosen"});
    }
    if (l.anchor && l.anchor->face >= face_count)
      warnings.push_back({layer + "/anchor/face",
                          "face " + std::to_string(l.anchor->face) + " is beyond the model's "
                              + std::to_string(face_count) + "; the anchor is ignored"});
    for (std::size_t k = 0; k < l.keys.pin.size(); ++k)
      if (l.keys.pin[k].value.face >= face_count) {
        warnings.push_back({layer + "/keys/pin/" + std::to_string(k) + "/value/face",
                            "face " + std::to_string(l.keys.pin[k].value.face)
                                + " is beyond the model's " + std::to_string(face_count)
                                + "; the layer shows nothing while it is pinned there"});
        break;  // one warning per layer names the first
      }
  }
  return warnings;
}

LayerRegion part_region(const SceneContents& scene, const std::string& name) {
  LayerRegion region;
  region.kind = LayerRegion::Kind::Part;
  region.part = name;
  region.faces = faces_named(scene, name);
  return region;
}

void resolve_part_regions(HighlightDocument& document, const SceneContents& scene) {
  for (HighlightLayer& l : document.layers)
    if (l.region.kind == LayerRegion::Kind::Part) l.region = part_region(scene, l.region.part);
}

}  // namespace glint
