// The glint executable as users run it: JSON on stdout, one error line on stderr, exit codes.

#include <cmath>
#include <cstdio>
#include <fstream>
#include <unistd.h>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "glint/character/rig.hpp"
#include "glint/io/mesh_io.hpp"
#include "glint/io/mesh_report.hpp"
#include "glint/io/sidecar.hpp"

#include "command_run.hpp"
#include "models.hpp"
#include "shapes.hpp"

namespace {

using CliRun = glint::test::CommandRun;

// `env`: variables for the command, e.g. for one that opens a window.
CliRun run(const std::string& arguments, const std::string& env = "") {
  return glint::test::run_command(env + " " + std::string(GLINT_CLI) + " " + arguments,
                                  std::filesystem::temp_directory_path()
                                      / ("glint-cli-" + std::to_string(::getpid()) + ".err"));
}

std::string model(const std::string& m) {
  return glint::test::model_path(m).string();
}

TEST(Cli, InfoReportsTheBear) {
  const CliRun r = run("info " + model("cgal/bear.off") + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["vertices"], 13826);
  EXPECT_EQ(j["faces"], 27648);
  EXPECT_EQ(j["edges"], 41472);  // closed: E = 3F/2
  EXPECT_EQ(j["boundary_edges"], 0);
  EXPECT_EQ(j["components"], 1);
  EXPECT_EQ(j["non_manifold_edges"], 0);
  EXPECT_EQ(j["degenerate_faces_removed"], 0);
  EXPECT_EQ(j["isolated_vertices"], 0);
  EXPECT_EQ(j["bbox"]["min"].size(), 3u);
  EXPECT_GT(j["mean_edge_length"].get<double>(), 0.0);
  EXPECT_TRUE(j["warnings"].is_array());
}

TEST(Cli, InfoListsACharactersPartsBonesAndClips) {
  // Model card of the Irrlicht ninja: 1,007 triangles in 2 meshes, 21 bones, one 300-frame clip
  // (the file gives no rate: 25 per second is assumed and said).
  const CliRun r = run("info " + model("irrlicht/ninja.b3d") + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["format"], "b3d");
  EXPECT_EQ(j["faces"], 1007);
  ASSERT_EQ(j["parts"].size(), 2u);
  EXPECT_EQ(j["parts"][0]["faces"].get<int>() + j["parts"][1]["faces"].get<int>(), 1007);
  EXPECT_EQ(j["parts"][0]["material"], "Material0");
  EXPECT_EQ(j["bones"], 21);
  EXPECT_EQ(j["morph_targets"], 0);
  ASSERT_EQ(j["clips"].size(), 1u);
  EXPECT_EQ(j["clips"][0]["ticks"], 300.0);
  EXPECT_DOUBLE_EQ(j["clips"][0]["duration_s"].get<double>(), 12.0);
  EXPECT_EQ(j["clips"][0]["rate_from_file"], false);
  // A mesh file has no parts to list.
  const auto bear = nlohmann::json::parse(run("info " + model("cgal/bear.off") + " --json").out);
  EXPECT_FALSE(bear.contains("parts"));
}

TEST(Cli, PoseWritesTheSkinnedMeshOfAFrame) {
  const std::string ninja = model("irrlicht/ninja.b3d");
  const auto out = std::filesystem::temp_directory_path() / "glint-cli-ninja-100.ply";
  const CliRun r = run("pose " + ninja + " --frame 100 --out " + out.string() + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  // Frame 100 at 24 frames per second is 99/24 s; the ninja's clip runs at 25 ticks a second.
  EXPECT_DOUBLE_EQ(j["time_s"].get<double>(), 99.0 / 24.0);
  EXPECT_DOUBLE_EQ(j["ticks"].get<double>(), 99.0 / 24.0 * 25.0);
  EXPECT_EQ(j["clip"]["name"], "clip 0");
  const glint::LoadedMesh character = glint::load_mesh(ninja);
  const glint::LoadedMesh posed = glint::load_mesh(out);
  ASSERT_EQ(posed.mesh.triangles, character.mesh.triangles);
  const auto expected = glint::posed_positions(
      character.scene.rig, glint::node_transforms(character.scene.rig, 0, 99.0 / 24.0 * 25.0));
  EXPECT_EQ(posed.mesh.positions, expected);  // 9 digits: every float reads back exactly
  double moved = 0;
  for (std::size_t v = 0; v < expected.size(); ++v)
    moved = std::max(moved, double(glm::distance(expected[v], character.mesh.positions[v])));
  EXPECT_GT(moved, 0.5);  // the ninja is 9.6 units tall and mid-move at frame 100
  std::filesystem::remove(out);

  EXPECT_EQ(run("pose " + ninja + " --frame 1 --time 0 --out x.ply").status, 2);
  EXPECT_EQ(run("pose " + ninja + " --frame 1").status, 2);
  const CliRun bad_clip = run("pose " + ninja + " --clip Walk --frame 1 --out x.ply");
  EXPECT_EQ(bad_clip.status, 2);
  EXPECT_NE(bad_clip.err.find("no clip 'Walk' (the file's clips: 'clip 0'"), std::string::npos)
      << bad_clip.err;
}

TEST(Cli, AMalformedSceneIsOneErrorLine) {
  const CliRun r = run("info " + model("assimp/bad/glTF2/RecursiveNodes/RecursiveNodes.gltf"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("RecursiveNodes.gltf"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("recursive reference"), std::string::npos) << r.err;
}

TEST(Cli, CurvatureWritesOneCsvRowPerVertex) {
  const auto csv = std::filesystem::temp_directory_path() / "glint-cli-curvature.csv";
  const CliRun r = run("curvature " + model("cgal/cow.off") + " --signed --radius 0.05 --out "
                       + csv.string() + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["vertices"], 2904);
  EXPECT_DOUBLE_EQ(j["radius"].get<double>(), 0.05);
  EXPECT_LE(j["kmin"]["min"].get<double>(), j["kmin"]["median"].get<double>());
  EXPECT_LE(j["kmin"]["median"].get<double>(), j["kmax"]["median"].get<double>());
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "vertex,x,y,z,kmin,kmax,emin_x,emin_y,emin_z,emax_x,emax_y,emax_z");
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 11);
  }
  EXPECT_EQ(rows, 2904u);
  std::filesystem::remove(csv);
}

TEST(Cli, ProbeReportsMaximaWithProjectors) {
  const CliRun r =
      run("probe " + model("cgal/bear.off") + " --light 0.3,0.5,1 --view 0,0,1 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& s = j["stats"];
  EXPECT_EQ(s["faces"], 27648);
  EXPECT_GE(s["after_facing_test"].get<int>(), s["after_direction_test"].get<int>());
  EXPECT_EQ(s["after_direction_test"], s["solved"]);
  ASSERT_FALSE(j["maxima"].empty());
  for (const auto& m : j["maxima"]) {
    const auto& p = m["projector"];
    double dot = 0;
    for (int k = 0; k < 3; ++k)
      dot += p["look"][k].get<double>() * m["normal"][k].get<double>();
    EXPECT_NEAR(dot, -1.0, 1e-5);  // look = −N
    EXPECT_GT(p["size"][0].get<double>(), 0.0);
    EXPECT_GE(m["bary"][0].get<double>(), 0.0);
  }
  // Brute force finds the same maxima.
  const CliRun b = run("probe " + model("cgal/bear.off")
                       + " --light 0.3,0.5,1 --view 0,0,1 --json --brute-force");
  ASSERT_EQ(b.status, 0);
  EXPECT_EQ(nlohmann::json::parse(b.out)["maxima"], j["maxima"]);
}

TEST(Cli, ProbeWithPerspectiveEyeAndPointLight) {
  const CliRun r = run("probe " + model("cgal/cow.off")
                       + " --light 2,2,3 --point-light --eye 0,0,3 --target 0,0,0 --exact --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const auto& m : j["maxima"])
    EXPECT_LE(m["residual"].get<double>(), 1e-5);
}

TEST(Cli, HumanReadableOutputWithoutJson) {
  const CliRun r = run("info " + model("cgal/cow.off"));
  ASSERT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("vertices: 2904"), std::string::npos);
}

void expect_error_line(const CliRun& r, int status, const std::string& start) {
  EXPECT_EQ(r.status, status) << r.err;
  EXPECT_TRUE(r.out.empty());
  EXPECT_EQ(r.err.rfind("error: " + start, 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "exactly one line: " << r.err;
}

TEST(Cli, BadInputGivesOneErrorLineAndExitsNonZero) {
  for (const auto& entry :
       std::filesystem::directory_iterator(glint::test::test_data_path("bad"))) {
    if (entry.path().filename() == "valid_triangle.off") continue;
    for (const char* command : {"info", "curvature"}) {
      const CliRun r = run(std::string(command) + " " + entry.path().string());
      expect_error_line(r, 1, entry.path().string() + ": ");
    }
    const CliRun p = run("probe " + entry.path().string() + " --light 0,0,1 --view 0,0,1 --json");
    expect_error_line(p, 1, entry.path().string() + ": ");
  }
}

TEST(Cli, BadCommandLinesExitWithStatusTwo) {
  const std::string bear = model("cgal/bear.off");
  expect_error_line(run("probe " + bear + " --view 0,0,1"), 2, "--light: ");
  expect_error_line(run("probe " + bear + " --light 1,2 --view 0,0,1"), 2, "--light: ");
  expect_error_line(run("probe " + bear + " --light 0,0,1"), 2, "--view: ");
  expect_error_line(run("probe " + bear + " --light 0,0,1 --view 0,0,1 --eye 1,1,1"), 2,
                    "--view: ");
  expect_error_line(run("probe " + bear + " --light 0,0,1 --view 0,0,1 --sigma 2"), 2, "--sigma: ");
  expect_error_line(run("probe " + bear + " --light 0,0,0 --view 0,0,1"), 2, "--light: ");
  expect_error_line(run("curvature " + bear + " --radius -1"), 2, "--radius: ");
  expect_error_line(run("curvature " + bear + " --radius nan"), 2, "--radius: ");
  expect_error_line(run("info " + bear + " --frobnicate"), 2, "--frobnicate: ");
  expect_error_line(run("info"), 2, "info: ");
  expect_error_line(run("transmogrify " + bear), 2, "transmogrify: ");
}

TEST(Cli, UnwritableCsvIsAnError) {
  expect_error_line(run("curvature " + model("cgal/cow.off") + " --out /nonexistent-folder/k.csv"),
                    1, "/nonexistent-folder/k.csv: ");
}

// glint check: every file in turn, every problem named with its place, status 1 when any file
// is unusable; a sidecar is checked with its model and its textures.
TEST(CliCheck, NamesEveryProblemOfEveryFile) {
  const auto folder = std::filesystem::temp_directory_path() / "glint-cli-check";
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  std::filesystem::copy_file(model("cgal/bear.off"), folder / "bear.off");
  auto document = nlohmann::ordered_json::parse(
      std::ifstream(glint::test::test_data_path("sidecar/valid.glint.json")));
  document["model"]["file"] = "bear.off";
  std::ofstream(folder / "good.glint.json") << document.dump(2);
  auto layer = document["layers"][0];
  layer["method"] = "projected-texture";
  layer["texture"] = "builtin:no-such-shape";
  layer["region"] = {{"kind", "faces"}, {"faces", {1, 2, 27648, 90000}}};
  auto second = layer;
  second["texture"] = "gone.png";
  second["region"] = {{"kind", "component"}, {"component", 50}};
  document["layers"] = {layer, second};
  std::ofstream(folder / "bad.glint.json") << document.dump(2);
  const std::string bad_mesh = glint::test::test_data_path("bad/nan.off").string();

  CliRun r = run("check " + (folder / "bear.off").string() + " "
                 + (folder / "good.glint.json").string() + " --json");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["ok"].get<bool>());
  EXPECT_EQ(j["files"][0]["faces"], 27648);
  EXPECT_TRUE(j["files"][1]["errors"].empty()) << j.dump(1);

  r = run("check " + bad_mesh + " " + (folder / "bad.glint.json").string() + " "
          + (folder / "bear.off").string() + " --json");
  EXPECT_EQ(r.status, 1);
  j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["ok"].get<bool>());
  ASSERT_EQ(j["files"].size(), 3u);
  EXPECT_FALSE(j["files"][0]["ok"].get<bool>());
  EXPECT_NE(j["files"][0]["errors"][0].get<std::string>().find("nan.off: line"), std::string::npos);
  const auto& doc = j["files"][1];
  // Built-in texture names are the renderer's: a core-only build (no `render` command) cannot
  // check them.
  const bool with_renderer = run("render x.off").err.find("unknown command") == std::string::npos;
  ASSERT_EQ(doc["errors"].size(), with_renderer ? 2u : 1u) << doc.dump(1);
  if (with_renderer) {
    EXPECT_EQ(
        doc["errors"][0].get<std::string>().rfind("/layers/0/texture: no built-in texture", 0), 0u);
  }
  const std::string missing = doc["errors"].back().get<std::string>();
  EXPECT_EQ(missing.rfind("/layers/1/texture: ", 0), 0u);
  EXPECT_NE(missing.find("gone.png: no such file"), std::string::npos);
  ASSERT_EQ(doc["warnings"].size(), 2u) << doc.dump(1);
  EXPECT_EQ(doc["warnings"][0].get<std::string>().rfind("/layers/0/region/faces: 2 of 4 faces", 0),
            0u);
  EXPECT_EQ(doc["warnings"][1].get<std::string>().rfind("/layers/1/region/component: part 51", 0),
            0u);
  EXPECT_TRUE(j["files"][2]["ok"].get<bool>());  // the files after a bad one are still checked
  std::filesystem::remove_all(folder);
}

TEST(Cli, HelpDescribesEveryCommand) {
  const CliRun r = run("--help");
  EXPECT_EQ(r.status, 0);
  for (const char* c : {"check", "info", "curvature", "probe", "pose"})
    EXPECT_NE(r.out.find(c), std::string::npos);
  EXPECT_EQ(run("probe --help").status, 0);
}

// A shot on a sphere of radius 2 far from the origin, seen along +z: the light turns linearly on
// the great circle from 45° right of the view to 45° left over frames 1–11 (9° per frame), so the
// maximum sits at c + R·H with H halfway between light and view, at θ/2 = 22.5° − 4.5°·(f − 1);
// the keyed offset slides the star by translate_u · size_u along its right axis, and the
// projector's size is the cap 2r of the default radius r = 5 % of the bounding-box diagonal.
struct KeyedSphereShot {
  // One folder per test: CTest runs the tests of this file in parallel processes.
  std::filesystem::path dir =
      std::filesystem::temp_directory_path()
      / ("glint-cli-keys-"
         + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "-"
         + std::to_string(::getpid()));
  std::filesystem::path sidecar = dir / "sphere.off.glint.json";
  glm::dvec3 centre{100, -50, 20};
  double radius = 2;
  double diagonal = 0;

  KeyedSphereShot() {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    glint::TriangleMesh mesh = glint::test::make_icosphere(4, radius);
    for (glm::vec3& p : mesh.positions)
      p += glm::vec3(centre);
    glint::save_mesh_off(mesh, dir / "sphere.off");
    diagonal = glint::bounding_box(mesh).diagonal();
    glint::HighlightDocument d;
    d.model_file = "sphere.off";
    d.timeline = {1, 11, 24, 1, {}};
    d.camera.position = glm::vec3(centre + glm::dvec3(0, 0, 10));
    d.camera.focal_point = glm::vec3(centre);
    d.camera.parallel_scale = 3;
    const double s = std::sqrt(0.5);
    d.light_keys = {{1, {s, 0, s}, glint::Interpolation::Linear}, {11, {-s, 0, s}}};
    glint::HighlightLayer star;
    star.id = 1;
    star.name = "Star, keyed";
    star.keys[glint::LayerChannel::TranslateU] = {{1, 0.0, glint::Interpolation::Linear},
                                                  {11, 1.0}};
    glint::HighlightLayer band;
    band.id = 2;
    band.method = glint::HighlightMethod::HalfwayVector;
    band.keys[glint::LayerChannel::HalfwaySplitU] = {{1, 0.0, glint::Interpolation::Linear},
                                                     {11, 0.3}};
    d.layers = {star, band};
    glint::save_sidecar(d, sidecar);
  }
  ~KeyedSphereShot() {
    std::error_code ignored;
    std::filesystem::remove_all(dir, ignored);
  }

  glm::dvec3 maximum(int frame) const {
    const double half = (22.5 - 4.5 * (frame - 1)) * M_PI / 180;
    return centre + radius * glm::dvec3(std::sin(half), 0, std::cos(half));
  }
};

glm::dvec3 vec(const nlohmann::json& j) {
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

// `keys` comes with the renderer (texture sizes fit the projector); a core-only build has neither.
bool has_keys_command() {
  return run("keys").err.find("unknown command") == std::string::npos;
}

TEST(CliKeys, ExportBakesEveryFrameAsComputedByHand) {
  if (!has_keys_command()) GTEST_SKIP() << "core-only build";
  const KeyedSphereShot shot;
  const auto out = shot.dir / "track.json";
  const CliRun r = run("keys export '" + shot.sidecar.string() + "' --format json --out '"
                       + out.string() + "' --json");
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(out);
  const auto track = nlohmann::json::parse(in);
  EXPECT_EQ(track["format"], "glint-key-track");
  const std::string validate = std::string("/usr/bin/python3 '") + GLINT_SCHEMA_VALIDATOR + "' '"
                               + GLINT_TRACK_SCHEMA + "' '" + out.string() + "' >/dev/null";
  EXPECT_EQ(std::system(validate.c_str()), 0) << "docs/key-track.schema.json";
  ASSERT_EQ(track["samples"].size(), 11u);
  const double size = 2 * 0.05 * shot.diagonal;
  for (int f = 1; f <= 11; ++f) {
    const auto& star = track["samples"][f - 1]["layers"][0];
    EXPECT_EQ(track["samples"][f - 1]["frame"], f);
    ASSERT_TRUE(star["found"].get<bool>()) << f;
    EXPECT_NEAR(star["size"][0].get<double>(), size, 1e-4 * size);
    const glm::dvec3 right = vec(star["right"]), look = vec(star["look"]);
    const glm::dvec3 offset = vec(star["center"]) - shot.maximum(f);
    const double slide = 0.1 * (f - 1) * size;  // translate_u keyed 0 → 1, linear
    // The maximum on the tessellated sphere lies within 1 % of R of the true point.
    EXPECT_NEAR(glm::length(offset - slide * right), 0.0, 0.01 * shot.radius) << f;
    EXPECT_NEAR(glm::dot(look, glm::normalize(shot.maximum(f) - shot.centre)), -1.0, 1e-3);
    const auto& band = track["samples"][f - 1]["layers"][1];
    EXPECT_NEAR(band["anjyo"]["split"][0].get<double>(), 0.03 * (f - 1), 1e-6);
    EXPECT_FALSE(band.contains("center"));
  }
}

TEST(CliKeys, CsvHasOneRowPerFrameAndLayerAndFramesSelectARange) {
  if (!has_keys_command()) GTEST_SKIP() << "core-only build";
  const KeyedSphereShot shot;
  const auto out = shot.dir / "track.csv";
  const CliRun r = run("keys export '" + shot.sidecar.string()
                       + "' --format csv --frames 3-5 --out '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(out);
  std::string header, line;
  std::getline(in, header);
  const auto columns = std::count(header.begin(), header.end(), ',');
  EXPECT_EQ(header.substr(0, 26), "frame,layer_id,layer_name,");
  std::vector<std::string> rows;
  while (std::getline(in, line)) {
    // Commas outside quotes separate the columns.
    long separators = 0;
    bool quoted = false;
    for (char c : line) {
      if (c == '"') quoted = !quoted;
      separators += c == ',' && !quoted;
    }
    EXPECT_EQ(separators, columns) << line;
    rows.push_back(line);
  }
  ASSERT_EQ(rows.size(), 6u);
  EXPECT_EQ(rows[0].substr(0, 23), "3,1,\"Star, keyed\",proje");
  EXPECT_EQ(rows[5].substr(0, 4), "5,2,");
}

// The sphere shot's H turns 4.5° per frame and the tracked star with it (the sphere is umbilic:
// the frame is the previous one carried along); its centre moves 2 · 4.5° · π/180 ≈ 0.157 along
// the surface plus the keyed slide of 0.1 size per frame, in some direction of the tangent plane.
TEST(CliKeys, StabilityReportsTheLargestTurnAndSlide) {
  if (!has_keys_command()) GTEST_SKIP() << "core-only build";
  const KeyedSphereShot shot;
  const CliRun r = run("keys stability '" + shot.sidecar.string() + "' --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& star = j["layers"][0];
  EXPECT_EQ(star["frames_found"], 11);
  EXPECT_TRUE(star["jumps"].empty());
  EXPECT_TRUE(star["lost"].empty());
  EXPECT_NEAR(star["largest_rotation_degrees"].get<double>(), 4.5, 0.75);
  const double size = 2 * 0.05 * shot.diagonal, arc = 2 * 4.5 * M_PI / 180;
  EXPECT_GE(star["largest_translation_sizes"].get<double>(), (arc - 0.1 * size) / size);
  EXPECT_LE(star["largest_translation_sizes"].get<double>(), (arc + 0.1 * size) / size * 1.05);
  EXPECT_FALSE(j["layers"][1].contains("jumps")) << "halfway-vector layers have no projector";
}

// Rendering opens a window: VTK and Mesa keep process-lifetime allocations that LeakSanitizer
// cannot tell from Glint's (as in tests/render), so leak checking is off for those commands.
CliRun run_window(const std::string& arguments) {
  return run(arguments, "ASAN_OPTIONS=detect_leaks=0:abort_on_error=0:halt_on_error=1");
}

std::string file_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// Batch rendering: one PNG per frame, the same bytes on a rerun, and frame N the same picture
// whether rendered in the batch or on its own (its tracking starts at the range's first frame
// either way). The keyed slide moves the star: consecutive frames differ.
TEST(CliRenderShot, FramesAreDeterministicAndIndependentOfHowTheyAreReached) {
  if (!has_keys_command()) GTEST_SKIP() << "core-only build";
  const KeyedSphereShot shot;
  const std::string sidecar = "'" + shot.sidecar.string() + "'";
  const std::string frames = (shot.dir / "frames" / "f_%03d.png").string();
  CliRun r = run_window("render --sidecar " + sidecar + " --frames 2-4 --size 160,120 --out '"
                        + frames + "' --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["first_file"], (shot.dir / "frames" / "f_002.png").string());
  EXPECT_NE(r.err.find("frame 4 (3 of 3)"), std::string::npos) << "progress: " << r.err;
  std::vector<std::string> first;
  for (int f = 2; f <= 4; ++f) {
    const auto file = shot.dir / "frames" / ("f_00" + std::to_string(f) + ".png");
    ASSERT_TRUE(std::filesystem::exists(file)) << file;
    first.push_back(file_bytes(file));
  }
  EXPECT_NE(first[0], first[1]);
  r = run_window("render --sidecar " + sidecar + " --frames 2-4 --size 160,120 --out '" + frames
                 + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  for (int f = 2; f <= 4; ++f)
    EXPECT_EQ(file_bytes(shot.dir / "frames" / ("f_00" + std::to_string(f) + ".png")),
              first[std::size_t(f - 2)])
        << "rerun, frame " << f;
  const auto alone = shot.dir / "alone.png";
  r = run_window("render --sidecar " + sidecar + " --frame 3 --size 160,120 --out '"
                 + alone.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(file_bytes(alone), first[1]);
}

TEST(CliRenderShot, BadPatternsAndRangesAreUsageErrors) {
  if (!has_keys_command()) GTEST_SKIP() << "core-only build";
  const KeyedSphereShot shot;
  const std::string sidecar = "'" + shot.sidecar.string() + "'";
  EXPECT_EQ(run_window("render --sidecar " + sidecar + " --frames 1-3 --out x.png").status, 2);
  EXPECT_EQ(run_window("render --sidecar " + sidecar + " --out 'x_%s.png'").status, 2);
  EXPECT_EQ(run_window("render --sidecar " + sidecar + " --out 'x_%d_%d.png'").status, 2);
  EXPECT_EQ(run_window("render --sidecar " + sidecar + " --frame 12 --out x.png").status, 2);
  EXPECT_EQ(
      run_window("render --sidecar " + sidecar + " --frame 2 --frames 1-2 --out x.png").status, 2);
  EXPECT_FALSE(std::filesystem::exists("x.png"));
}

TEST(CliKeys, BadRangesAndFilesAreRefused) {
  if (!has_keys_command()) GTEST_SKIP() << "core-only build";
  const KeyedSphereShot shot;
  const auto out = (shot.dir / "t.json").string();
  CliRun r = run("keys export '" + shot.sidecar.string() + "' --frames 5-40 --out '" + out + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("outside the document's range 1-11"), std::string::npos) << r.err;
  r = run("keys export '" + shot.sidecar.string() + "' --format xml --out '" + out + "'");
  EXPECT_EQ(r.status, 2);
  r = run("keys export " + model("cgal/bear.off") + " --out '" + out + "'");
  EXPECT_EQ(r.status, 2);
  r = run("keys spin");
  EXPECT_EQ(r.status, 2);
  std::ofstream(shot.dir / "bad.glint.json")
      << "{\"format\": \"glint-highlights\", \"version\": 2}";
  r = run("keys export '" + (shot.dir / "bad.glint.json").string() + "' --out '" + out + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("bad.glint.json"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
