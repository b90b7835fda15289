#pragma once
// Painting highlight textures: round dabs with a hard core and a smooth falloff, laid along a
// stroke at a fixed spacing. Within one stroke the coverage of overlapping dabs is the maximum,
// not the sum, so a stroke at 50 % opacity is 50 % everywhere (as in every paint program).
// Paint raises alpha towards the brush colour; the eraser lowers alpha. Mirror X/Y repeat each
// dab across the texture's centre lines. Qt-free: the painter and painting on the model share it.

#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "glint/render/image.hpp"

namespace glint::ui {

struct BrushSettings {
  // One brush for the painter's canvas and for painting on the model: its radius is in screen
  // pixels, the circle the artist sees in either place (the canvas converts it to texture pixels
  // at its zoom, the model through the projector).
  float radius = 20.f;
  float hardness = 0.6f;  // fraction of the radius painted at full strength
  float opacity = 1.f;
  glm::vec3 color{1.f};
  bool erase = false;
  bool mirror_x = false;  // repeat across the vertical centre line
  bool mirror_y = false;  // repeat across the horizontal centre line
};

// Weight of a dab at normalised distance d (0 at the centre, 1 at the rim).
float brush_falloff(float d, float hardness);

class BrushStroke {
 public:
  BrushStroke(Image& image, const BrushSettings& settings);
  // Dabs from the last point to p (pixel coordinates, x right, y down), radii per axis in pixels.
  void to(const glm::vec2& p, const glm::vec2& radius);
  const Image& before() const { return before_; }
  bool changed() const { return changed_; }

 private:
  void dab(const glm::vec2& p, const glm::vec2& radius);
  Image& image_;
  BrushSettings settings_;
  Image before_;
  std::vector<float> coverage_;
  bool started_ = false;
  bool changed_ = false;
  glm::vec2 last_{0.f};
};

// The whole texture in the brush colour at the brush opacity (paint) or cleared (eraser).
void fill_image(Image& image, const BrushSettings& settings);
void clear_image(Image& image);

}  // namespace glint::ui
