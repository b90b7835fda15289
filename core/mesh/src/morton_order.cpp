#include "morton_order.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include <glm/common.hpp>

namespace glint::detail {

namespace {

std::uint32_t spread_bits(std::uint32_t x) {  // 10 bits → every third bit
  x &= 0x3ff;
  x = (x | (x << 16)) & 0x030000ff;
  x = (x | (x << 8)) & 0x0300f00f;
  x = (x | (x << 4)) & 0x030c30c3;
  x = (x | (x << 2)) & 0x09249249;
  return x;
}

}  // namespace

Array<Index> morton_order(const Array<glm::vec3>& points) {
  const std::size_t n = points.size();
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (const glm::vec3& p : points) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const glm::vec3 extent = glm::max(hi - lo, glm::vec3(1e-30f));
  Array<std::uint32_t> code(n);
  for (std::size_t i = 0; i < n; ++i) {
    const glm::vec3 q = glm::clamp((points[i] - lo) / extent, 0.f, 1.f) * 1023.f;
    code[i] = spread_bits(std::uint32_t(q.x)) | spread_bits(std::uint32_t(q.y)) << 1
              | spread_bits(std::uint32_t(q.z)) << 2;
  }
  // LSD radix sort on 30 bits in three 10-bit digits; stable, so ties keep index order.
  Array<Index> order(n), next(n);
  for (std::size_t i = 0; i < n; ++i)
    order[i] = static_cast<Index>(i);
  for (int shift = 0; shift < 30; shift += 10) {
    std::array<std::size_t, 1025> start{};
    for (std::size_t i = 0; i < n; ++i)
      ++start[((code[i] >> shift) & 0x3ff) + 1];
    for (std::size_t d = 1; d < start.size(); ++d)
      start[d] += start[d - 1];
    for (const Index i : order)
      next[start[(code[i] >> shift) & 0x3ff]++] = i;
    order.swap(next);
  }
  return order;
}

}  // namespace glint::detail
