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

// Largest side of a texture as the renderer draws it. A highlight covers a few hundred pixels
// on screen; an 8192² import drawn at full size cost seconds and gigabytes (the GL copy, VTK's
// copy, the sampler's misses) for nothing visible. The document keeps the full image for
// painting and saving; the renderer uploads reduced_copy(image, kMaxDisplayTextureSide).
inline constexpr int kMaxDisplayTextureSide = 2048;

// The image shrunk by the smallest whole factor k that brings both sides to ≤ max_side: each
// pixel the average of a k × k box (clipped at the right and bottom edges), colour weighted by
// alpha so transparent pixels lend no colour to the edge. An image already small enough comes
// back as it is.
Image reduced_copy(const Image& image, int max_side);

// `has_alpha`, when given, says whether the file had an alpha channel (or transparency); without
// one every pixel reads as opaque.
Image read_png(const std::filesystem::path& file, bool* has_alpha = nullptr);
// The same from bytes held in memory; `name` is the file named in an error.
Image decode_png(std::string_view bytes, const std::string& name, bool* has_alpha = nullptr);
// How hard zlib works: Small (the default) or Fast — several times quicker, files somewhat
// larger, the same pixels (batch frames, written while the next frame renders).
enum class PngEffort { Small, Fast };
// The PNG bytes of an image; `name` is the file named in an error.
std::string encode_png(const Image& image, const std::string& name,
                       PngEffort effort = PngEffort::Small);
// Writes atomically (temporary file, then rename).
void write_png(const Image& image, const std::filesystem::path& file,
               PngEffort effort = PngEffort::Small);

}  // namespace glint
