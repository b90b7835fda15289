// The sidecar file: round trips, a valid fixture written by hand from docs/sidecar.md, invalid
// fixtures that each name the field at fault, and refusal of newer versions.

#include <fstream>
#include <numbers>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "glint/io/sha256.hpp"
#include "glint/io/sidecar.hpp"
#include "glint/mesh/error.hpp"

#include "models.hpp"

namespace glint {
namespace {

HighlightDocument sample() {
  HighlightDocument d;
  d.model_file = "bear.off";
  d.model_sha256 = "058f6ce62635e5f86958adea9706a8dca3ebe4fae76a0d32b8318d107d40bda6";
  d.light = Light::point({1, 2, 3});
  d.camera.perspective = true;
  d.camera.position = {0.5f, 1, 4};
  d.camera.view_up = {0, 0, 1};
  d.camera.view_angle = 35;
  d.ramp = "builtin:two-band";
  d.sigma = 0.85;
  d.projector_radius = 0.12;
  HighlightLayer a;
  a.id = 1;
  a.name = "Head star";
  a.texture = "textures/my star.png";
  a.region.kind = LayerRegion::Kind::Faces;
  a.region.faces = {3, 8, 20};
  a.anchor = SurfacePoint{8, 0.25f, 0.5f};
  a.offsets.translate_u = 0.25f;
  a.offsets.rotation = 0.5f;
  a.offsets.scale_v = 1.5f;
  a.blend = BlendMode::Screen;
  HighlightLayer b;
  b.id = 2;
  b.name = "Band";
  b.method = HighlightMethod::HalfwayVector;
  b.visible = false;
  b.region.kind = LayerRegion::Kind::Component;
  b.region.component = 2;
  b.anjyo.split_u = 0.1f;
  b.anjyo.square_sigma = 0.4f;
  b.anjyo.square_n = 3;
  b.anjyo.rotation = 0.25f;
  b.softness = 0.01f;
  HighlightLayer c;
  c.id = 3;
  c.name = "Sword glint";
  c.region.kind = LayerRegion::Kind::Part;
  c.region.part = "Steel \"blade\" ✦";  // any name a DCC tool allows
  d.layers = {a, b, c};
  return d;
}

void expect_near_documents(const HighlightDocument& x, const HighlightDocument& y) {
  // Angles go through degrees in the file; everything else is written exactly.
  ASSERT_EQ(x.layers.size(), y.layers.size());
  for (std::size_t i = 0; i < x.layers.size(); ++i) {
    EXPECT_NEAR(x.layers[i].offsets.rotation, y.layers[i].offsets.rotation, 1e-6);
    EXPECT_NEAR(x.layers[i].anjyo.rotation, y.layers[i].anjyo.rotation, 1e-6);
  }
  HighlightDocument a = x, b = y;
  for (auto* d : {&a, &b})
    for (HighlightLayer& l : d->layers)
      l.offsets.rotation = l.anjyo.rotation = 0;
  EXPECT_EQ(a, b);
}

TEST(Sidecar, RoundTripKeepsEveryField) {
  const HighlightDocument d = sample();
  expect_near_documents(sidecar_from_json(sidecar_to_json(d), "memory"), d);
  const auto file = std::filesystem::temp_directory_path() / "glint-roundtrip.glint.json";
  save_sidecar(d, file);
  expect_near_documents(load_sidecar(file), d);
  std::filesystem::remove(file);
}

TEST(Sidecar, APartIsSavedByNameNotByItsFaces) {
  HighlightDocument d = sample();
  d.layers[2].region.faces = {4, 5, 9};  // resolved against a model: not the file's business
  const auto j = nlohmann::json::parse(sidecar_to_json(d));
  const auto& region = j["layers"][2]["region"];
  EXPECT_EQ(region["kind"], "part");
  EXPECT_EQ(region["name"], d.layers[2].region.part);
  EXPECT_FALSE(region.contains("faces"));
  const HighlightDocument back = sidecar_from_json(j.dump(), "memory");
  EXPECT_EQ(back.layers[2].region.part, d.layers[2].region.part);
  EXPECT_TRUE(back.layers[2].region.faces.empty());

  for (const auto& [name, says] :
       {std::pair<nlohmann::json, std::string>{"", "a part's name must not be empty"},
        {std::string(300, 'x'), "string of 300 bytes; the limit is 256"},
        {7, "expected a string"}}) {
    auto bad = j;
    bad["layers"][2]["region"]["name"] = name;
    try {
      sidecar_from_json(bad.dump(), "memory");
      FAIL() << "accepted " << name;
    } catch (const InputError& e) {
      EXPECT_EQ(e.place(), "/layers/2/region/name");
      EXPECT_EQ(e.reason(), says);
    }
  }
}

TEST(Sidecar, WritingIsStableForDiffs) {
  const std::string once = sidecar_to_json(sample());
  EXPECT_EQ(sidecar_to_json(sidecar_from_json(once, "memory")), once);
  // Keys in a fixed order: format and version first.
  EXPECT_EQ(once.find("\"format\""), std::size_t(4));
  EXPECT_LT(once.find("\"version\""), once.find("\"model\""));
}

TEST(Sidecar, ValidFixtureLoads) {
  const HighlightDocument d = load_sidecar(test::test_data_path("sidecar/valid.glint.json"));
  EXPECT_EQ(d.model_file, "bear.off");
  ASSERT_EQ(d.layers.size(), 2u);
  EXPECT_EQ(d.layers[0].texture, "builtin:sparkle");
  EXPECT_NEAR(d.layers[0].offsets.rotation, 30.0 * std::numbers::pi / 180.0, 1e-6);
  EXPECT_EQ(d.layers[1].method, HighlightMethod::HalfwayVector);
  EXPECT_EQ(d.layers[1].region.kind, LayerRegion::Kind::Component);
}

struct BadSidecar {
  const char* file;
  const char* message;
};

void PrintTo(const BadSidecar& b, std::ostream* os) {
  *os << b.file;
}

class InvalidSidecar : public ::testing::TestWithParam<BadSidecar> {};

TEST_P(InvalidSidecar, NamesTheFieldAndTheReason) {
  const auto path = test::test_data_path(std::string("sidecar/") + GetParam().file);
  try {
    load_sidecar(path);
    FAIL() << "loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path.string());
    EXPECT_EQ(e.detail(), GetParam().message);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Fixtures, InvalidSidecar,
    ::testing::Values(
        BadSidecar{
            "newer.glint.json",
            "/version: written by a newer Glint (version 3); this one reads versions 1 to 2"},
        BadSidecar{"not-json.glint.json",
                   "line 4, column 12: not valid JSON (syntax error while parsing value - invalid "
                   "literal)"},
        BadSidecar{"wrong-format.glint.json",
                   "/format: not a Glint sidecar (expected \"glint-highlights\")"},
        BadSidecar{"bad-color.glint.json", "/layers/0/color: expected 3 numbers"},
        BadSidecar{
            "bad-method.glint.json",
            "/layers/1/method: expected one of projected-texture, halfway-vector, found 'phong'"},
        BadSidecar{"missing-camera.glint.json", "/camera: missing"},
        BadSidecar{"unsorted-faces.glint.json",
                   "/layers/0/region/faces/2: face indices must increase"},
        BadSidecar{"bad-sigma.glint.json",
                   "/projector/sigma: expected a number between 1e-06 and 0.999999"}),
    [](const auto& param_info) {
      std::string name = param_info.param.file;
      for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return name;
    });

TEST(Sidecar, EmptyAndMissingFiles) {
  EXPECT_THROW(load_sidecar("/nonexistent/x.glint.json"), InputError);
  const auto empty = std::filesystem::temp_directory_path() / "glint-empty.glint.json";
  std::ofstream(empty).close();
  try {
    load_sidecar(empty);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.reason(), "file is empty");
  }
  std::filesystem::remove(empty);
}

TEST(Sidecar, PathSitsBesideTheModel) {
  EXPECT_EQ(sidecar_path_for("/a/b/bear.off"), std::filesystem::path("/a/b/bear.off.glint.json"));
}

TEST(Sha256, KnownVectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  // The model card's checksum of the teddy bear.
  EXPECT_EQ(sha256_of_file(test::model_path("cgal/bear.off")),
            "058f6ce62635e5f86958adea9706a8dca3ebe4fae76a0d32b8318d107d40bda6");
}

}  // namespace
}  // namespace glint
