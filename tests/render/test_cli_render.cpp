// `glint render` as users run it: images of the requested size, masks that hold the highlights,
// and one error line for bad input or a missing display.

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <unistd.h>
#include <utility>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "glint/render/image.hpp"

#include "command_run.hpp"
#include "image_compare.hpp"
#include "models.hpp"

namespace glint::test {
namespace {

using CliRun = CommandRun;

CliRun run(const std::string& arguments, const std::string& env = "") {
  return run_command(env + " " + std::string(GLINT_CLI) + " " + arguments,
                     test_output_path("cli-render-" + std::to_string(::getpid()) + ".err"));
}

const std::string kBear = " --light 0.4,0.6,1 --view 0,0,1 ";

TEST(CliRender, EveryMethodWritesTheImageAndItsMask) {
  for (const char* method : {"toon", "projective", "anjyo", "compare"}) {
    SCOPED_TRACE(method);
    const std::string out = test_output_path(std::string("cli-") + method + ".png");
    const std::string mask = test_output_path(std::string("cli-") + method + "-mask.png");
    const CliRun r =
        run("render " + model_path("cgal/bear.off").string() + kBear + "--method " + method
            + " --size 320,200 --out " + out + " --mask-out " + mask + " --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["method"], method);
    EXPECT_GT(j["frame_ms"].get<double>(), 0.0);
    EXPECT_GT(j["silhouette_edges"].get<int>(), 0);
    const Image image = read_png(out), m = read_png(mask);
    EXPECT_EQ(image.width, 320);
    EXPECT_EQ(image.height, 200);
    EXPECT_EQ(m.width, 320);
    if (std::string(method) == "toon") {
      EXPECT_EQ(covered_pixels(m), 0u);
      EXPECT_TRUE(j["layers"].empty());
    } else {
      EXPECT_GT(covered_pixels(m), 20u);
    }
  }
}

// The model's pixels: anything that is not the background colour.
struct Extent {
  int min_x = 1 << 30, max_x = -1, min_y = 1 << 30, max_y = -1;
};

Extent model_extent(const Image& image) {
  const std::uint8_t* bg = image.pixel(0, 0);
  Extent e;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      if (std::abs(p[0] - bg[0]) + std::abs(p[1] - bg[1]) + std::abs(p[2] - bg[2]) < 12) continue;
      e.min_x = std::min(e.min_x, x), e.max_x = std::max(e.max_x, x);
      e.min_y = std::min(e.min_y, y), e.max_y = std::max(e.max_y, y);
    }
  return e;
}

TEST(CliRender, PortraitAndLandscapeImagesFrameTheWholeModel) {
  for (const auto& [w, h] : {std::pair{300, 1200}, std::pair{1200, 300}, std::pair{400, 400}}) {
    SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
    const std::string out = test_output_path("cli-frame-" + std::to_string(w) + ".png");
    // --view frames the model (an --eye is the user's own camera and is not framed).
    for (const char* view : {" --view 0,0,1 ", " --view 1,0.2,0.3 "}) {
      SCOPED_TRACE(view);
      const CliRun r =
          run("render " + model_path("cgal/bear.off").string() + " --light 0.4,0.6,1" + view
              + "--size " + std::to_string(w) + "," + std::to_string(h) + " --out " + out);
      ASSERT_EQ(r.status, 0) << r.err;
      const Image image = read_png(out);
      const Extent e = model_extent(image);
      ASSERT_GE(e.max_x, 0) << "no model drawn";
      // Clear of every border: nothing of the bear is cut away.
      EXPECT_GT(e.min_x, 0);
      EXPECT_LT(e.max_x, w - 1);
      EXPECT_GT(e.min_y, 0);
      EXPECT_LT(e.max_y, h - 1);
    }
  }
}

TEST(CliRender, OffsetsMoveTheProjectedHighlight) {
  const std::string a = test_output_path("cli-offset-a.png"),
                    b = test_output_path("cli-offset-b.png");
  const std::string common = "render " + model_path("cgal/bear.off").string() + kBear
                             + "--texture builtin:disc --size 240,240 --out /dev/null --mask-out ";
  ASSERT_EQ(run(common + a).status, 0);
  ASSERT_EQ(run(common + b + " --offset 0.8,0").status, 0);
  const Image ma = read_png(a), mb = read_png(b);
  double ax = 0, bx = 0, na = 0, nb = 0;
  for (int y = 0; y < 240; ++y)
    for (int x = 0; x < 240; ++x) {
      if (covered(ma, x, y)) ax += x, ++na;
      if (covered(mb, x, y)) bx += x, ++nb;
    }
  ASSERT_GT(na, 0);
  ASSERT_GT(nb, 0);
  EXPECT_GT(std::abs(bx / nb - ax / na), 2.0) << "the highlights did not move";
}

// A wide texture is drawn at its aspect in every layer's footprint: the projector of each layer
// keeps its width and halves its height against the same layers with a square texture, and the
// JSON reports that frame (the one the texture is drawn with).
TEST(CliRender, AWideTextureKeepsItsAspectInEveryFootprint) {
  const std::string square = test_output_path("cli-texture-square.png"),
                    wide = test_output_path("cli-texture-wide.png");
  write_png(make_image(64, 64, 255, 255, 255, 255), square);
  write_png(make_image(128, 64, 255, 255, 255, 255), wide);
  const std::string common = "render " + model_path("cgal/bear.off").string() + kBear
                             + "--size 240,240 --out /dev/null --json --texture ";
  const CliRun a = run(common + square), b = run(common + wide);
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  const auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  ASSERT_EQ(ja["layers"].size(), jb["layers"].size());
  ASSERT_GT(ja["layers"].size(), 0u);
  for (std::size_t i = 0; i < ja["layers"].size(); ++i) {
    const auto sa = ja["layers"][i]["size"], sb = jb["layers"][i]["size"];
    EXPECT_NEAR(sb[0].get<double>(), sa[0].get<double>(), 1e-6 * sa[0].get<double>()) << i;
    EXPECT_NEAR(sb[1].get<double>(), 0.5 * sa[1].get<double>(), 1e-6 * sa[1].get<double>()) << i;
  }
}

void expect_error_line(const CliRun& r, int status, const std::string& start) {
  EXPECT_EQ(r.status, status) << r.err;
  EXPECT_EQ(r.err.rfind("error: " + start, 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(CliRender, BadInputAndOptionsGiveOneErrorLine) {
  const std::string bear = "render " + model_path("cgal/bear.off").string() + kBear;
  const std::string garbage = test_output_path("garbage.png");
  std::ofstream(garbage) << "not a png";
  expect_error_line(run(bear + "--texture " + garbage + " --out /dev/null"), 1, garbage + ": ");
  expect_error_line(run(bear + "--texture builtin:comet --out /dev/null"), 2, "--texture: ");
  expect_error_line(run(bear + "--method shiny --out /dev/null"), 2, "--method: ");
  expect_error_line(run(bear + "--anjyo scale=1 --out /dev/null"), 2, "--anjyo: ");
  expect_error_line(run(bear + "--anjyo twist=3 --out /dev/null"), 2, "--anjyo: ");
  expect_error_line(run(bear + "--size 10,10 --out /dev/null"), 2, "--size: ");
  expect_error_line(run(bear + "--background red --out /dev/null"), 2, "--background: ");
  expect_error_line(run(bear), 2, "--out: ");
  expect_error_line(run(bear + "--out /nonexistent-folder/x.png"), 1,
                    "/nonexistent-folder/x.png: ");
  expect_error_line(
      run("render " + test_data_path("bad/nan.off").string() + kBear + "--out /dev/null"), 1,
      test_data_path("bad/nan.off").string() + ": ");
}

TEST(CliRender, WithoutADisplayItSaysHowToGetOne) {
  const CliRun r = run("render " + model_path("cgal/bear.off").string() + kBear + "--out /dev/null",
                       "env -u DISPLAY");
  expect_error_line(r, 4, "render: ");
  EXPECT_NE(r.err.find("xvfb-run -a"), std::string::npos);
}

}  // namespace
}  // namespace glint::test
