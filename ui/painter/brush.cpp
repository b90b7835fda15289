#include "painter/brush.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace glint::ui {

namespace {

std::uint8_t to_byte(float v) {
  return std::uint8_t(std::clamp(v, 0.f, 1.f) * 255.f + 0.5f);
}

// The pixel of `before` with brush coverage w applied.
void compose(const std::uint8_t* before, std::uint8_t* out, float w, const BrushSettings& s) {
  const float a = float(before[3]) / 255.f;
  if (s.erase) {
    out[0] = before[0];
    out[1] = before[1];
    out[2] = before[2];
    out[3] = to_byte(a * (1.f - w));
    return;
  }
  // "Over" in straight alpha: the brush colour with alpha w over the texel.
  const float alpha = w + a * (1.f - w);
  for (int c = 0; c < 3; ++c) {
    const float under = float(before[c]) / 255.f;
    const float v = alpha > 0.f ? (s.color[c] * w + under * a * (1.f - w)) / alpha : s.color[c];
    out[c] = to_byte(v);
  }
  out[3] = to_byte(alpha);
}

}  // namespace

float brush_falloff(float d, float hardness) {
  if (d >= 1.f) return 0.f;
  const float core = std::clamp(hardness, 0.f, 0.999f);
  if (d <= core) return 1.f;
  const float t = (d - core) / (1.f - core);  // 0 at the core's edge, 1 at the rim
  return 1.f - t * t * (3.f - 2.f * t);
}

BrushStroke::BrushStroke(Image& image, const BrushSettings& settings)
    : image_(image),
      settings_(settings),
      before_(image),
      coverage_(std::size_t(image.width) * image.height, 0.f) {}

void BrushStroke::to(const glm::vec2& p, const glm::vec2& radius) {
  if (!started_) {
    started_ = true;
    last_ = p;
    dab(p, radius);
    return;
  }
  // Dabs every quarter radius along the segment.
  const float spacing = std::max(0.5f, 0.25f * std::min(radius.x, radius.y));
  const float length = glm::length(p - last_);
  const int steps = int(length / spacing);
  for (int i = 1; i <= steps; ++i)
    dab(last_ + (p - last_) * (float(i) * spacing / length), radius);
  if (steps > 0) last_ = last_ + (p - last_) * (float(steps) * spacing / length);
}

void BrushStroke::dab(const glm::vec2& centre, const glm::vec2& radius) {
  std::vector<glm::vec2> centres{centre};
  const float w = float(image_.width), h = float(image_.height);
  if (settings_.mirror_x) centres.push_back({w - centre.x, centre.y});
  if (settings_.mirror_y) centres.push_back({centre.x, h - centre.y});
  if (settings_.mirror_x && settings_.mirror_y) centres.push_back({w - centre.x, h - centre.y});
  const glm::vec2 r = glm::max(radius, glm::vec2(0.5f));
  const float strength = std::clamp(settings_.opacity, 0.f, 1.f);
  for (const glm::vec2& c : centres) {
    const int x0 = std::max(0, int(std::floor(c.x - r.x))),
              x1 = std::min(image_.width - 1, int(std::ceil(c.x + r.x)));
    const int y0 = std::max(0, int(std::floor(c.y - r.y))),
              y1 = std::min(image_.height - 1, int(std::ceil(c.y + r.y)));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        // Pixel centres at +0.5.
        const glm::vec2 d = (glm::vec2(float(x) + 0.5f, float(y) + 0.5f) - c) / r;
        const float wgt = strength * brush_falloff(glm::length(d), settings_.hardness);
        float& cov = coverage_[std::size_t(y) * image_.width + x];
        if (wgt <= cov) continue;
        cov = wgt;
        compose(before_.pixel(x, y), image_.pixel(x, y), cov, settings_);
        changed_ = true;
      }
  }
}

void fill_image(Image& image, const BrushSettings& s) {
  const Image before = image;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      compose(before.pixel(x, y), image.pixel(x, y), std::clamp(s.opacity, 0.f, 1.f), s);
}

void clear_image(Image& image) {
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      p[0] = p[1] = p[2] = 255;
      p[3] = 0;
    }
}

}  // namespace glint::ui
