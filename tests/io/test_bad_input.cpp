// Bad input never crashes, aborts or hangs the loader: every file below gives an InputError that
// names the file and says why. The corpus has hand-written files (tests/data/bad), third-party
// bad files (assimp's test set), binary files built here, and systematic truncations and byte
// mutations of real models.

#include <cstring>
#include <fstream>
#include <random>

#include <gtest/gtest.h>

#include "glint/io/mesh_io.hpp"
#include "glint/mesh/error.hpp"

#include "models.hpp"

namespace glint {
namespace {

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// Loads and returns the error's reason; fails the test when loading succeeds.
std::string load_error(const std::filesystem::path& path) {
  try {
    load_mesh(path);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path.string());
    EXPECT_FALSE(e.reason().empty());
    return e.detail();
  }
  ADD_FAILURE() << path << " loaded although it is broken";
  return {};
}

struct BadFile {
  const char* name;
  const char* reason;  // a part of the expected message
};

// Test names and failure messages show the file, not the struct's bytes.
void PrintTo(const BadFile& x, std::ostream* os) {
  *os << x.name;
}

class HandWrittenBadFile : public ::testing::TestWithParam<BadFile> {};

TEST_P(HandWrittenBadFile, GivesItsReason) {
  const BadFile bad = GetParam();
  const std::string message = load_error(test::test_data_path(std::string("bad/") + bad.name));
  EXPECT_NE(message.find(bad.reason), std::string::npos) << "message: " << message;
}

INSTANTIATE_TEST_SUITE_P(
    Corpus, HandWrittenBadFile,
    ::testing::Values(
        BadFile{"empty.off", "file is empty"},
        BadFile{"truncated_vertices.off", "line 6: file ends after 3 of 4 vertices"},
        BadFile{"truncated_faces.off", "line 8: face 1 lists 2 of 3 vertex indices"},
        BadFile{"nan.off", "line 4: vertex 1 coordinate 'nan' is not a finite number"},
        BadFile{"inf.obj", "line 3: vertex coordinate 'inf' is not a finite number"},
        BadFile{"index_out_of_range.off",
                "line 6: face 0 refers to vertex '7', but only 3 vertices exist"},
        BadFile{"index_out_of_range.obj",
                "line 4: face refers to vertex '4', but only 3 vertices exist (indices 1 to 3)"},
        BadFile{"negative_index.obj", "line 4: face refers to vertex '-4'"},
        BadFile{"no_faces.off", "file holds no faces"},
        BadFile{"no_faces.obj", "file holds no faces"},
        BadFile{"huge_claim.off", "line 2: header claims 2000000000 vertices"},
        BadFile{"huge_claim.ply", "line 3: header claims 2147483647 'vertex' elements"},
        BadFile{"misspelt_keyword.stl", "line 6: expected 'vertex', found 'vortex'"},
        BadFile{"truncated_ascii.stl", "file ends where 'vertex' was expected"},
        BadFile{"no_end_header.ply", "header has no end_header"},
        BadFile{"no_vertex_element.ply", "no vertex element"},
        BadFile{"nan.ply", "vertex 1 has a non-finite y"},
        BadFile{"index_out_of_range.ply", "face 0 refers to vertex 5, but only 3 vertices exist"},
        BadFile{"face_two_corners.off", "line 6: face 0 starts with '2'"},
        BadFile{"face_two_corners.obj", "line 4: face has 2 corners"},
        BadFile{"bad_corner.obj", "line 4: face corner 'x' does not start with a vertex index"},
        BadFile{"all_degenerate.off", "all 1 faces are degenerate"},
        BadFile{"wrong_keyword.off", "line 1: expected the OFF keyword, found 'COFFEE'"},
        BadFile{"missing_counts.off", "file ends before the element counts"},
        BadFile{"short_vertex.off", "line 3: vertex 0 has 2 coordinates, expected 3"}),
    [](const auto& param_info) {
      std::string name = param_info.param.name;
      for (char& c : name)
        if (c == '.') c = '_';
      return name;
    });

TEST(BadInput, ValidControlFileLoads) {
  EXPECT_EQ(load_mesh(test::test_data_path("bad/valid_triangle.off")).mesh.face_count(), 1u);
}

TEST(BadInput, ThirdPartyBadFiles) {
  EXPECT_NE(load_error(test::model_path("assimp/bad/OutOfMemory.off"))
                .find("header claims 353535235358 vertices"),
            std::string::npos);
  EXPECT_NE(
      load_error(test::model_path("assimp/bad/invalid.off")).find("line 6: face 0 starts with '0'"),
      std::string::npos);
  EXPECT_NE(
      load_error(test::model_path("assimp/bad/malformed.obj")).find("face refers to vertex '12'"),
      std::string::npos);
  for (const char* empty : {"assimp/bad/empty.obj", "assimp/bad/empty.off", "assimp/bad/empty.ply"})
    EXPECT_EQ(load_error(test::model_path(empty)), "file is empty");
}

TEST(BadInput, MissingFileFolderAndUnknownType) {
  const auto folder = std::filesystem::temp_directory_path();
  EXPECT_EQ(load_error(folder / "glint-no-such-file.off"), "no such file");
  const auto dir = folder / "glint-a-folder.off";
  std::filesystem::create_directories(dir);
  EXPECT_EQ(load_error(dir), "is a folder, not a mesh file");
  std::filesystem::remove(dir);
  const auto unknown = folder / "glint-mesh.xyz";
  std::ofstream(unknown) << "hello";
  EXPECT_NE(load_error(unknown).find("unsupported file type '.xyz'"), std::string::npos);
  std::filesystem::remove(unknown);
}

// Binary files are built here rather than checked in as opaque bytes.
std::filesystem::path write_temp(const std::string& name, const std::string& bytes) {
  const auto path = std::filesystem::temp_directory_path() / ("glint-bad-" + name);
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

void append_u32(std::string& s, std::uint32_t v) {
  s.append(reinterpret_cast<const char*>(&v), 4);
}
void append_f32(std::string& s, float v) {
  s.append(reinterpret_cast<const char*>(&v), 4);
}

std::string binary_stl(std::uint32_t claimed, const std::vector<std::array<float, 9>>& triangles) {
  std::string s(80, ' ');
  append_u32(s, claimed);
  for (const auto& t : triangles) {
    for (int i = 0; i < 3; ++i)
      append_f32(s, 0.f);
    for (float x : t)
      append_f32(s, x);
    s.append(2, '\0');
  }
  return s;
}

TEST(BadInput, BinaryStlClaimingTwoGigabytesOfTriangles) {
  // 0x7fffffff triangles would need 107 GB; the file holds one.
  const auto path = write_temp("huge.stl", binary_stl(0x7fffffffu, {{0, 0, 0, 1, 0, 0, 0, 1, 0}}));
  EXPECT_NE(load_error(path).find("binary STL header claims 2147483647 triangles"),
            std::string::npos);
  std::filesystem::remove(path);
}

TEST(BadInput, BinaryStlWithNonFiniteVertex) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const auto path = write_temp(
      "nan.stl", binary_stl(2, {{0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 0, 0, 1, nan, 0, 0, 1, 1}}));
  EXPECT_EQ(load_error(path), "triangle 1: vertex 1 has a non-finite coordinate");
  std::filesystem::remove(path);
}

std::string binary_ply_header(std::size_t vertices, std::size_t faces) {
  return "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(vertices)
         + "\nproperty float x\nproperty float y\nproperty float z\nelement face "
         + std::to_string(faces) + "\nproperty list int int vertex_indices\nend_header\n";
}

TEST(BadInput, BinaryPlyWithAHugeListLength) {
  std::string s = binary_ply_header(3, 1);
  for (float x : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f})
    append_f32(s, x);
  append_u32(s, 0x40000000u);  // a list of a billion indices
  for (std::uint32_t i : {0u, 1u, 2u})
    append_u32(s, i);
  const auto path = write_temp("huge-list.ply", s);
  EXPECT_NE(load_error(path).find("claims a list of 1073741824 items"), std::string::npos);
  std::filesystem::remove(path);
}

