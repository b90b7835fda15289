// OBJ: line-oriented; "v x y z [w | r g b]" and "f a[/t][/n] b ... " with 1-based or negative
// (relative) indices. Other statements (vt, vn, g, o, s, usemtl, mtllib, l, p) are ignored.

#include <string>

#include "glint/mesh/error.hpp"

#include "mesh_file_parse.hpp"
#include "text_scan.hpp"

namespace glint::detail {

namespace {

std::string_view vertex_part(std::string_view corner) {
  const auto slash = corner.find('/');
  return slash == std::string_view::npos ? corner : corner.substr(0, slash);
}

}  // namespace

FileLayout parse_obj(std::string_view bytes, const std::string& name, PolygonSoup& soup) {
  require_text(bytes, name, "OBJ");
  FileLayout layout;
  Lines lines(bytes);
  std::string_view line;
  std::size_t ignored_lines = 0;
  while (lines.next(line)) {
    Words words(line);
    std::string_view keyword, word;
    if (!words.next(keyword) || keyword.front() == '#') continue;
    const std::size_t vertices = soup.positions.size();
    if (keyword == "v") {
      float xyz[3];
      for (int c = 0; c < 3; ++c) {
        double x;
        if (!words.next(word))
          throw InputError(name, line_place(lines.number()),
                           "vertex " + std::to_string(vertices + 1) + " has " + std::to_string(c)
                               + " coordinates, expected 3");
        if (!parse_finite(word, x))
          throw InputError(name, line_place(lines.number()),
                           "vertex coordinate " + quote(word) + " is not a finite number");
        if (!to_coordinate(x, xyz[c]))
          throw InputError(
              name, line_place(lines.number()),
              "vertex coordinate " + quote(word) + " is beyond single precision (±3.4e38)");
      }
      soup.positions.emplace_back(xyz[0], xyz[1], xyz[2]);
    } else if (keyword == "f") {
      int corners = 0;
      while (words.next(word)) {
        std::int64_t index = 0;
        const std::string_view v = vertex_part(word);
        if (!parse_int(v, index) || index == 0)
          throw InputError(name, line_place(lines.number()),
                           "face corner " + quote(word) + " does not start with a vertex index");
        const std::int64_t resolved =
            index > 0 ? index - 1 : static_cast<std::int64_t>(vertices) + index;
        if (resolved < 0 || static_cast<std::size_t>(resolved) >= vertices)
          throw InputError(name, line_place(lines.number()),
                           "face refers to vertex " + quote(v) + ", " + vertex_range(vertices, 1));
        soup.add_corner(static_cast<Index>(resolved));
        ++corners;
      }
      if (corners < 3)
        throw InputError(
            name, line_place(lines.number()),
            "face has " + std::to_string(corners) + " corners; a face needs at least 3");
      soup.end_polygon(lines.number());
    } else if (keyword == "vt" || keyword == "vn" || keyword == "vp" || keyword == "g"
               || keyword == "o" || keyword == "s" || keyword == "usemtl" || keyword == "mtllib"
               || keyword == "l" || keyword == "p") {
      continue;
    } else {
      ++ignored_lines;
    }
  }
  if (ignored_lines > 0)
    layout.warnings.push_back(std::to_string(ignored_lines)
                              + " lines with unknown OBJ statements were ignored");
  return layout;
}

}  // namespace glint::detail
