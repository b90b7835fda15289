#include "glint/render/image.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <fstream>
#include <png.h>

#include "glint/io/atomic_file.hpp"
#include "glint/mesh/error.hpp"

namespace glint {

Image make_image(int width, int height, std::uint8_t r, std::uint8_t g, std::uint8_t b,
                 std::uint8_t a) {
  Image image;
  image.width = width;
  image.height = height;
  image.rgba.resize(std::size_t(width) * height * 4);
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    image.rgba[i] = r;
    image.rgba[i + 1] = g;
    image.rgba[i + 2] = b;
    image.rgba[i + 3] = a;
  }
  return image;
}

namespace {

std::uint32_t big_endian(const unsigned char* p) {
  return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | p[3];
}

// Signature and image header, checked before libpng sees the data, for messages that say what
// is wrong and so that no decoder allocates what a corrupt header claims.
void check_png_header(const std::string& name, std::string_view bytes) {
  if (bytes.empty()) throw InputError(name, "", "file is empty");
  static const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() < 8 || std::memcmp(bytes.data(), signature, 8) != 0)
    throw InputError(name, "header", "not a PNG file (wrong signature)");
  if (bytes.size() < 33 || std::memcmp(bytes.data() + 12, "IHDR", 4) != 0)
    throw InputError(name, "header", "truncated PNG: no image header");
  const auto* head = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::uint32_t width = big_endian(head + 16), height = big_endian(head + 20);
  if (width == 0 || height == 0 || width > kMaxImageSide || height > kMaxImageSide)
    throw InputError(name, "header",
                     "image is " + std::to_string(width) + " × " + std::to_string(height)
                         + " pixels; sides must be between 1 and " + std::to_string(kMaxImageSide));
}

// The chunks libpng is given: every chunk's length checked against the bytes that follow, and
// only those that decide the pixels (image data, palette, transparency, colour space). Text
// and profile chunks are dropped unread: their compressed payloads are what a small file can
// inflate without bound, and a length beyond the file made libpng allocate it whole.
std::string pixel_chunks(const std::string& name, std::string_view bytes) {
  static constexpr std::array<const char*, 9> kKept = {"IHDR", "PLTE", "tRNS", "gAMA", "cHRM",
                                                       "sRGB", "sBIT", "IDAT", "IEND"};
  std::string kept(bytes.substr(0, 8));
  std::size_t at = 8;
  while (at < bytes.size()) {
    if (bytes.size() - at < 8)
      throw InputError(name, "byte " + std::to_string(at), "truncated PNG: a chunk is cut off");
    const auto* p = reinterpret_cast<const unsigned char*>(bytes.data() + at);
    const std::uint32_t length = big_endian(p);
    const std::string type(bytes.substr(at + 4, 4));
    const std::size_t after = bytes.size() - at - 8;  // its data and CRC must fit here
    if (after < 4 || length > after - 4)
      throw InputError(name, "byte " + std::to_string(at),
                       "truncated PNG: chunk '" + type + "' claims " + std::to_string(length)
                           + " bytes, the file holds " + std::to_string(after)
                           + " after its header");
    if (std::find_if(kKept.begin(), kKept.end(), [&](const char* k) { return type == k; })
        != kKept.end())
      kept.append(bytes.substr(at, 12 + std::size_t(length)));
    at += 12 + std::size_t(length);
    if (type == "IEND") break;
  }
  return kept;
}

}  // namespace

Image read_png(const std::filesystem::path& file, bool* has_alpha) {
  const std::string name = file.string();
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw InputError(name, "", "no such file");
  if (std::filesystem::is_directory(file, ec))
    throw InputError(name, "", "is a folder, not a PNG file");
  const auto size = std::filesystem::file_size(file, ec);
  if (ec) throw InputError(name, "", "cannot read the file size: " + ec.message());
  constexpr std::uintmax_t kMaxBytes = std::uintmax_t{512} << 20;
  if (size > kMaxBytes) throw InputError(name, "", "file is larger than 512 MiB");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(name, "", "cannot be opened");
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  return decode_png(bytes, name, has_alpha);
}

Image decode_png(std::string_view file_bytes, const std::string& name, bool* has_alpha) {
  check_png_header(name, file_bytes);
  const std::string bytes = pixel_chunks(name, file_bytes);

  // libpng's simplified API reports every problem through png_image::message, without longjmp.
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&png, bytes.data(), bytes.size()))
    throw InputError(name, "", std::string("corrupt PNG: ") + png.message);
  if (has_alpha) *has_alpha = (png.format & PNG_FORMAT_FLAG_ALPHA) != 0;
  png.format = PNG_FORMAT_RGBA;
  Image image = make_image(int(png.width), int(png.height));
  if (!png_image_finish_read(&png, nullptr, image.rgba.data(), 0, nullptr)) {
    const std::string why = png.message;
    png_image_free(&png);
    throw InputError(name, "", "corrupt PNG: " + why);
  }
  return image;
}

std::string encode_png(const Image& image, const std::string& name, PngEffort effort) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (effort == PngEffort::Fast) png.flags |= PNG_IMAGE_FLAG_FAST;
  png.width = png_uint_32(image.width);
  png.height = png_uint_32(image.height);
  png.format = PNG_FORMAT_RGBA;
  png_alloc_size_t bytes = 0;
  if (!png_image_write_to_memory(&png, nullptr, &bytes, 0, image.rgba.data(), 0, nullptr))
    throw InputError(name, "", std::string("cannot encode PNG: ") + png.message);
  std::string encoded(bytes, '\0');
  if (!png_image_write_to_memory(&png, encoded.data(), &bytes, 0, image.rgba.data(), 0, nullptr))
    throw InputError(name, "", std::string("cannot encode PNG: ") + png.message);
  encoded.resize(bytes);
  return encoded;
}

void write_png(const Image& image, const std::filesystem::path& file, PngEffort effort) {
  const std::string encoded = encode_png(image, file.string(), effort);
  write_file_atomically(
      file, [&](std::ostream& out) { out.write(encoded.data(), std::streamsize(encoded.size())); });
}

Image reduced_copy(const Image& image, int max_side) {
  const int longest = std::max(image.width, image.height);
  if (max_side <= 0 || longest <= max_side) return image;
  const int k = (longest + max_side - 1) / max_side;
  const int w = (image.width + k - 1) / k, h = (image.height + k - 1) / k;
  Image out = make_image(w, h, 0, 0, 0, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint64_t alpha = 0, count = 0, rgb[3] = {0, 0, 0};
      for (int sy = y * k; sy < std::min(image.height, (y + 1) * k); ++sy)
        for (int sx = x * k; sx < std::min(image.width, (x + 1) * k); ++sx) {
          const std::uint8_t* p = image.pixel(sx, sy);
          for (int c = 0; c < 3; ++c)
            rgb[c] += std::uint64_t(p[c]) * p[3];
          alpha += p[3];
          ++count;
        }
      std::uint8_t* q = out.pixel(x, y);
      for (int c = 0; c < 3; ++c)
        q[c] = alpha ? std::uint8_t((rgb[c] + alpha / 2) / alpha) : std::uint8_t(0);
      q[3] = std::uint8_t((alpha + count / 2) / count);
    }
  return out;
}

}  // namespace glint
