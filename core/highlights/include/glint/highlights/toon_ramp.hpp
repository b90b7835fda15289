#pragma once
// Toon shading (Lake et al. 2000): the diffuse term max(N·L, 0) indexes a 1-D ramp of a few flat
// bands. A ramp is a list of bands, each starting at a value of N·L; the CPU lookup here is the
// reference for the ramp texture the renderer builds.

#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

namespace glint {

struct RampBand {
  float start = 0.f;  // the band covers N·L from start up to the next band's start
  glm::vec3 color{1.f};
};

struct ToonRamp {
  std::vector<RampBand> bands;  // sorted by start; the first starts at 0
};

// "two-band" (shadow, lit) and "three-band" (shadow, mid, lit); throws std::invalid_argument
// for unknown names.
ToonRamp builtin_ramp(std::string_view name);
const std::vector<std::string>& builtin_ramp_names();

// A custom ramp from band edges and colours: colors.size() == edges.size() + 1, edges strictly
// increasing in (0, 1). Throws std::invalid_argument otherwise.
ToonRamp make_ramp(const std::vector<float>& edges, const std::vector<glm::vec3>& colors);

// The band colour for a diffuse value (clamped to [0, 1]).
glm::vec3 ramp_color(const ToonRamp& ramp, float n_dot_l);

// Where the shadow band ends: the second band's start (0 for a one-band ramp). A projected
// highlight is drawn only where N·L exceeds it; its texture would otherwise reach across the
// terminator into the darkest band, where no light falls in the picture.
float shadow_band_end(const ToonRamp& ramp);

}  // namespace glint
