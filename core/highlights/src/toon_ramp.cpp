#include "glint/highlights/toon_ramp.hpp"

#include <algorithm>
#include <stdexcept>

namespace glint {

const std::vector<std::string>& builtin_ramp_names() {
  static const std::vector<std::string> names = {"two-band", "three-band"};
  return names;
}

ToonRamp builtin_ramp(std::string_view name) {
  // Neutral greys: the renderer multiplies them by the material colour.
  if (name == "two-band") return make_ramp({0.35f}, {glm::vec3(0.55f), glm::vec3(1.0f)});
  if (name == "three-band")
    return make_ramp({0.2f, 0.6f}, {glm::vec3(0.45f), glm::vec3(0.75f), glm::vec3(1.0f)});
  throw std::invalid_argument("unknown ramp '" + std::string(name)
                              + "' (built-in: two-band, three-band)");
}

ToonRamp make_ramp(const std::vector<float>& edges, const std::vector<glm::vec3>& colors) {
  if (colors.size() != edges.size() + 1)
    throw std::invalid_argument("a ramp needs one colour more than band edges");
  ToonRamp ramp;
  ramp.bands.push_back({0.f, colors[0]});
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const float previous = ramp.bands.back().start;
    if (!(edges[i] > previous) || !(edges[i] < 1.f))
      throw std::invalid_argument("ramp band edges must increase strictly within (0, 1)");
    ramp.bands.push_back({edges[i], colors[i + 1]});
  }
  return ramp;
}

glm::vec3 ramp_color(const ToonRamp& ramp, float n_dot_l) {
  const float x = std::clamp(n_dot_l, 0.f, 1.f);
  glm::vec3 color = ramp.bands.empty() ? glm::vec3(1.f) : ramp.bands.front().color;
  for (const RampBand& band : ramp.bands)
    if (x >= band.start) color = band.color;
  return color;
}

float shadow_band_end(const ToonRamp& ramp) {
  return ramp.bands.size() > 1 ? ramp.bands[1].start : 0.f;
}

}  // namespace glint
