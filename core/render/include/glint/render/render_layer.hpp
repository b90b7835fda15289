#pragma once
// What the renderer draws for one highlight layer, resolved for the current frame: the projector
// with the artist's offsets applied, or the halfway-vector operators, plus colour and blending.

#include <cstdint>

#include <glm/vec3.hpp>

#include "glint/highlights/anjyo.hpp"
#include "glint/highlights/highlight_document.hpp"
#include "glint/highlights/projector.hpp"
#include "glint/render/image.hpp"

namespace glint {

struct RenderLayer {
  HighlightMethod method = HighlightMethod::ProjectedTexture;
  ProjectorFrame projector;           // projected texture: the frame, offsets already applied
  const Image* texture = nullptr;     // projected texture: RGBA, alpha is coverage; null: a disc
  std::uint64_t texture_version = 0;  // bump after editing the image in place (re-upload)
  AnjyoParams anjyo;                  // halfway vector: the operators
  float threshold = 0.9f;             // halfway vector: lit where N·H' > threshold
  float softness = 0.f;               // halfway vector: smooth band around the threshold
  // Halfway vector: lit only on the region's faces (null or Whole: everywhere). Read during
  // set_layers() only.
  const LayerRegion* region = nullptr;
  glm::vec3 color{1.f};
  float intensity = 1.f;
  BlendMode blend = BlendMode::Normal;
};

inline constexpr int kMaxRenderLayers = 4;

}  // namespace glint
