#pragma once
// The mesh file parsers: one per format, and the only reader of the file's bytes. Each walks
// the whole file once, checks header claims against the file size, every number and every index
// as it reads them, and produces the polygon soup the loader triangulates. Errors throw
// InputError with the line (or byte, or record) and the reason. A second parser reading the same
// bytes by other rules (OpenMesh's, before) is how files came to be read with silently wrong
// geometry; there is none.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "glint/mesh/triangle_mesh.hpp"

namespace glint::detail {

// Positions and polygons as the file holds them. A corner a polygon repeats is dropped there
// (and counted): the polygon keeps its first visit of each vertex.
class PolygonSoup {
 public:
  Array<glm::vec3> positions;
  Array<Index> corners;           // all polygons' corners, back to back
  Array<std::size_t> offsets{0};  // polygon p spans corners[offsets[p], offsets[p+1])
  Array<std::uint64_t> places;    // polygon p's line (text formats) or record number (binary)
  std::size_t repeated_corners = 0;

  std::size_t polygon_count() const { return offsets.size() - 1; }
  void add_corner(Index v);
  void end_polygon(std::uint64_t place);

 private:
  static constexpr std::size_t kLinearSearch = 64;  // corners searched one by one
};

struct FileLayout {
  bool binary = false;
  const char* place_unit = "line";  // what PolygonSoup::places counts: "line", "face", "facet"
  std::vector<std::string> warnings;
};

FileLayout parse_off(std::string_view bytes, const std::string& name, PolygonSoup& soup);
FileLayout parse_obj(std::string_view bytes, const std::string& name, PolygonSoup& soup);
FileLayout parse_ply(std::string_view bytes, const std::string& name, PolygonSoup& soup);
FileLayout parse_stl(std::string_view bytes, const std::string& name, PolygonSoup& soup);

// Throws when a text format holds NUL bytes (binary data where text is expected).
void require_text(std::string_view bytes, const std::string& name, const char* format);

// A coordinate as stored: finite and within float range (a double beyond it would become inf).
bool to_coordinate(double value, float& out);

}  // namespace glint::detail
