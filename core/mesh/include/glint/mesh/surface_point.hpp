#pragma once
// A point on a triangle mesh's surface.

#include <cstdint>

namespace glint {

// A point on the surface: a triangle and barycentrics relative to its first corner.
struct SurfacePoint {
  std::uint32_t face = 0;
  float alpha = 0.f, beta = 0.f;

  bool operator==(const SurfacePoint&) const = default;
};

}  // namespace glint
