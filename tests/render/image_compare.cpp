#include "image_compare.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

namespace glint::test {

ImageDifference compare_images(const Image& actual, const Image& expected, int tolerance) {
  ImageDifference d;
  if (actual.width != expected.width || actual.height != expected.height) {
    d.size_mismatch = true;
    return d;
  }
  for (int y = 0; y < actual.height; ++y)
    for (int x = 0; x < actual.width; ++x) {
      const std::uint8_t* a = actual.pixel(x, y);
      const std::uint8_t* e = expected.pixel(x, y);
      int worst = 0;
      for (int c = 0; c < 4; ++c)
        worst = std::max(worst, std::abs(int(a[c]) - int(e[c])));
      d.largest_difference = std::max(d.largest_difference, worst);
      if (worst > tolerance) ++d.failing_pixels;
    }
  d.failing_fraction = double(d.failing_pixels) / double(std::max(1, actual.width * actual.height));
  return d;
}

Image difference_image(const Image& actual, const Image& expected, int tolerance) {
  Image out = make_image(expected.width, expected.height);
  for (int y = 0; y < expected.height; ++y)
    for (int x = 0; x < expected.width; ++x) {
      const std::uint8_t* e = expected.pixel(x, y);
      std::uint8_t* o = out.pixel(x, y);
      bool fails = x >= actual.width || y >= actual.height;
      if (!fails) {
        const std::uint8_t* a = actual.pixel(x, y);
        for (int c = 0; c < 4; ++c)
          fails |= std::abs(int(a[c]) - int(e[c])) > tolerance;
      }
      if (fails) {
        o[0] = 255;
        o[1] = o[2] = 0;
      } else {
        for (int c = 0; c < 3; ++c)
          o[c] = static_cast<std::uint8_t>(e[c] / 3);
      }
      o[3] = 255;
    }
  return out;
}

std::string test_output_path(const std::string& file) {
  const std::filesystem::path folder(GLINT_TEST_OUTPUT_DIR);
  std::filesystem::create_directories(folder);
  return (folder / file).string();
}

::testing::AssertionResult matches_baseline(const Image& actual, const std::string& name,
                                            int tolerance, double max_failing_fraction) {
  const std::filesystem::path baseline =
      std::filesystem::path(GLINT_BASELINE_DIR) / (name + ".png");
  const char* update = std::getenv("GLINT_UPDATE_BASELINES");
  if (update && std::string(update) == "1") {
    write_png(actual, baseline);
    return ::testing::AssertionSuccess() << "baseline " << baseline << " rewritten";
  }
  const std::string candidate = test_output_path(name + ".png");
  if (!std::filesystem::exists(baseline)) {
    write_png(actual, candidate);
    return ::testing::AssertionFailure()
           << "no baseline " << baseline << "; the rendered image is in " << candidate
           << " (GLINT_UPDATE_BASELINES=1 accepts it)";
  }
  const Image expected = read_png(baseline);
  const ImageDifference d = compare_images(actual, expected, tolerance);
  if (!d.size_mismatch && d.failing_fraction <= max_failing_fraction)
    return ::testing::AssertionSuccess();
  write_png(actual, candidate);
  const std::string diff = test_output_path(name + ".diff.png");
  write_png(difference_image(actual, expected, tolerance), diff);
  if (d.size_mismatch)
    return ::testing::AssertionFailure()
           << name << ": size " << actual.width << "×" << actual.height
           << " differs from the baseline's " << expected.width << "×" << expected.height
           << "; rendered image: " << candidate;
  return ::testing::AssertionFailure()
         << name << ": " << d.failing_pixels << " pixels (" << 100.0 * d.failing_fraction
         << " %) differ by more than " << tolerance << " (largest " << d.largest_difference
         << "), allowed " << 100.0 * max_failing_fraction << " %; see " << candidate << " and "
         << diff;
}

bool covered(const Image& mask, int x, int y) {
  return mask.pixel(x, y)[0] > 127;
}

std::size_t covered_pixels(const Image& mask) {
  std::size_t n = 0;
  for (int y = 0; y < mask.height; ++y)
    for (int x = 0; x < mask.width; ++x)
      n += covered(mask, x, y);
  return n;
}

double intersection_over_union(const Image& a, const Image& b) {
  std::size_t both = 0, either = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const bool ca = covered(a, x, y), cb = covered(b, x, y);
      both += ca && cb;
      either += ca || cb;
    }
  return either == 0 ? 1.0 : double(both) / double(either);
}

}  // namespace glint::test
