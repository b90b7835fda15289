// STL: binary (80-byte header, uint32 triangle count, 50 bytes per triangle) or ASCII
// ("solid", then "facet normal n n n / outer loop / vertex x y z ×3 / endloop / endfacet",
// "endsolid", read word by word: line breaks carry no meaning). The file size decides: a binary
// file's size is exactly 84 + 50·count; a binary header may itself begin with "solid", so the
// size rule comes first. STL stores every triangle's corners by value: corners at exactly the
// same position are one vertex (VertexWelder), so that neighbouring facets connect.

#include <cmath>
#include <cstring>
#include <string>
#include <unordered_map>

#include "glint/mesh/error.hpp"

#include "mesh_file_parse.hpp"
#include "text_scan.hpp"

namespace glint::detail {

namespace {

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if ((a[i] | 0x20) != (b[i] | 0x20)) return false;
  return true;
}

bool starts_with_solid(std::string_view bytes) {
  std::size_t i = 0;
  while (i < bytes.size() && is_space(bytes[i]))
    ++i;
  return iequals(bytes.substr(i, 5), "solid");
}

std::uint32_t read_u32_le(const char* p) {
  const auto* b = reinterpret_cast<const unsigned char*>(p);
  return std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16
         | std::uint32_t(b[3]) << 24;
}

float read_f32_le(const char* p) {
  const std::uint32_t bits = read_u32_le(p);
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}

// Joins corners with bit-identical coordinates (−0 and +0 are one position).
class VertexWelder {
 public:
  VertexWelder(PolygonSoup& soup, std::size_t triangles) : soup_(soup) {
    index_.reserve(3 * triangles);
    soup_.positions.reserve(3 * triangles);
    soup_.corners.reserve(3 * triangles);
    soup_.offsets.reserve(triangles + 1);
    soup_.places.reserve(triangles);
  }
  void corner(float x, float y, float z) {
    const Key key{bits(x), bits(y), bits(z)};
    const auto [at, added] = index_.try_emplace(key, Index(soup_.positions.size()));
    if (added) soup_.positions.emplace_back(x, y, z);
    soup_.add_corner(at->second);
  }

 private:
  struct Key {
    std::uint32_t x, y, z;
    bool operator==(const Key&) const = default;
  };
  struct Hash {
    std::size_t operator()(const Key& k) const {
      return (std::size_t(k.x) * 0x9E3779B97F4A7C15ull) ^ (std::size_t(k.y) * 0xC2B2AE3D27D4EB4Full)
             ^ (std::size_t(k.z) * 0x165667B19E3779F9ull);
    }
  };
  static std::uint32_t bits(float f) {
    if (f == 0.f) f = 0.f;
    std::uint32_t b;
    std::memcpy(&b, &f, 4);
    return b;
  }
  PolygonSoup& soup_;
  std::unordered_map<Key, Index, Hash> index_;
};

FileLayout parse_binary(std::string_view bytes, const std::string& name, std::size_t triangles,
                        PolygonSoup& soup) {
  VertexWelder welder(soup, triangles);
  for (std::size_t t = 0; t < triangles; ++t) {
    const char* record = bytes.data() + 84 + 50 * t;
    float c[9];
    for (int k = 0; k < 9; ++k) {
      c[k] = read_f32_le(record + 12 + 4 * k);
      if (!std::isfinite(c[k]))
        throw InputError(name, "triangle " + std::to_string(t),
                         "vertex " + std::to_string(k / 3) + " has a non-finite coordinate");
    }
    for (int k = 0; k < 3; ++k)
      welder.corner(c[3 * k], c[3 * k + 1], c[3 * k + 2]);
    soup.end_polygon(t);
  }
  FileLayout layout;
  layout.binary = true;
  layout.place_unit = "facet";
  return layout;
}

class AsciiStl {
 public:
  AsciiStl(std::string_view bytes, const std::string& name, PolygonSoup& soup)
      : words_(bytes, 0, 1), name_(name), soup_(soup), welder_(soup, bytes.size() / 200) {}

  FileLayout parse() {
    FileLayout layout;
    std::string_view word;
    bool in_solid = false;
    while (words_.next(word)) {
      if (!in_solid) {
        if (!iequals(word, "solid")) fail("expected 'solid', found " + quote(word));
        words_.skip_line();  // the solid's name
        in_solid = true;
      } else if (iequals(word, "endsolid")) {
        words_.skip_line();
        in_solid = false;
      } else if (iequals(word, "facet")) {
        const std::size_t line = words_.line();
        facet();
        soup_.end_polygon(line);
      } else {
        fail("expected 'facet' or 'endsolid', found " + quote(word));
      }
    }
    if (in_solid) layout.warnings.push_back("ASCII STL ends without 'endsolid'");
    return layout;
  }

 private:
  [[noreturn]] void fail(const std::string& reason) const {
    throw InputError(name_, line_place(words_.line()), reason);
  }

  void expect(std::string_view keyword) {
    std::string_view word;
    if (!words_.next(word))
      fail("file ends where '" + std::string(keyword) + "' was expected (truncated)");
    if (!iequals(word, keyword))
      fail("expected '" + std::string(keyword) + "', found " + quote(word));
  }

  // Reads `count` numbers into `out` (may be null: the facet normal, which is not used and may
  // be anything a writer produced, NaN included).
  void numbers(int count, float* out) {
    std::string_view word;
    for (int i = 0; i < count; ++i) {
      double x;
      if (!words_.next(word)) fail("file ends inside a facet (truncated)");
      if (out ? !parse_finite(word, x) : !parse_double(word, x))
        fail(quote(word) + (out ? " is not a finite number" : " is not a number"));
      if (out && !to_coordinate(x, out[i]))
        fail(quote(word) + " is beyond single precision (±3.4e38)");
    }
  }

  void facet() {
    expect("normal");
    numbers(3, nullptr);
    expect("outer");
    expect("loop");
    for (int v = 0; v < 3; ++v) {
      expect("vertex");
      float p[3];
      numbers(3, p);
      welder_.corner(p[0], p[1], p[2]);
    }
    expect("endloop");
    expect("endfacet");
  }

  WordStream words_;
  const std::string& name_;
  PolygonSoup& soup_;
  VertexWelder welder_;
};

bool is_text(std::string_view bytes) {
  return bytes.find('\0') == std::string_view::npos;
}

}  // namespace

FileLayout parse_stl(std::string_view bytes, const std::string& name, PolygonSoup& soup) {
  if (bytes.size() >= 84) {
    const std::size_t triangles = read_u32_le(bytes.data() + 80);
    if (bytes.size() == 84 + 50 * triangles) return parse_binary(bytes, name, triangles, soup);
    // A header beginning with "solid" makes a binary file look like ASCII: binary data in it
    // tells them apart, and the binary reading's own error is the one that explains.
    if (!starts_with_solid(bytes) || !is_text(bytes))
      throw InputError(name, "header",
                       "binary STL header claims " + std::to_string(triangles)
                           + " triangles, which need " + std::to_string(84 + 50 * triangles)
                           + " bytes, but the file has " + std::to_string(bytes.size())
                           + " (truncated file or corrupt header)");
  } else if (!starts_with_solid(bytes)) {
    throw InputError(name, "", "not an STL file: too short for binary STL and no 'solid' keyword");
  }
  require_text(bytes, name, "ASCII STL");
  return AsciiStl(bytes, name, soup).parse();
}

}  // namespace glint::detail
