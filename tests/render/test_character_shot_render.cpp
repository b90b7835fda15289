// A character's clip rendered and baked by the CLI: each frame drawn in its pose, the highlight
// riding on the part it sits on. The character is two unit spheres, Head at (−1.5, 0, 0) and
// Sword at (1.5, 0, 0); its clip "Leap" holds the Sword still until 0.5 s (frame 13 at 24
// frames/s), then moves it within one frame to (−1.5, 4, 0). Lit and seen from +z, the layer
// (anchored on the Sword on frame 1) shows its star at the Sword's front pole, (1.5, 0, 1), then
// (−1.5, 4, 1). The camera looks along −z at (0, 2, 0), 5 units above and below the centre:
// 20 pixels a unit in a 200 × 200 image.

#include <cmath>
#include <fstream>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "glint/character/clip_poses.hpp"
#include "glint/io/mesh_io.hpp"
#include "glint/io/sidecar.hpp"
#include "glint/render/image.hpp"

#include "command_run.hpp"
#include "gltf_writer.hpp"
#include "image_compare.hpp"

namespace glint::test {
namespace {

namespace fs = std::filesystem;

struct LeapShot {
  fs::path dir = fs::temp_directory_path() / ("glint-leap-render-" + std::to_string(::getpid()));
  fs::path sidecar = dir / "leap.glint.json";

  LeapShot() {
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(dir / "leap.gltf") << leaping_sword_character(3);
    save_sidecar(leaping_sword_document(load_mesh(dir / "leap.gltf").scene), sidecar);
  }
  ~LeapShot() {
    std::error_code ignored;
    fs::remove_all(dir, ignored);
  }
};

CommandRun run(const std::string& arguments) {
  return run_command(std::string(GLINT_CLI) + " " + arguments,
                     test_output_path("leap-render-" + std::to_string(::getpid()) + ".err"));
}

// The front pole of the Sword on a frame, in image pixels (x right, y down).
std::pair<double, double> pole_pixel(int frame) {
  const double x = frame <= 13 ? 1.5 : -1.5, y = frame <= 13 ? 0 : 4;
  return {100 + 20 * x, 100 - 20 * (y - 2)};
}

bool is_background(const Image& image, int x, int y) {
  const std::uint8_t* bg = image.pixel(0, 0);
  const std::uint8_t* p = image.pixel(x, y);
  return std::abs(p[0] - bg[0]) + std::abs(p[1] - bg[1]) + std::abs(p[2] - bg[2]) < 12;
}

TEST(CharacterShotRender, EachFrameIsDrawnInItsPoseWithTheStarOnTheSword) {
  const LeapShot shot;
  const std::string frames = (shot.dir / "f_%02d.png").string();
  const std::string masks = (shot.dir / "m_%02d.png").string();
  const CommandRun r = run("render --sidecar '" + shot.sidecar.string() + "' --size 200,200 --out '"
                           + frames + "' --mask-out '" + masks + "' --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("frame 25 (25 of 25)"), std::string::npos) << r.err;
  for (const int f : {1, 13, 14, 25}) {
    SCOPED_TRACE(f);
    char name[16];
    std::snprintf(name, sizeof name, "%02d", f);
    const Image image = read_png(shot.dir / ("f_" + std::string(name) + ".png"));
    const Image mask = read_png(shot.dir / ("m_" + std::string(name) + ".png"));
    const auto [px, py] = pole_pixel(f);
    // The Sword is drawn where the pose put it, and nowhere it was before.
    EXPECT_FALSE(is_background(image, int(px), int(py)));
    const auto [other_x, other_y] = pole_pixel(f <= 13 ? 25 : 1);
    EXPECT_TRUE(is_background(image, int(other_x), int(other_y)));
    double sx = 0, sy = 0, n = 0;
    for (int y = 0; y < mask.height; ++y)
      for (int x = 0; x < mask.width; ++x)
        if (covered(mask, x, y)) {
          sx += x + 0.5, sy += y + 0.5;
          ++n;
        }
    ASSERT_GT(n, 20.0) << "the star is drawn";
    // The star is symmetric about the pole, which faces the camera: its centroid lies within
    // two pixels of it.
    EXPECT_NEAR(sx / n, px, 2.0);
    EXPECT_NEAR(sy / n, py, 2.0);
  }
}

TEST(CharacterShotRender, TheBakedTrackFollowsTheSwordWithoutAJump) {
  const LeapShot shot;
  const fs::path out = shot.dir / "track.json";
  CommandRun r = run("keys export '" + shot.sidecar.string() + "' --out '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(out);
  const auto track = nlohmann::json::parse(in);
  ASSERT_EQ(track["samples"].size(), 25u);
  for (int f = 1; f <= 25; ++f) {
    const auto& star = track["samples"][f - 1]["layers"][0];
    ASSERT_TRUE(star["found"].get<bool>()) << f;
    EXPECT_FALSE(star["jumped"].get<bool>()) << f;
    const double x = f <= 13 ? 1.5 : -1.5, y = f <= 13 ? 0 : 4;
    EXPECT_NEAR(star["center"][0].get<double>(), x, 1e-3) << f;
    EXPECT_NEAR(star["center"][1].get<double>(), y, 1e-3) << f;
    EXPECT_NEAR(star["center"][2].get<double>(), 1.0, 1e-3) << f;
  }
  r = run("keys stability '" + shot.sidecar.string() + "' --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto report = nlohmann::json::parse(r.out);
  const auto& layer = report["layers"][0];
  EXPECT_EQ(layer["frames_found"], 25);
  EXPECT_TRUE(layer["jumps"].empty()) << layer.dump();
  // The leap carries the star 5 units in one frame, several times its size (0.57 units: 10 % of
  // the rest pose's diagonal), and is still no jump: the star stayed on its point of the Sword.
  EXPECT_GT(layer["largest_translation_sizes"].get<double>(), 5.0);
  EXPECT_EQ(layer["largest_translation_at"], 14);
  // Over the Sword's surface it never slid: the same pole, lit the same way, on every frame.
  EXPECT_LT(layer["largest_slide_sizes"].get<double>(), 0.01);
}

}  // namespace
}  // namespace glint::test
