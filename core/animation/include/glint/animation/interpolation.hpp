#pragma once
// How a key moves to the next one. A key's interpolation governs the segment that starts at it
// (Blender's and Maya's convention); the last key's is kept for when keys are added after it.
//
//   constant  the key's value holds until the next key
//   linear    straight line between the two values
//   smooth    cubic through the keys with automatic clamped tangents: flat at extremes and at
//             the ends, otherwise the slope of the neighbours' chord limited so that the curve
//             never leaves the range of the two keys it joins (no overshoot)
//   ease      ease in and out: flat at both keys of the segment (smoothstep)

#include <optional>
#include <string_view>

namespace glint {

enum class Interpolation { Constant, Linear, Smooth, Ease };

const char* to_string(Interpolation interpolation);
std::optional<Interpolation> parse_interpolation(std::string_view name);

// The segment's progress s(t) for a parameter t ∈ [0, 1] where no tangents are involved:
// constant 0, linear t, ease 3t² − 2t³. Smooth needs its keys' tangents (track.hpp).
double eased(Interpolation interpolation, double t);

// Cubic Hermite from (0, a) to (1, b) with end slopes ma, mb (per unit t).
double hermite(double a, double b, double ma, double mb, double t);

}  // namespace glint
