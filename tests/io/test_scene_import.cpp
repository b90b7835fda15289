// Scenes through assimp: real third-party files (counts from their model cards in TEST-MODELS
// and from the files' own JSON), glTF scenes written here to pin node transforms, mirroring,
// welding and instancing, the malformed files of assimp's own test corpus, and references that
// try to leave the model's folder.

#include <cmath>
#include <fstream>
#include <sstream>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "glint/io/mesh_io.hpp"
#include "glint/mesh/bounds.hpp"
#include "glint/mesh/error.hpp"
#include "glint/mesh/mesh_topology.hpp"
#include "glint/mesh/orientation.hpp"

#include "gltf_writer.hpp"
#include "models.hpp"

namespace glint {
namespace {

namespace fs = std::filesystem;

std::string read_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_bytes(const fs::path& file, const std::string& bytes) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << bytes;
}

// A fresh, empty folder under the temporary directory.
fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("glint-scene-test-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A regular tetrahedron with outward (counter-clockwise) faces, its four faces split between two
// primitives with two materials, as exporters split an object by material.
std::vector<test::GltfMesh> tetrahedron() {
  TriangleMesh t;
  t.positions = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  TriangleMesh skin = t, cloth = t;
  skin.triangles = {{0, 1, 2}, {0, 3, 1}};
  cloth.triangles = {{0, 2, 3}, {1, 3, 2}};
  return {{"Tetra", {{skin, "Skin"}, {cloth, "Cloth"}}}};
}

double signed_volume(const TriangleMesh& m) {
  double v = 0;
  for (const glm::uvec3& t : m.triangles)
    v += glm::dot(glm::dvec3(m.positions[t.x]),
                  glm::cross(glm::dvec3(m.positions[t.y]), glm::dvec3(m.positions[t.z])));
  return v / 6.0;
}

// The regular tetrahedron above has edge 2√2: volume (2√2)³ / (6√2) = 8/3.
constexpr double kTetraVolume = 8.0 / 3.0;

TEST(SceneImport, ANodesMeshesShareWeldedVerticesAndKeepTheirParts) {
  const fs::path dir = scratch("weld");
  test::GltfNode body;
  body.name = "Body";
  body.mesh = 0;
  write_bytes(dir / "tetra.gltf", test::gltf_scene(tetrahedron(), {body}, {0}));
  const LoadedMesh loaded = load_mesh(dir / "tetra.gltf");
  EXPECT_EQ(loaded.report.format, MeshFormat::Gltf);
  // Two primitives, one object: four vertices, no border between the materials.
  EXPECT_EQ(loaded.mesh.vertex_count(), 4u);
  ASSERT_EQ(loaded.mesh.face_count(), 4u);
  EXPECT_EQ(build_topology(loaded.mesh).boundary_edges, 0u);
  EXPECT_NEAR(signed_volume(loaded.mesh), kTetraVolume, 1e-5);
  ASSERT_EQ(loaded.scene.parts.size(), 2u);
  // Assimp makes a mesh of each primitive, named after the glTF mesh and the primitive's number.
  EXPECT_EQ(loaded.scene.parts[0], (ScenePart{"Tetra-0", "Skin", "Body", 2}));
  EXPECT_EQ(loaded.scene.parts[1], (ScenePart{"Tetra-1", "Cloth", "Body", 2}));
  EXPECT_EQ(loaded.scene.face_part, (Array<std::uint32_t>{0, 0, 1, 1}));
  EXPECT_EQ(faces_named(loaded.scene, "Cloth"), (std::vector<std::uint32_t>{2, 3}));
  EXPECT_EQ(faces_named(loaded.scene, "Tetra-1"), (std::vector<std::uint32_t>{2, 3}));
  EXPECT_EQ(faces_named(loaded.scene, "Body").size(), 4u);
  EXPECT_TRUE(faces_named(loaded.scene, "Hair").empty());
  EXPECT_TRUE(loaded.scene.clips.empty());
  EXPECT_TRUE(loaded.scene.bones.empty());
}

TEST(SceneImport, NodeTransformsPlaceEveryInstanceInTheWorld) {
  // A parent translated and scaled, with two children: one rotated 90° about z and moved, one
  // instancing the same mesh mirrored in x. World positions must be parent · child · p.
  const glm::dmat4 parent =
      glm::scale(glm::translate(glm::dmat4(1), {100, -20, 5}), glm::dvec3(10));
  std::vector<test::GltfNode> nodes(3);
  nodes[0] = {"Rig", -1, {100, -20, 5}, {0, 0, 0, 1}, {10, 10, 10}, {1, 2}};
  nodes[1] = {"Left", 0, {3, 0, 0}, {0, 0, std::sin(M_PI / 4), std::cos(M_PI / 4)}, {1, 1, 1}, {}};
  nodes[2] = {"Right", 0, {-3, 0, 0}, {0, 0, 0, 1}, {-1, 1, 1}, {}};
  const fs::path dir = scratch("nodes");
  write_bytes(dir / "pair.gltf", test::gltf_scene(tetrahedron(), nodes, {0}));
  const LoadedMesh loaded = load_mesh(dir / "pair.gltf");
  ASSERT_EQ(loaded.mesh.vertex_count(), 8u);  // two instances are two objects
  ASSERT_EQ(loaded.mesh.face_count(), 8u);
  ASSERT_EQ(loaded.scene.parts.size(), 4u);
  EXPECT_EQ(loaded.scene.parts[0].node, "Left");
  EXPECT_EQ(loaded.scene.parts[2].node, "Right");
  EXPECT_EQ(build_topology(loaded.mesh).component_count, 2u);

  const glm::dmat4 left = parent * glm::translate(glm::dmat4(1), {3, 0, 0})
                          * glm::rotate(glm::dmat4(1), M_PI / 2, {0, 0, 1});
  const glm::dmat4 right =
      parent * glm::scale(glm::translate(glm::dmat4(1), {-3, 0, 0}), glm::dvec3(-1, 1, 1));
  const glm::dvec3 first(1, 1, 1);  // vertex 0 of the file, the first each instance meets
  const glm::dvec3 expected_left(left * glm::dvec4(first, 1));
  const glm::dvec3 expected_right(right * glm::dvec4(first, 1));
  EXPECT_LT(glm::distance(glm::dvec3(loaded.mesh.positions[0]), expected_left), 1e-4);
  EXPECT_LT(glm::distance(glm::dvec3(loaded.mesh.positions[4]), expected_right), 1e-4);

  // Both instances keep their outside out: the mirrored one too (its corners are swapped back),
  // so orientation has nothing to turn. Volume scales by 10³ for each.
  TriangleMesh mesh = loaded.mesh;
  MeshTopology topology = build_topology(mesh);
  EXPECT_EQ(orient_outward(mesh, topology).faces_flipped, 0u);
  EXPECT_NEAR(signed_volume(loaded.mesh), 2 * 1000 * kTetraVolume, 1e-2);
}

TEST(SceneImport, BoxTexturedIsOneClosedBoxInEveryPacking) {
  const LoadedMesh gltf =
      load_mesh(test::model_path("assimp/glTF2/BoxTextured-glTF/BoxTextured.gltf"));
  const LoadedMesh glb =
      load_mesh(test::model_path("assimp/glTF2/BoxTextured-glTF-Binary/BoxTextured.glb"));
  const LoadedMesh embedded =
      load_mesh(test::model_path("assimp/glTF2/BoxTextured-glTF-Embedded/BoxTextured.gltf"));
  EXPECT_EQ(glb.report.format, MeshFormat::Glb);
  EXPECT_TRUE(glb.report.binary);
  EXPECT_FALSE(gltf.report.binary);
  for (const LoadedMesh* other : {&glb, &embedded}) {
    EXPECT_EQ(other->mesh.positions, gltf.mesh.positions);
    EXPECT_EQ(other->mesh.triangles, gltf.mesh.triangles);
    EXPECT_EQ(other->scene, gltf.scene);
  }
  // 24 vertices in the file (split at every UV seam), 8 corners of a closed cube after welding.
  EXPECT_EQ(gltf.mesh.vertex_count(), 8u);
  EXPECT_EQ(gltf.mesh.face_count(), 12u);
  EXPECT_EQ(build_topology(gltf.mesh).boundary_edges, 0u);

  // The world box from the file's own JSON: the POSITION accessor's min/max through the parent
  // node's matrix (column-major, glTF's convention).
  const nlohmann::json j = nlohmann::json::parse(
      read_bytes(test::model_path("assimp/glTF2/BoxTextured-glTF/BoxTextured.gltf")));
  const auto& m = j["nodes"][0]["matrix"];
  glm::dmat4 to_world(1);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      to_world[c][r] = m[std::size_t(4 * c + r)].get<double>();
  const int accessor = j["meshes"][0]["primitives"][0]["attributes"]["POSITION"].get<int>();
  const auto& lo = j["accessors"][std::size_t(accessor)]["min"];
  const auto& hi = j["accessors"][std::size_t(accessor)]["max"];
  glm::dvec3 expected_min(1e30), expected_max(-1e30);
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 p((corner & 1 ? hi : lo)[0].get<double>(),
                       (corner & 2 ? hi : lo)[1].get<double>(),
                       (corner & 4 ? hi : lo)[2].get<double>());
    const glm::dvec3 w(to_world * glm::dvec4(p, 1));
    expected_min = glm::min(expected_min, w);
    expected_max = glm::max(expected_max, w);
  }
  const BoundingBox box = bounding_box(gltf.mesh);
  EXPECT_LT(glm::distance(glm::dvec3(box.min), expected_min), 1e-6);
  EXPECT_LT(glm::distance(glm::dvec3(box.max), expected_max), 1e-6);
}

TEST(SceneImport, TheNinjaHasItsPartsBonesAndClip) {
  // Model card: 1,007 triangles in 2 meshes, 21 bones, one 300-frame clip.
  const LoadedMesh ninja = load_mesh(test::model_path("irrlicht/ninja.b3d"));
  EXPECT_EQ(ninja.report.format, MeshFormat::B3d);
  EXPECT_EQ(ninja.mesh.face_count(), 1007u);
  ASSERT_EQ(ninja.scene.parts.size(), 2u);
  EXPECT_EQ(ninja.scene.parts[0].faces + ninja.scene.parts[1].faces, 1007u);
  EXPECT_EQ(ninja.scene.face_part.size(), 1007u);
  EXPECT_EQ(ninja.scene.bones.size(), 21u);
  ASSERT_EQ(ninja.scene.clips.size(), 1u);
  EXPECT_EQ(ninja.scene.clips[0].duration_ticks, 300.0);
  // The file gives no rate: 25 per second is assumed, and said.
  EXPECT_FALSE(ninja.scene.clips[0].rate_from_file);
  EXPECT_DOUBLE_EQ(ninja.scene.clips[0].duration_seconds(), 300.0 / kDefaultTicksPerSecond);
  ASSERT_FALSE(ninja.report.warnings.empty());
  EXPECT_NE(ninja.report.warnings.back().find("no frame rate"), std::string::npos);
}

TEST(SceneImport, AnFbxRigAndAColladaDuck) {
  const LoadedMesh tube = load_mesh(test::model_path("assimp/FBX/animation_with_skeleton.fbx"));
  EXPECT_EQ(tube.report.format, MeshFormat::Fbx);
  EXPECT_TRUE(tube.report.binary);
  const MeshTopology topology = build_topology(tube.mesh);
  EXPECT_EQ(topology.component_count, 1u);
  EXPECT_EQ(topology.boundary_edges, 0u);
  EXPECT_GE(tube.scene.bones.size(), 13u);  // model card: a 13-bone rig
  ASSERT_EQ(tube.scene.clips.size(), 1u);
  EXPECT_TRUE(tube.scene.clips[0].rate_from_file);
  EXPECT_GT(tube.scene.clips[0].duration_seconds(), 0.0);

  const LoadedMesh duck = load_mesh(test::model_path("assimp/Collada/duck.dae"));
  EXPECT_EQ(duck.report.format, MeshFormat::Collada);
  EXPECT_EQ(duck.mesh.face_count(), 4212u);
  EXPECT_EQ(build_topology(duck.mesh).boundary_edges, 0u);
  ASSERT_EQ(duck.scene.parts.size(), 1u);
  EXPECT_EQ(duck.scene.parts[0].material, "blinn3");
}

TEST(SceneImport, BytesInMemoryReadTheSameAndOpenNothingElse) {
  const fs::path glb = test::model_path("assimp/glTF2/BoxTextured-glTF-Binary/BoxTextured.glb");
  const LoadedMesh from_file = load_mesh(glb);
  const LoadedMesh from_bytes = load_mesh_from_bytes(read_bytes(glb), MeshFormat::Glb, "box.glb");
  EXPECT_EQ(from_bytes.mesh.positions, from_file.mesh.positions);
  EXPECT_EQ(from_bytes.mesh.triangles, from_file.mesh.triangles);
  // A .gltf whose buffer is a separate file cannot be read from memory: nothing is opened.
  const fs::path gltf = test::model_path("assimp/glTF2/BoxTextured-glTF/BoxTextured.gltf");
  EXPECT_THROW(load_mesh_from_bytes(read_bytes(gltf), MeshFormat::Gltf, "box.gltf"), InputError);
}

// The malformed files of assimp's own tests, and what the message must say.
struct BadScene {
  const char* file;
  const char* says;
};

void PrintTo(const BadScene& x, std::ostream* os) {
  *os << x.file;
}

class MalformedScene : public ::testing::TestWithParam<BadScene> {};

TEST_P(MalformedScene, IsRefusedWithTheFileAndTheReason) {
  const fs::path file = test::model_path(std::string("assimp/bad/glTF2/") + GetParam().file);
  try {
    const LoadedMesh loaded = load_mesh(file);
    FAIL() << "loaded " << loaded.mesh.face_count() << " faces";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file.string());
    EXPECT_NE(std::string(e.what()).find(GetParam().says), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    AssimpCorpus, MalformedScene,
    ::testing::Values(
        BadScene{"IndexOutOfRange/AllIndicesOutOfRange.gltf", "no faces"},
        BadScene{"wrongTypes/badArray.gltf", "\"primitives\" was not of type \"array\""},
        BadScene{"wrongTypes/badExtension.gltf", "KHR_texture_transform"},
        BadScene{"wrongTypes/badNumber.gltf", "\"scale\" was not of type \"number\""},
        BadScene{"wrongTypes/badObject.gltf", "pbrMetallicRoughness"},
        BadScene{"wrongTypes/badString.gltf", "\"name\" was not of type \"string\""},
        BadScene{"wrongTypes/badUint.gltf", "\"index\" was not of type \"uint\""},
        BadScene{"MissingBin/BoxTextured.gltf", "BoxTextured0.bin"},
        BadScene{"RecursiveNodes/RecursiveNodes.gltf", "recursive reference"},
        BadScene{"SchemaFailures/sceneWrongType.gltf", "\"scene\" was not of type"},
        BadScene{"TestNoRootNode/NoScene.gltf", "No scene"},
        BadScene{"TestNoRootNode/SceneWithoutNodes.gltf", "holds no meshes"},
        BadScene{"BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", "not a finite number"},
        BadScene{"glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_00.gltf",
                 "only points or lines"},
        BadScene{"glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_01.gltf",
                 "only points or lines"},
        BadScene{"issue_3269/texcoord_crash.gltf", "TEXCOORD_1"}),
    [](const auto& p) { return test::model_test_name(p.param.file); });

TEST(SceneImport, ReferencesOutsideTheModelsFolderAreRefused) {
  const fs::path dir = scratch("confined");
  const std::string bin =
      read_bytes(test::model_path("assimp/glTF2/BoxTextured-glTF/BoxTextured0.bin"));
  nlohmann::json j = nlohmann::json::parse(
      read_bytes(test::model_path("assimp/glTF2/BoxTextured-glTF/BoxTextured.gltf")));
  write_bytes(dir / "outside" / "secret.bin", bin);
  write_bytes(dir / "model" / "beside.bin", bin);
  fs::create_directory_symlink(dir / "outside", dir / "model" / "link");

  // Beside the model, or below it: read.
  j["buffers"][0]["uri"] = "beside.bin";
  write_bytes(dir / "model" / "ok.gltf", j.dump());
  EXPECT_EQ(load_mesh(dir / "model" / "ok.gltf").mesh.face_count(), 12u);

  // Up and out, or through a link leading out: refused, and said so.
  for (const std::string& uri :
       {std::string("../outside/secret.bin"), std::string("link/secret.bin")}) {
    SCOPED_TRACE(uri);
    j["buffers"][0]["uri"] = uri;
    write_bytes(dir / "model" / "escape.gltf", j.dump());
    try {
      load_mesh(dir / "model" / "escape.gltf");
      FAIL() << "read a buffer outside the model's folder";
    } catch (const InputError& e) {
      EXPECT_NE(e.reason().find("outside the model's folder"), std::string::npos) << e.what();
      EXPECT_NE(e.reason().find("secret.bin"), std::string::npos) << e.what();
    }
  }
  // An absolute path: assimp looks for it below the model's folder, where it is not.
  j["buffers"][0]["uri"] = (dir / "outside" / "secret.bin").string();
  write_bytes(dir / "model" / "escape.gltf", j.dump());
  EXPECT_THROW(load_mesh(dir / "model" / "escape.gltf"), InputError);
}

TEST(SceneImport, SceneExtensionsAreKnownInAnyCase) {
  EXPECT_EQ(mesh_format_for("a.GLTF"), MeshFormat::Gltf);
  EXPECT_EQ(mesh_format_for("a.glb"), MeshFormat::Glb);
  EXPECT_EQ(mesh_format_for("a.Fbx"), MeshFormat::Fbx);
  EXPECT_EQ(mesh_format_for("a.DAE"), MeshFormat::Collada);
  EXPECT_EQ(mesh_format_for("a.b3d"), MeshFormat::B3d);
  try {
    mesh_format_for("a.blend");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(e.reason().find(".gltf"), std::string::npos);
  }
}

}  // namespace
}  // namespace glint