TEST(BadInput, TruncatedBinaryPly) {
  std::string s = binary_ply_header(3, 1);
  for (float x : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f})
    append_f32(s, x);
  append_u32(s, 3);
  append_u32(s, 0);  // two indices missing
  const auto path = write_temp("truncated.ply", s);
  EXPECT_NE(load_error(path).find("face 0 property vertex_indices claims a list of 3 items"),
            std::string::npos);
  std::filesystem::remove(path);
}

// Either a valid mesh (finite positions, indices in range) or an InputError naming the file.
void expect_loads_or_fails_cleanly(std::string_view bytes, MeshFormat format) {
  try {
    const LoadedMesh m = load_mesh_from_bytes(bytes, format, "mutant");
    for (const glm::vec3& p : m.mesh.positions)
      ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
    for (const glm::uvec3& t : m.mesh.triangles)
      ASSERT_TRUE(t.x < m.mesh.vertex_count() && t.y < m.mesh.vertex_count()
                  && t.z < m.mesh.vertex_count());
  } catch (const InputError& e) {
    ASSERT_EQ(e.file(), "mutant");
    ASSERT_FALSE(e.reason().empty());
  }
}

struct Source {
  const char* file;
  MeshFormat format;
};

// Test names and failure messages show the file, not the struct's bytes.
void PrintTo(const Source& x, std::ostream* os) {
  *os << x.file;
}

