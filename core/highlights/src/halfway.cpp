#include "glint/highlights/halfway.hpp"

#include "glint/mesh/parallel.hpp"

namespace glint {

void compute_halfway_vectors(const Illumination& illumination, const Array<glm::vec3>& positions,
                             Array<glm::vec3>& out) {
  out.resize(positions.size());
  const auto n = static_cast<std::ptrdiff_t>(positions.size());
#pragma omp parallel for schedule(static) if (n > kParallelFrom)
  for (std::ptrdiff_t i = 0; i < n; ++i)
    out[i] = halfway_vector(illumination, positions[i]);
}

}  // namespace glint
