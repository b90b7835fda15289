#include "glint/highlights/direction_field.hpp"

#include <algorithm>
#include <cmath>

#include "glint/highlights/anjyo.hpp"
#include "glint/mesh/curvature.hpp"
#include "glint/mesh/parallel.hpp"

namespace glint {

namespace {

SymmetricTensor& operator+=(SymmetricTensor& a, const SymmetricTensor& b) {
  a.xx += b.xx, a.xy += b.xy, a.xz += b.xz, a.yy += b.yy, a.yz += b.yz, a.zz += b.zz;
  return a;
}

}  // namespace

double principal_direction_confidence(float kmin, float kmax, double length_scale) {
  const double spread = double(kmax) - double(kmin);
  const double size = std::abs(double(kmax)) + std::abs(double(kmin)) + 1.0 / length_scale;
  const double a = size > 0.0 ? std::abs(spread) / size : 0.0;
  const double t =
      std::clamp((a - kUmbilicAnisotropy) / (kClearAnisotropy - kUmbilicAnisotropy), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

Array<glm::vec3> weighted_principal_directions(const CurvatureField& curvature,
                                               double length_scale) {
  curvature.complete();  // every vertex is read
  const std::size_t n = curvature.principal.size();
  Array<glm::vec3> directions(n);
  const auto nv = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) if (nv > kParallelFrom)
  for (std::ptrdiff_t v = 0; v < nv; ++v) {
    const PrincipalCurvature& p = curvature.principal[v];
    directions[v] =
        float(std::sqrt(principal_direction_confidence(p.kmin, p.kmax, length_scale))) * p.emin;
  }
  return directions;
}

Array<glm::vec3> smooth_directions(const MeshTopology& topology, const Array<glm::vec3>& directions,
                                   const Array<glm::vec3>& normals, int iterations) {
  if (iterations <= 0) return directions;
  const std::size_t n = directions.size();
  Array<SymmetricTensor> current(n), next(n);
  for (std::size_t v = 0; v < n; ++v)
    current[v] = direction_tensor(directions[v]);
  const auto nv = static_cast<std::ptrdiff_t>(n);
  for (int it = 0; it < iterations; ++it) {
#pragma omp parallel for schedule(static) if (nv > kParallelFrom)
    for (std::ptrdiff_t v = 0; v < nv; ++v) {
      SymmetricTensor sum = current[v];
      for (Index k = topology.vertex_offsets[v]; k < topology.vertex_offsets[v + 1]; ++k)
        sum += current[topology.vertex_neighbors[k]];
      const float w = 1.f / float(1 + topology.vertex_offsets[v + 1] - topology.vertex_offsets[v]);
      next[v] = {sum.xx * w, sum.xy * w, sum.xz * w, sum.yy * w, sum.yz * w, sum.zz * w};
    }
    current.swap(next);
  }
  Array<glm::vec3> smoothed(n);
#pragma omp parallel for schedule(static) if (nv > kParallelFrom)
  for (std::ptrdiff_t v = 0; v < nv; ++v) {
    const PrincipalCurvature p = principal_curvature(current[v], normals[v]);
    smoothed[v] = std::sqrt(std::max(0.f, p.kmax - p.kmin)) * p.emin;
  }
  return smoothed;
}

}  // namespace glint
