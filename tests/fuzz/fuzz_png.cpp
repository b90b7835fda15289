// Texture import: any bytes are refused with InputError or decoded into an image of the size
// its header claims, within the documented limit.
#include <cstddef>
#include <cstdint>

#include "glint/render/image.hpp"

#include "fuzz_harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace glint;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  fuzz::refuse_clearly([&] {
    const Image image = decode_png(bytes, "input.png");
    fuzz::require(image.width > 0 && image.height > 0 && image.width <= kMaxImageSide
                      && image.height <= kMaxImageSide,
                  "an image size outside the limit was accepted");
    fuzz::require(image.rgba.size() == std::size_t(image.width) * std::size_t(image.height) * 4,
                  "the pixel buffer does not match the size");
  });
  return 0;
}
