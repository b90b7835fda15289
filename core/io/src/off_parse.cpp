// OFF: "[ST][C][N][4]OFF", then "vertices faces [edges]" (on the keyword's line or the next), then
// one vertex per line ("x y z [w] [normal, colour, texture values]") and one face per line
// ("k i0 ... ik-1 [colour]"). Comments start with '#'. The format is line-oriented: values after
// a vertex's coordinates or a face's indices belong to that line (colours, normals) and are
// skipped, never taken as the start of the next record.

#include <string>

#include "glint/mesh/error.hpp"

#include "mesh_file_parse.hpp"
#include "text_scan.hpp"

namespace glint::detail {

namespace {

std::string_view strip_comment(std::string_view line) {
  const auto hash = line.find('#');
  return hash == std::string_view::npos ? line : line.substr(0, hash);
}

// Next line with content, comments removed; false at the end of the file.
bool next_content_line(Lines& lines, std::string_view& line) {
  while (lines.next(line)) {
    line = strip_comment(line);
    Words words(line);
    std::string_view first;
    if (words.next(first)) return true;
  }
  return false;
}

bool valid_keyword(std::string_view word, int& coordinates) {
  if (word.size() < 3 || word.substr(word.size() - 3) != "OFF") return false;
  coordinates = 3;
  for (char c : word.substr(0, word.size() - 3)) {
    if (c == '4')
      coordinates = 4;
    else if (c != 'S' && c != 'T' && c != 'C' && c != 'N')
      return false;
  }
  return true;
}

}  // namespace

FileLayout parse_off(std::string_view bytes, const std::string& name, PolygonSoup& soup) {
  require_text(bytes, name, "OFF");
  Lines lines(bytes);
  std::string_view line;
  if (!next_content_line(lines, line)) throw InputError(name, "", "file holds no OFF header");
  Words header(line);
  std::string_view keyword;
  header.next(keyword);
  int coordinates = 3;
  if (!valid_keyword(keyword, coordinates))
    throw InputError(name, line_place(lines.number()),
                     "expected the OFF keyword, found " + quote(keyword));
  std::string_view word;
  Words counts = header;
  if (counts.next(word)) {
    if (word == "BINARY")
      throw InputError(name, line_place(lines.number()), "binary OFF is not supported");
    counts = header;
  } else {
    if (!next_content_line(lines, line))
      throw InputError(name, line_place(lines.number() + 1), "file ends before the element counts");
    counts = Words(line);
  }
  std::int64_t declared[2] = {0, 0};
  for (int i = 0; i < 2; ++i) {
    if (!counts.next(word) || !parse_int(word, declared[i]) || declared[i] < 0)
      throw InputError(name, line_place(lines.number()),
                       "expected vertex and face counts, found " + quote(word));
  }
  const auto vertices = static_cast<std::size_t>(declared[0]);
  const auto faces = static_cast<std::size_t>(declared[1]);
  // Claims no file of this size could hold ("0 0 0" is five bytes, "3 0 1 2" seven) are refused
  // outright; smaller shortfalls are found by the walk below, with the line.
  const std::size_t remaining = bytes.size() - lines.offset();
  if (vertices > remaining / 5 || faces > remaining / 7 || vertices * 5 + faces * 7 > remaining)
    throw InputError(name, line_place(lines.number()),
                     "header claims " + std::to_string(vertices) + " vertices and "
                         + std::to_string(faces) + " faces, but only " + std::to_string(remaining)
                         + " bytes follow (truncated file or corrupt header)");

  soup.positions.reserve(vertices);
  soup.offsets.reserve(faces + 1);
  soup.places.reserve(faces);
  soup.corners.reserve(3 * faces);
  for (std::size_t v = 0; v < vertices; ++v) {
    if (!next_content_line(lines, line))
      throw InputError(name, line_place(lines.number() + 1),
                       "file ends after " + std::to_string(v) + " of " + std::to_string(vertices)
                           + " vertices (truncated)");
    Words values(line);
    float xyz[4] = {0.f, 0.f, 0.f, 1.f};
    for (int c = 0; c < coordinates; ++c) {
      double x;
      if (!values.next(word))
        throw InputError(name, line_place(lines.number()),
                         "vertex " + std::to_string(v) + " has " + std::to_string(c)
                             + " coordinates, expected " + std::to_string(coordinates));
      if (!parse_finite(word, x))
        throw InputError(name, line_place(lines.number()),
                         "vertex " + std::to_string(v) + " coordinate " + quote(word)
                             + " is not a finite number");
      if (!to_coordinate(x, xyz[c]))
        throw InputError(name, line_place(lines.number()),
                         "vertex " + std::to_string(v) + " coordinate " + quote(word)
                             + " is beyond single precision (±3.4e38)");
    }
    // 4OFF: homogeneous coordinates.
    if (coordinates == 4 && !(xyz[3] != 0.f))
      throw InputError(name, line_place(lines.number()),
                       "vertex " + std::to_string(v) + " has the homogeneous coordinate 0");
    soup.positions.emplace_back(xyz[0] / xyz[3], xyz[1] / xyz[3], xyz[2] / xyz[3]);
  }
  for (std::size_t f = 0; f < faces; ++f) {
    if (!next_content_line(lines, line))
      throw InputError(name, line_place(lines.number() + 1),
                       "file ends after " + std::to_string(f) + " of " + std::to_string(faces)
                           + " faces (truncated)");
    Words values(line);
    std::int64_t corners = 0;
    values.next(word);
    if (!parse_int(word, corners) || corners < 3)
      throw InputError(name, line_place(lines.number()),
                       "face " + std::to_string(f) + " starts with " + quote(word)
                           + "; a face needs a corner count of at least 3");
    for (std::int64_t c = 0; c < corners; ++c) {
      std::int64_t index = -1;
      if (!values.next(word))
        throw InputError(name, line_place(lines.number()),
                         "face " + std::to_string(f) + " lists " + std::to_string(c) + " of "
                             + std::to_string(corners) + " vertex indices");
      if (!parse_int(word, index) || index < 0 || static_cast<std::size_t>(index) >= vertices)
        throw InputError(name, line_place(lines.number()),
                         "face " + std::to_string(f) + " refers to vertex " + quote(word) + ", "
                             + vertex_range(vertices));
      soup.add_corner(static_cast<Index>(index));
    }
    soup.end_polygon(lines.number());
  }
  FileLayout layout;
  if (next_content_line(lines, line))
    layout.warnings.push_back("content after the last face (from line "
                              + std::to_string(lines.number()) + ") was ignored");
  return layout;
}

}  // namespace glint::detail
