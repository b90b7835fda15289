#include <algorithm>
#include <cmath>
#include <limits>

#include "mesh_file_parse.hpp"

namespace glint::detail {

void PolygonSoup::add_corner(Index v) {
  const std::size_t first = offsets.back();
  const std::size_t n = corners.size() - first;
  // Polygons are short; a long one (a fuzzer's) is searched no worse than linearly per corner
  // up to a bound, then by a sorted copy.
  constexpr std::size_t kLinear = 64;
  bool repeated = false;
  if (n <= kLinear) {
    repeated =
        std::find(corners.begin() + std::ptrdiff_t(first), corners.end(), v) != corners.end();
  } else {
    if (sorted_.size() != n) {
      sorted_.assign(corners.begin() + std::ptrdiff_t(first), corners.end());
      std::sort(sorted_.begin(), sorted_.end());
    }
    const auto at = std::lower_bound(sorted_.begin(), sorted_.end(), v);
    repeated = at != sorted_.end() && *at == v;
    if (!repeated) sorted_.insert(at, v);
  }
  if (repeated) {
    ++repeated_corners;
    return;
  }
  corners.push_back(v);
}

void PolygonSoup::end_polygon(std::uint64_t place) {
  offsets.push_back(corners.size());
  places.push_back(place);
  sorted_.clear();
}

bool to_coordinate(double value, float& out) {
  if (!std::isfinite(value) || std::abs(value) > double(std::numeric_limits<float>::max()))
    return false;
  out = static_cast<float>(value);
  return true;
}

}  // namespace glint::detail
