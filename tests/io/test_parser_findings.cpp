// The fuzzer's findings in the mesh parsers (tests/data/repro), each pinned down: the files that
// were read with silently wrong geometry now read right, the ones that hung, threw an internal
// error or hit undefined behaviour now give a clear message with the place, and a few unclear
// messages are clear. The answers come from reading each file by hand.

#include <chrono>
#include <cmath>
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "glint/io/mesh_io.hpp"
#include "glint/io/mesh_report.hpp"
#include "glint/mesh/error.hpp"

#include "models.hpp"

namespace glint {
namespace {

std::filesystem::path repro(const std::string& name) {
  return test::test_data_path("repro/" + name);
}

std::string error_of(const std::string& bytes, MeshFormat format) {
  try {
    load_mesh_from_bytes(bytes, format, "test");
  } catch (const InputError& e) {
    return e.detail();
  }
  ADD_FAILURE() << "loaded although broken:\n" << bytes;
  return {};
}

std::string error_of(const std::filesystem::path& file) {
  try {
    load_mesh(file);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file.string());
    return e.detail();
  }
  ADD_FAILURE() << file << " loaded although broken";
  return {};
}

void expect_contains(const std::string& message, const std::string& part) {
  EXPECT_NE(message.find(part), std::string::npos) << "message: " << message;
}

// Found by tests/fuzz: a quad whose last two corners coincide loses one of its two triangles;
// the warning read the place of "the first polygon that lost everything", which did not exist.
TEST(ParserFindings, AQuadLosingOneTriangleIsNamedInTheWarning) {
  const LoadedMesh loaded = load_mesh(repro("fuzz_quad_losing_one_triangle.off"));
  EXPECT_EQ(loaded.mesh.face_count(), 1u);
  ASSERT_EQ(loaded.report.degenerate_faces_removed, 1u);
  ASSERT_FALSE(loaded.report.warnings.empty());
  EXPECT_NE(loaded.report.warnings.back().find("line 8"), std::string::npos)
      << loaded.report.warnings.back();
}

// Found by tests/fuzz (UBSan): a PLY list length of 1e43 was cast to long long for the message.
TEST(ParserFindings, AHugePlyListLengthIsNamedWithoutOverflow) {
  const std::string message = error_of(repro("fuzz_ply_list_length_1e43.ply"));
  EXPECT_NE(message.find("claims a list of 10000000000000000139372116959414099130712064 items"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("line 14: face 0"), std::string::npos) << message;
  // The same for a vertex index of 1e66.
  const std::string index = error_of(repro("fuzz_ply_vertex_index_1e66.ply"));
  EXPECT_NE(index.find("refers to vertex 99999999999999994532233386824744512570964657"),
            std::string::npos)
      << index;
}

TEST(ParserFindings, OffHeaderWithoutEdgeCountKeepsEveryValueInPlace) {
  const LoadedMesh m = load_mesh(repro("silent_shift_no_edge_count.off"));
  ASSERT_EQ(m.mesh.vertex_count(), 4u);
  ASSERT_EQ(m.mesh.face_count(), 2u);
  const BoundingBox box = bounding_box(m.mesh);
  EXPECT_EQ(box.max, glm::vec3(5, 6, 7));
  EXPECT_EQ(box.min, glm::vec3(0, 0, 0));
  EXPECT_EQ(m.mesh.positions[0], glm::vec3(5, 6, 7));
  EXPECT_EQ(m.mesh.triangles[1], glm::uvec3(1, 2, 3));
}

TEST(ParserFindings, OffFaceColourBelongsToItsLine) {
  const LoadedMesh m = load_mesh(repro("silent_face_colour_shift.off"));
  ASSERT_EQ(m.mesh.face_count(), 2u);
  EXPECT_EQ(m.report.degenerate_faces_removed, 0u);
  EXPECT_EQ(m.mesh.triangles[0], glm::uvec3(0, 1, 2));
  EXPECT_EQ(m.mesh.triangles[1], glm::uvec3(1, 3, 2));
}

TEST(ParserFindings, OffTrailingTokenNeitherHangsNorShiftsTheNextFace) {
  const auto start = std::chrono::steady_clock::now();
  const LoadedMesh m = load_mesh(repro("hang_face_trailing_token.off"));
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
  ASSERT_EQ(m.mesh.face_count(), 2u);
  EXPECT_EQ(m.mesh.triangles[0], glm::uvec3(0, 1, 2));
  EXPECT_EQ(m.mesh.triangles[1], glm::uvec3(0, 2, 1));
}

TEST(ParserFindings, StlVerticesOnOneLineAreThreeCorners) {
  const LoadedMesh m = load_mesh(repro("silent_stl_vertices_on_one_line.stl"));
  ASSERT_EQ(m.mesh.face_count(), 3u);
  EXPECT_EQ(m.report.degenerate_faces_removed, 0u);
  EXPECT_EQ(m.mesh.vertex_count(), 7u);  // the first and last facets share an edge
  EXPECT_EQ(bounding_box(m.mesh).max, glm::vec3(6, 6, 5));
}

TEST(ParserFindings, RepeatedCornersLeaveNoShortPolygonForTheTriangulation) {
  // Faces such as "4 1 2 2 22" drop to three corners, and the reader's reservation of
  // "corners − 2 × polygons" wrapped; the file is valid OFF (a stray 'm' is a face colour).
  const LoadedMesh r = load_mesh(repro("reserve_underflow.off"));
  EXPECT_EQ(r.report.polygons_read, 25u);
  for (const glm::uvec3& t : r.mesh.triangles)
    for (int k = 0; k < 3; ++k)
      ASSERT_LT(t[k], r.mesh.vertex_count());
  // The same kind of face in a small file, with the repeated corner counted.
  const LoadedMesh m = load_mesh_from_bytes(
      "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n4 0 1 1 2\n3 1 3 2\n", MeshFormat::Off, "t.off");
  EXPECT_EQ(m.mesh.face_count(), 2u);
  bool warned = false;
  for (const std::string& w : m.report.warnings)
    warned |= w.rfind("1 repeated corners", 0) == 0;
  EXPECT_TRUE(warned);
}

TEST(ParserFindings, LongPolygonsDropTheirRepeats) {
  // A convex polygon of n corners on a circle, visited once more in part at its end (repeats).
  const auto polygon = [](int n, int repeats) {
    std::string obj;
    for (int i = 0; i < n; ++i) {
      const double a = 2 * 3.141592653589793 * i / n;
      obj += "v " + std::to_string(std::cos(a)) + " " + std::to_string(std::sin(a)) + " 0\n";
    }
    obj += "f";
    for (int i = 1; i <= n; ++i)
      obj += " " + std::to_string(i);
    for (int i = 1; i <= repeats; ++i)
      obj += " " + std::to_string(2 * i);
    return obj + "\n";
  };
  for (const int n : {10, 300}) {
    const LoadedMesh m = load_mesh_from_bytes(polygon(n, 5), MeshFormat::Obj, "ring.obj");
    EXPECT_EQ(m.mesh.face_count(), std::size_t(n - 2)) << n;
    bool warned = false;
    for (const std::string& w : m.report.warnings)
      warned |= w.rfind("5 repeated corners", 0) == 0;
    EXPECT_TRUE(warned) << n;
  }
  // A fuzzer's polygon of 400,000 corners on three vertices: the repeats go in one sort.
  std::string big = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n400000";
  for (int i = 0; i < 400000; ++i)
    big += i % 3 == 0 ? " 0" : (i % 3 == 1 ? " 1" : " 2");
  const auto start = std::chrono::steady_clock::now();
  const LoadedMesh m = load_mesh_from_bytes(big + "\n", MeshFormat::Off, "big.off");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
  EXPECT_EQ(m.mesh.face_count(), 1u);
}

TEST(ParserFindings, CoordinateBeyondFloatIsANumberError) {
  expect_contains(error_of(repro("internal_error_ply_1e300_coord.ply")),
                  "line 10: vertex 0 has x beyond single precision");
  expect_contains(error_of("OFF\n3 1 0\n1e39 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", MeshFormat::Off),
                  "line 3: vertex 0 coordinate '1e39' is beyond single precision");
  expect_contains(error_of("v 0 0 -1e39\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", MeshFormat::Obj),
                  "line 1: vertex coordinate '-1e39' is beyond single precision");
}

TEST(ParserFindings, PropertylessPlyElementIsSkippedAtOnce) {
  const auto start = std::chrono::steady_clock::now();
  const LoadedMesh m = load_mesh(repro("hang_ply_propertyless_element.ply"));
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
  EXPECT_EQ(m.mesh.face_count(), 1u);
}

TEST(ParserFindings, PlyListLengthsMustBeWholeNumbers) {
  expect_contains(error_of(repro("ub_ply_nan_list_count.ply")),
                  "line 13: face 0 property vertex_indices has a list length that is not a whole");
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n";
  expect_contains(error_of(header + "3.5 0 1 2\n", MeshFormat::Ply), "not a whole number");
  expect_contains(error_of(header + "inf 0 1 2\n", MeshFormat::Ply), "not a whole number");
}

TEST(ParserFindings, ObjRepeatedCornerNamesItsLine) {
  expect_contains(error_of(repro("unclear_obj_repeated_corner.obj")),
                  "line 4: all 1 faces are degenerate");
}

TEST(ParserFindings, OffCountsOnTheKeywordLine) {
  const LoadedMesh m =
      load_mesh_from_bytes("OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", MeshFormat::Off, "t.off");
  EXPECT_EQ(m.mesh.face_count(), 1u);
}

TEST(ParserFindings, PlyPropertiesAndElementsInAnyOrderButNoneTwice) {
  const std::string duplicate =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float x\n"
      "property float y\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  expect_contains(error_of(duplicate, MeshFormat::Ply), "has the property 'x' twice");
  // Faces before vertices, a signed 8-bit list count: both are valid PLY.
  const LoadedMesh m = load_mesh_from_bytes(
      "ply\nformat ascii 1.0\nelement face 1\nproperty list int8 int vertex_indices\n"
      "element vertex 3\nproperty float z\nproperty float y\nproperty float x\nend_header\n"
      "3 0 1 2\n0 0 0\n0 0 1\n0 2 0\n",
      MeshFormat::Ply, "t.ply");
  ASSERT_EQ(m.mesh.face_count(), 1u);
  EXPECT_EQ(m.mesh.positions[1], glm::vec3(1, 0, 0));  // z y x order honoured
  EXPECT_EQ(m.mesh.positions[2], glm::vec3(0, 2, 0));
}

TEST(ParserFindings, BinaryStlWithSolidHeaderReportsItsCount) {
  std::string bytes(84 + 50, '\0');
  std::memcpy(bytes.data(), "solid made by an exporter", 25);
  const std::uint32_t claimed = 7;
  std::memcpy(bytes.data() + 80, &claimed, 4);
  expect_contains(error_of(bytes, MeshFormat::Stl), "binary STL header claims 7 triangles");
}

}  // namespace
}  // namespace glint
