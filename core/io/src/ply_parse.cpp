// PLY: a text header ("ply", "format ...", "element NAME COUNT", "property TYPE NAME",
// "property list COUNT_TYPE ITEM_TYPE NAME", "end_header") followed by ASCII or binary records.
// The walk below reads every record, so a corrupt list length or a truncated body is caught here.

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "glint/mesh/error.hpp"

#include "mesh_file_parse.hpp"
#include "text_scan.hpp"

namespace glint::detail {

namespace {

// A number read from the file as text for a message, whatever its size (a count or an index
// may exceed every integer type): whole numbers in full, others as read, NaN as 'nan'.
std::string number_text(double value) {
  if (std::isnan(value)) return "'nan'";
  char text[400];
  std::snprintf(text, sizeof text, value == std::floor(value) ? "%.0f" : "%.17g", value);
  return text;
}

enum class Encoding { Ascii, BinaryLittle, BinaryBig };

struct ScalarType {
  int bytes = 0;
  bool floating = false;
  bool is_signed = false;
};

std::optional<ScalarType> scalar_type(std::string_view name) {
  if (name == "char" || name == "int8") return ScalarType{1, false, true};
  if (name == "uchar" || name == "uint8") return ScalarType{1, false, false};
  if (name == "short" || name == "int16") return ScalarType{2, false, true};
  if (name == "ushort" || name == "uint16") return ScalarType{2, false, false};
  if (name == "int" || name == "int32") return ScalarType{4, false, true};
  if (name == "uint" || name == "uint32") return ScalarType{4, false, false};
  if (name == "float" || name == "float32") return ScalarType{4, true, true};
  if (name == "double" || name == "float64") return ScalarType{8, true, true};
  return std::nullopt;
}

struct Property {
  std::string name;
  ScalarType type;
  bool list = false;
  ScalarType count_type;
};

struct Element {
  std::string name;
  std::size_t count = 0;
  std::vector<Property> properties;
  std::size_t header_line = 0;
};

// What the body walk checks for a property: vertex coordinates must be finite, face indices in
// range.
enum class Role { None, Coordinate, FaceIndices };

Role role_of(const Element& e, const Property& p) {
  if (e.name == "vertex" && !p.list && (p.name == "x" || p.name == "y" || p.name == "z"))
    return Role::Coordinate;
  if (e.name == "face" && p.list && (p.name == "vertex_indices" || p.name == "vertex_index"))
    return Role::FaceIndices;
  return Role::None;
}

// Reads one binary scalar as double (integers are exact up to 2^53, far beyond any count here).
double read_binary(const char* p, ScalarType t, bool swap) {
  std::array<unsigned char, 8> b{};
  std::memcpy(b.data(), p, t.bytes);
  if (swap) std::reverse(b.begin(), b.begin() + t.bytes);
  switch (t.bytes) {
    case 1:
      return t.is_signed ? double(static_cast<std::int8_t>(b[0])) : double(b[0]);
    case 2: {
      std::uint16_t u;
      std::memcpy(&u, b.data(), 2);
      return t.is_signed ? double(static_cast<std::int16_t>(u)) : double(u);
    }
    case 4: {
      if (t.floating) {
        float f;
        std::memcpy(&f, b.data(), 4);
        return f;
      }
      std::uint32_t u;
      std::memcpy(&u, b.data(), 4);
      return t.is_signed ? double(static_cast<std::int32_t>(u)) : double(u);
    }
    default: {
      double d;
      std::memcpy(&d, b.data(), 8);
      return d;
    }
  }
}

// Names the value being read, for error messages only (built lazily: the walk is hot).
struct ValueName {
  const Element& element;
  std::size_t record;
  const Property& property;
  const char* suffix = "";
  std::string text() const {
    return element.name + " " + std::to_string(record) + " property " + property.name + suffix;
  }
};

class BodyWalker {
 public:
  BodyWalker(std::string_view bytes, std::size_t start, std::size_t first_line, Encoding encoding,
             const std::string& name)
      : bytes_(bytes),
        pos_(start),
        words_(bytes, start, first_line),
        encoding_(encoding),
        swap_((encoding == Encoding::BinaryBig) == (std::endian::native == std::endian::little)),
        name_(name) {}

