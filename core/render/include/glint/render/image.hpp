#pragma once
// RGBA8 images, stored top row first, and PNG input/output through libpng's simplified API (VTK's
// PNG reader crashes on truncated files). A bad file throws glint::InputError naming it and the
// reason.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace glint {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width × height × 4, top row first

  std::uint8_t* pixel(int x, int y) { return rgba.data() + (std::size_t(y) * width + x) * 4; }
  const std::uint8_t* pixel(int x, int y) const {
    return rgba.data() + (std::size_t(y) * width + x) * 4;
  }
};

Image make_image(int width, int height, std::uint8_t r = 0, std::uint8_t g = 0, std::uint8_t b = 0,
                 std::uint8_t a = 255);

// Largest side accepted on input (a highlight texture is never this large).
inline constexpr int kMaxImageSide = 8192;

// `has_alpha`, when given, says whether the file had an alpha channel (or transparency); without
// one every pixel reads as opaque.
Image read_png(const std::filesystem::path& file, bool* has_alpha = nullptr);
// The same from bytes held in memory; `name` is the file named in an error.
Image decode_png(std::string_view bytes, const std::string& name, bool* has_alpha = nullptr);
// The PNG bytes of an image; `name` is the file named in an error.
std::string encode_png(const Image& image, const std::string& name);
// Writes atomically (temporary file, then rename).
void write_png(const Image& image, const std::filesystem::path& file);

}  // namespace glint
