#pragma once
// Image comparison for render tests: a per-channel tolerance and a largest fraction of pixels
// allowed to exceed it (vtkImageDifference's default threshold hides real differences). Size
// mismatches fail. On failure the rendered image and a diff image go to Testing/Temporary;
// GLINT_UPDATE_BASELINES=1 rewrites baselines deliberately, and a missing baseline fails and
// writes the candidate there.

#include <string>

#include <gtest/gtest.h>

#include "glint/render/image.hpp"

namespace glint::test {

struct ImageDifference {
  bool size_mismatch = false;
  std::size_t failing_pixels = 0;
  double failing_fraction = 0.0;
  int largest_difference = 0;  // over all channels
};

ImageDifference compare_images(const Image& actual, const Image& expected, int tolerance);
// Failing pixels in red over a darkened copy of the expected image.
Image difference_image(const Image& actual, const Image& expected, int tolerance);

// Compares with tests/render/baselines/NAME.png.
::testing::AssertionResult matches_baseline(const Image& actual, const std::string& name,
                                            int tolerance = 16,
                                            double max_failing_fraction = 0.002);

// Where tests leave images for people to look at: Testing/Temporary in the build folder.
std::string test_output_path(const std::string& file);

// Binary masks (white = covered): intersection over union, and the centroid of white pixels.
double intersection_over_union(const Image& a, const Image& b);
bool covered(const Image& mask, int x, int y);
std::size_t covered_pixels(const Image& mask);

}  // namespace glint::test