class DamagedRealFile : public ::testing::TestWithParam<Source> {};

TEST_P(DamagedRealFile, TruncationsNeverCrash) {
  const std::string bytes = read_file(test::model_path(GetParam().file));
  ASSERT_FALSE(bytes.empty());
  std::mt19937 rng(7);
  for (int i = 0; i < 60; ++i) {
    const std::size_t cut =
        i < 20 ? std::size_t(i) * 7
               : std::uniform_int_distribution<std::size_t>(0, bytes.size() - 1)(rng);
    expect_loads_or_fails_cleanly(std::string_view(bytes).substr(0, cut), GetParam().format);
  }
}

TEST_P(DamagedRealFile, ByteMutationsNeverCrash) {
  const std::string original = read_file(test::model_path(GetParam().file));
  std::mt19937 rng(11);
  std::uniform_int_distribution<std::size_t> where(0, original.size() - 1);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int i = 0; i < 60; ++i) {
    std::string bytes = original;
    const int edits = 1 + i % 8;
    for (int e = 0; e < edits; ++e)
      bytes[where(rng)] = static_cast<char>(byte(rng));
    expect_loads_or_fails_cleanly(bytes, GetParam().format);
  }
}

TEST_P(DamagedRealFile, RandomBytesNeverCrash) {
  std::mt19937 rng(13);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int i = 0; i < 40; ++i) {
    std::string bytes(std::size_t(1) << (i % 12), '\0');
    for (char& c : bytes)
      c = static_cast<char>(byte(rng));
    expect_loads_or_fails_cleanly(bytes, GetParam().format);
  }
}

INSTANTIATE_TEST_SUITE_P(Models, DamagedRealFile,
                         ::testing::Values(Source{"cgal/cow.off", MeshFormat::Off},
                                           Source{"cgal/cube_quad.off", MeshFormat::Off},
                                           Source{"assimp/box.obj", MeshFormat::Obj},
                                           Source{"assimp/cube.ply", MeshFormat::Ply},
                                           Source{"assimp/cube_binary.ply", MeshFormat::Ply},
                                           Source{"assimp/Spider_ascii.stl", MeshFormat::Stl},
                                           Source{"assimp/Spider_binary.stl", MeshFormat::Stl}),
                         [](const auto& param_info) {
                           std::string name =
                               std::filesystem::path(param_info.param.file).filename().string();
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

}  // namespace
}  // namespace glint
