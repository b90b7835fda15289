#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "mesh_file_parse.hpp"

namespace glint::detail {

void PolygonSoup::add_corner(Index v) {
  const std::size_t first = offsets.back();
  // Polygons are short: a linear search per corner. A long one (a fuzzer's) takes its corners
  // as they come and drops the repeats once, sorted, when it ends.
  if (corners.size() - first <= kLinearSearch
      && std::find(corners.begin() + std::ptrdiff_t(first), corners.end(), v) != corners.end()) {
    ++repeated_corners;
    return;
  }
  corners.push_back(v);
}

void PolygonSoup::end_polygon(std::uint64_t place) {
  const std::size_t first = offsets.back();
  if (corners.size() - first > kLinearSearch) {
    // Keep each vertex's first visit, in order: sort (vertex, position), mark later visits.
    std::vector<std::pair<Index, std::size_t>> visits;
    visits.reserve(corners.size() - first);
    for (std::size_t i = first; i < corners.size(); ++i)
      visits.emplace_back(corners[i], i);
    std::sort(visits.begin(), visits.end());
    std::vector<bool> repeat(corners.size() - first, false);
    for (std::size_t k = 1; k < visits.size(); ++k)
      if (visits[k].first == visits[k - 1].first) repeat[visits[k].second - first] = true;
    std::size_t kept = first;
    for (std::size_t i = first; i < corners.size(); ++i)
      if (!repeat[i - first]) corners[kept++] = corners[i];
    repeated_corners += corners.size() - kept;
    corners.resize(kept);
  }
  offsets.push_back(corners.size());
  places.push_back(place);
}

bool to_coordinate(double value, float& out) {
  if (!std::isfinite(value) || std::abs(value) > double(std::numeric_limits<float>::max()))
    return false;
  out = static_cast<float>(value);
  return true;
}

}  // namespace glint::detail