  // Reads one value of the given type; `what` describes it for error messages.
  double value(ScalarType type, const ValueName& what) {
    if (encoding_ == Encoding::Ascii) {
      std::string_view word;
      if (!words_.next(word))
        throw InputError(name_, line_place(words_.line()),
                         "file ends inside " + what.text() + " (truncated)");
      double v;
      if (!parse_double(word, v))
        throw InputError(name_, line_place(words_.line()),
                         what.text() + ": " + quote(word) + " is not a number");
      return v;
    }
    if (bytes_.size() - pos_ < static_cast<std::size_t>(type.bytes))
      throw InputError(name_, "byte " + std::to_string(pos_),
                       "file ends inside " + what.text() + " (truncated)");
    const double v = read_binary(bytes_.data() + pos_, type, swap_);
    pos_ += type.bytes;
    return v;
  }

  std::string place() const {
    return encoding_ == Encoding::Ascii ? line_place(words_.line())
                                        : "byte " + std::to_string(pos_);
  }
  std::size_t remaining() const { return bytes_.size() - pos_; }
  std::size_t line() const { return words_.line(); }

 private:
  std::string_view bytes_;
  std::size_t pos_;
  WordStream words_;
  Encoding encoding_;
  bool swap_;
  const std::string& name_;
};

}  // namespace

FileLayout parse_ply(std::string_view bytes, const std::string& name, PolygonSoup& soup) {
  Lines lines(bytes);
  std::string_view line, word;
  if (!lines.next(line) || line != "ply")
    throw InputError(name, "line 1", "not a PLY file: it must start with the line 'ply'");

  std::optional<Encoding> encoding;
  std::vector<Element> elements;
  bool ended = false;
  while (!ended && lines.next(line)) {
    if (lines.number() > 100000)
      throw InputError(name, line_place(lines.number()), "header has no end_header");
    Words words(line);
    if (!words.next(word) || word == "comment" || word == "obj_info") continue;
    const std::string place = line_place(lines.number());
    if (word == "format") {
      words.next(word);
      if (word == "ascii")
        encoding = Encoding::Ascii;
      else if (word == "binary_little_endian")
        encoding = Encoding::BinaryLittle;
      else if (word == "binary_big_endian")
        encoding = Encoding::BinaryBig;
      else
        throw InputError(name, place, "unknown PLY format " + quote(word));
    } else if (word == "element") {
      Element e;
      std::int64_t count = -1;
      if (!words.next(word)) throw InputError(name, place, "element without a name");
      e.name = std::string(word);
      if (!words.next(word) || !parse_int(word, count) || count < 0)
        throw InputError(name, place, "element " + quote(e.name) + " has no valid count");
      e.count = static_cast<std::size_t>(count);
      e.header_line = lines.number();
      elements.push_back(std::move(e));
    } else if (word == "property") {
      if (elements.empty()) throw InputError(name, place, "property before any element");
      Property p;
      words.next(word);
      if (word == "list") {
        p.list = true;
        words.next(word);
        const auto count_type = scalar_type(word);
        if (!count_type || count_type->floating)
          throw InputError(name, place,
                           "list count type " + quote(word) + " is not an integer type");
        p.count_type = *count_type;
        words.next(word);
      }
      const auto type = scalar_type(word);
      if (!type) throw InputError(name, place, "unknown property type " + quote(word));
      p.type = *type;
      if (!words.next(word)) throw InputError(name, place, "property without a name");
      p.name = std::string(word);
      elements.back().properties.push_back(std::move(p));
    } else if (word == "end_header") {
      ended = true;
    } else {
      throw InputError(name, place, "unknown header line starting with " + quote(word));
    }
  }
  if (!ended) throw InputError(name, line_place(lines.number()), "header has no end_header");
  if (!encoding) throw InputError(name, "header", "no format line");

  const Element* vertex = nullptr;
  const Element* face = nullptr;
  for (const Element& e : elements) {
    if (e.name == "vertex") {
      if (vertex) throw InputError(name, line_place(e.header_line), "a second vertex element");
      vertex = &e;
    }
    if (e.name == "face") {
      if (face) throw InputError(name, line_place(e.header_line), "a second face element");
      face = &e;
    }
  }
  if (!vertex) throw InputError(name, "header", "no vertex element");
  // Which coordinate each vertex property holds (-1: none); x, y and z exactly once each.
  std::vector<int> axis(vertex->properties.size(), -1);
  int seen[3] = {0, 0, 0};
  for (std::size_t i = 0; i < vertex->properties.size(); ++i) {
    const Property& p = vertex->properties[i];
    if (role_of(*vertex, p) != Role::Coordinate) continue;
    axis[i] = p.name[0] - 'x';
    if (++seen[axis[i]] > 1)
      throw InputError(name, line_place(vertex->header_line),
                       "vertex element has the property " + quote(p.name) + " twice");
  }
  if (!seen[0] || !seen[1] || !seen[2])
    throw InputError(name, "header", "vertex element lacks x, y and z properties");
  if (face) {
    int lists = 0;
    for (const Property& p : face->properties)
      lists += role_of(*face, p) == Role::FaceIndices;
    if (lists == 0) throw InputError(name, "header", "face element lacks a vertex_indices list");
    if (lists > 1) throw InputError(name, "header", "face element has two vertex index lists");
  }

  // Header claims against the size of the body: every record needs its fixed part (binary) or
  // at least one character per value (ASCII). Smaller shortfalls are found by the walk.
  const std::size_t body = bytes.size() - lines.offset();
  std::size_t needed = 0;
  for (const Element& e : elements) {
    std::size_t per_record = 0;
    for (const Property& p : e.properties)
      per_record += *encoding == Encoding::Ascii ? 1 : (p.list ? p.count_type.bytes : p.type.bytes);
    if (per_record > 0 && e.count > (body - std::min(body, needed)) / per_record)
      throw InputError(name, line_place(e.header_line),
                       "header claims " + std::to_string(e.count) + " " + quote(e.name)
                           + " elements, but only " + std::to_string(body)
                           + " bytes follow the header (truncated file or corrupt header)");
    needed += per_record * e.count;
  }

  BodyWalker walk(bytes, lines.offset(), lines.number() + 1, *encoding, name);
  FileLayout layout;
  layout.binary = *encoding != Encoding::Ascii;
  if (layout.binary) layout.place_unit = "face";
  // Every element with properties passed the size check above, so these counts are bounded
  // by the file's size.
  soup.positions.assign(vertex->count, glm::vec3(0.f));
  if (face) {
    soup.offsets.reserve(face->count + 1);
    soup.places.reserve(face->count);
  }
  for (const Element& e : elements) {
    if (e.properties.empty()) continue;  // records without values: nothing to read
    const bool is_vertex = &e == vertex;
    for (std::size_t r = 0; r < e.count; ++r) {
      for (std::size_t pi = 0; pi < e.properties.size(); ++pi) {
        const Property& p = e.properties[pi];
        const Role role = role_of(e, p);
        const ValueName what{e, r, p};
        if (!p.list) {
          const double v = walk.value(p.type, what);
          if (role == Role::Coordinate && !std::isfinite(v))
            throw InputError(name, walk.place(),
                             "vertex " + std::to_string(r) + " has a non-finite " + p.name);
          if (is_vertex && axis[pi] >= 0
              && !to_coordinate(v, soup.positions[r][glm::length_t(axis[pi])]))
            throw InputError(name, walk.place(),
                             "vertex " + std::to_string(r) + " has " + p.name
                                 + " beyond single precision (±3.4e38)");
          continue;
        }
        const double count = walk.value(p.count_type, ValueName{e, r, p, " (list length)"});
        const std::size_t item_bytes = *encoding == Encoding::Ascii ? 2 : p.type.bytes;
        if (!std::isfinite(count) || count != std::floor(count))
          throw InputError(name, walk.place(),
                           what.text() + " has a list length that is not a whole number");
        if (count < 0 || count > double(walk.remaining() / item_bytes + 1))
          throw InputError(name, walk.place(),
                           what.text() + " claims a list of " + number_text(count)
                               + " items, more than the rest of the file holds");
        if (role == Role::FaceIndices && count < 3)
          throw InputError(name, walk.place(),
                           "face " + std::to_string(r) + " has " + number_text(count)
                               + " corners; a face needs at least 3");
        for (std::size_t i = 0; i < static_cast<std::size_t>(count); ++i) {
          const double v = walk.value(p.type, what);
          if (role != Role::FaceIndices) continue;
          if (!(v >= 0 && v < double(vertex->count) && v == std::floor(v)))
            throw InputError(name, walk.place(),
                             "face " + std::to_string(r) + " refers to vertex " + number_text(v)
                                 + ", " + vertex_range(vertex->count));
          soup.add_corner(static_cast<Index>(v));
        }
        if (role == Role::FaceIndices) soup.end_polygon(layout.binary ? r : walk.line());
      }
    }
  }
  return layout;
}

}  // namespace glint::detail
