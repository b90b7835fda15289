#include "glint/render/highlight_textures.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace glint {

namespace {

using Shape = std::function<float(glm::vec2)>;  // signed distance, negative inside; p in [-1, 1]²

float circle(glm::vec2 p, glm::vec2 c, float r) {
  return glm::length(p - c) - r;
}

float box(glm::vec2 p, glm::vec2 half, float round) {
  const glm::vec2 q = glm::abs(p) - half + glm::vec2(round);
  return glm::length(glm::max(q, glm::vec2(0.f))) + std::min(std::max(q.x, q.y), 0.f) - round;
}

// Distance to a regular star with `points` tips between radii inner and outer (a polygon of
// 2·points corners), exact for the polygon's edges.
float star(glm::vec2 p, int points, float outer, float inner) {
  const float pi = std::numbers::pi_v<float>;
  const float sector = pi / float(points);
  float a = std::atan2(p.x, p.y);  // 0 at the top: one tip points up
  a = std::fmod(a + 2.f * pi, 2.f * sector);
  if (a > sector) a = 2.f * sector - a;
  const glm::vec2 q = glm::length(p) * glm::vec2(std::sin(a), std::cos(a));
  const glm::vec2 tip(0.f, outer), valley(inner * std::sin(sector), inner * std::cos(sector));
  const glm::vec2 e = valley - tip, w = q - tip;
  const float t = std::clamp(glm::dot(w, e) / glm::dot(e, e), 0.f, 1.f);
  const float d = glm::length(w - e * t);
  const float side = e.x * w.y - e.y * w.x;  // which side of the tip→valley edge
  return side < 0.f ? -d : d;
}

// A four-point sparkle: the region |x|^k + |y|^k ≤ r^k for k < 1 has concave sides.
float sparkle(glm::vec2 p, float r, float k) {
  const float f = std::pow(std::abs(p.x), k) + std::pow(std::abs(p.y), k);
  const float level = std::pow(f, 1.f / k);
  return (level - r) * 0.5f;  // an approximate distance, good enough for one pixel of blur
}

float capsule(glm::vec2 p, glm::vec2 a, glm::vec2 b, float r) {
  const glm::vec2 pa = p - a, ba = b - a;
  const float h = std::clamp(glm::dot(pa, ba) / glm::dot(ba, ba), 0.f, 1.f);
  return glm::length(pa - ba * h) - r;
}

struct Builtin {
  const char* name;
  Shape shape;
  bool soft = false;  // alpha falls off smoothly instead of a one-pixel edge
};

const std::vector<Builtin>& builtins() {
  static const std::vector<Builtin> all = {
      {"disc",
       [](glm::vec2 p) {
         return circle(p, {0, 0}, 0.8f);
       }},
      {"soft-disc",
       [](glm::vec2 p) {
         return circle(p, {0, 0}, 0.85f);
       },
       true},
      {"star", [](glm::vec2 p) { return star(p, 5, 0.9f, 0.38f); }},
      {"sparkle",
       [](glm::vec2 p) {
         return std::min(sparkle(p, 0.92f, 0.55f), circle(p, {0, 0}, 0.12f));
       }},
      {"cross",
       [](glm::vec2 p) {
         return std::min(box(p, {0.8f, 0.16f}, 0.06f), box(p, {0.16f, 0.8f}, 0.06f));
       }},
      {"split-2",
       [](glm::vec2 p) {
         return std::min(circle(p, {-0.45f, 0}, 0.38f), circle(p, {0.45f, 0}, 0.38f));
       }},
      {"split-4",
       [](glm::vec2 p) {
         const glm::vec2 q = glm::abs(p);
         return circle(q, {0.45f, 0.45f}, 0.33f);
       }},
      {"rounded-square",
       [](glm::vec2 p) {
         return box(p, {0.72f, 0.72f}, 0.22f);
       }},
      {"crescent",
       [](glm::vec2 p) {
         return std::max(circle(p, {0, 0}, 0.8f), -circle(p, {0.32f, 0.22f}, 0.66f));
       }},
      {"streak",
       [](glm::vec2 p) {
         // A horizontal band of light that tapers to points: a capsule whose radius shrinks
         // towards the ends.
         const float taper = 1.f - std::min(1.f, std::abs(p.x) / 0.95f);
         return capsule(p, {-0.95f, 0}, {0.95f, 0}, 0.02f + 0.16f * std::sqrt(taper));
       }},
      {"ring",
       [](glm::vec2 p) {
         return std::abs(circle(p, {0, 0}, 0.65f)) - 0.14f;
       }},
  };
  return all;
}

const Builtin* find(std::string_view name) {
  for (const Builtin& b : builtins())
    if (name == b.name) return &b;
  return nullptr;
}

}  // namespace

const std::vector<std::string>& builtin_texture_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Builtin& b : builtins())
      n.emplace_back(b.name);
    return n;
  }();
  return names;
}

bool is_builtin_texture(std::string_view name) {
  return find(name) != nullptr;
}

Image make_builtin_texture(std::string_view name, int size) {
  const Builtin* builtin = find(name);
  if (!builtin) throw std::invalid_argument("unknown built-in texture '" + std::string(name) + "'");
  Image image = make_image(size, size, 255, 255, 255, 0);
  const float pixel = 2.f / float(size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      // Pixel centres in [-1, 1]², y up.
      const glm::vec2 p((float(x) + 0.5f) * pixel - 1.f, 1.f - (float(y) + 0.5f) * pixel);
      const float d = builtin->shape(p);
      float alpha;
      if (builtin->soft) {
        const float t = std::clamp(-d / 0.85f, 0.f, 1.f);  // 0 at the rim, 1 at the centre
        alpha = t * t * (3.f - 2.f * t);
      } else {
        alpha = std::clamp(0.5f - d / pixel, 0.f, 1.f);
      }
      image.pixel(x, y)[3] = static_cast<std::uint8_t>(std::lround(alpha * 255.f));
    }
  return image;
}

Image read_highlight_texture(const std::filesystem::path& file) {
  bool has_alpha = true;
  Image image = read_png(file, &has_alpha);
  if (!has_alpha)
    for (std::size_t i = 0; i < image.rgba.size(); i += 4)
      image.rgba[i + 3] = static_cast<std::uint8_t>(std::lround(
          0.2126 * image.rgba[i] + 0.7152 * image.rgba[i + 1] + 0.0722 * image.rgba[i + 2]));
  return image;
}

}  // namespace glint
