// Loading real third-party models in every supported format: the counts must match what the
// model cards (TEST-MODELS) list, measured independently with OpenMesh 9.

#include <cmath>
#include <fstream>
#include <sstream>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "glint/io/mesh_io.hpp"
#include "glint/io/mesh_report.hpp"
#include "glint/mesh/error.hpp"
#include "glint/mesh/mesh_topology.hpp"

#include "models.hpp"

namespace glint {
namespace {

struct ModelCard {
  const char* file;
  std::size_t vertices;
  std::size_t triangles;
  std::size_t boundary_edges;
};

// Test names and failure messages show the file, not the struct's bytes.
void PrintTo(const ModelCard& x, std::ostream* os) {
  *os << x.file;
}

class RealModel : public ::testing::TestWithParam<ModelCard> {};

TEST_P(RealModel, LoadsWithTheListedCounts) {
  const ModelCard card = GetParam();
  const LoadedMesh loaded = load_mesh(test::model_path(card.file));
  const MeshTopology topo = build_topology(loaded.mesh);
  EXPECT_EQ(loaded.mesh.vertex_count(), card.vertices);
  EXPECT_EQ(loaded.mesh.face_count(), card.triangles);
  EXPECT_EQ(topo.boundary_edges, card.boundary_edges);
  EXPECT_EQ(topo.non_manifold_edges, 0u);
  EXPECT_EQ(topo.component_count, 1u);
}

INSTANTIATE_TEST_SUITE_P(TestModels, RealModel,
                         ::testing::Values(ModelCard{"cgal/bear.off", 13826, 27648, 0},
                                           ModelCard{"cgal/cow.off", 2904, 5804, 0},
                                           ModelCard{"cgal/armadillo.off", 26002, 52000, 0},
                                           ModelCard{"cgal/bunny00.off", 37706, 75408, 0},
                                           ModelCard{"cgal/man.off", 17495, 34986, 0},
                                           ModelCard{"cgal/elephant.off", 2775, 5558, 0},
                                           ModelCard{"cgal/mannequin-devil.off", 12977, 25888, 64},
                                           ModelCard{"cgal/pig.stl", 8642, 16848, 1296},
                                           ModelCard{"glmark2/bunny.obj", 34835, 69666, 0}),
                         [](const auto& param_info) {
                           std::string name =
                               std::filesystem::path(param_info.param.file).stem().string()
                               + std::filesystem::path(param_info.param.file).extension().string();
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

TEST(MeshIo, ElephantHasGenusThree) {
  // Euler: V − E + F = 2 − 2g for a closed surface.
  const LoadedMesh loaded = load_mesh(test::model_path("cgal/elephant.off"));
  const MeshTopology topo = build_topology(loaded.mesh);
  const long euler =
      long(loaded.mesh.vertex_count()) - long(topo.edges.size()) + long(loaded.mesh.face_count());
  EXPECT_EQ(euler, 2 - 2 * 3);
}

TEST(MeshIo, BinaryAndAsciiPlyOfTheSameCubeAgree) {
  const LoadedMesh binary = load_mesh(test::model_path("assimp/cube_binary.ply"));
  const LoadedMesh ascii = load_mesh(test::model_path("assimp/cube.ply"));
  EXPECT_TRUE(binary.report.binary);
  EXPECT_FALSE(ascii.report.binary);
  EXPECT_EQ(binary.mesh.face_count(), 12u);
  EXPECT_EQ(ascii.mesh.face_count(), 12u);  // six quads, triangulated
  EXPECT_EQ(ascii.report.polygons_triangulated, 6u);
  const BoundingBox a = bounding_box(binary.mesh), b = bounding_box(ascii.mesh);
  EXPECT_GT(glm::length(a.max - a.min), 0.f);
  // Both are closed cubes: 8 corners, 18 edges.
  EXPECT_EQ(build_topology(binary.mesh).edges.size(), 18u);
  EXPECT_EQ(build_topology(ascii.mesh).edges.size(), 18u);
  EXPECT_GT(glm::length(b.max - b.min), 0.f);
}

TEST(MeshIo, AsciiAndBinaryStlOfTheSameSpiderAgree) {
  const LoadedMesh ascii = load_mesh(test::model_path("assimp/Spider_ascii.stl"));
  const LoadedMesh binary = load_mesh(test::model_path("assimp/Spider_binary.stl"));
  EXPECT_FALSE(ascii.report.binary);
  EXPECT_TRUE(binary.report.binary);
  // The model card: 1,368 triangles of which 56 are degenerate.
  EXPECT_EQ(ascii.report.polygons_read, 1368u);
  EXPECT_EQ(ascii.report.degenerate_faces_removed, 56u);
  EXPECT_EQ(ascii.mesh.face_count(), 1368u - 56u);
  EXPECT_EQ(binary.mesh.face_count(), ascii.mesh.face_count());
  EXPECT_EQ(binary.mesh.vertex_count(), ascii.mesh.vertex_count());
}

// Ear clipping must cover a concave polygon exactly once with triangles wound like the polygon;
// a fan would overlap itself and flip some triangles.
void expect_exact_cover(const TriangleMesh& m, const Array<glm::vec3>& ring) {
  glm::dvec3 polygon_normal(0.0);
  for (std::size_t i = 0; i < ring.size(); ++i)
    polygon_normal += glm::cross(glm::dvec3(ring[i]), glm::dvec3(ring[(i + 1) % ring.size()]));
  const double expected = 0.5 * glm::length(polygon_normal);
  double sum = 0.0;
  for (const glm::uvec3& t : m.triangles) {
    const glm::dvec3 c = glm::cross(glm::dvec3(m.positions[t.y] - m.positions[t.x]),
                                    glm::dvec3(m.positions[t.z] - m.positions[t.x]));
    EXPECT_GT(glm::dot(c, polygon_normal), 0.0) << "a triangle is wound against the polygon";
    sum += 0.5 * glm::length(c);
  }
  EXPECT_NEAR(sum, expected, 1e-5 * expected);
}

TEST(MeshIo, ConcavePolygonsTriangulateWithoutOverlap) {
  // A 7-pointed star (14 corners) and a comb (28 corners), tilted out of every axis plane.
  for (int shape = 0; shape < 2; ++shape) {
    Array<glm::vec3> ring;
    if (shape == 0) {
      for (int i = 0; i < 14; ++i) {
        const double a = 2 * 3.14159265358979 * i / 14, r = i % 2 ? 0.4 : 1.0;
        ring.emplace_back(float(r * std::cos(a)), float(r * std::sin(a)), 0.f);
      }
    } else {
      ring = {{0, 0, 0}, {6, 0, 0}, {6, 1, 0}};  // the back, then six teeth from right to left
      for (int t = 5; t >= 0; --t) {
        const float x = float(t);
        ring.insert(ring.end(),
                    {{x + 0.8f, 1, 0}, {x + 0.8f, 3, 0}, {x + 0.2f, 3, 0}, {x + 0.2f, 1, 0}});
      }
      ring.push_back({0, 1, 0});
    }
    const glm::vec3 axis = glm::normalize(glm::vec3(1, 2, 3));
    std::string obj;
    for (glm::vec3 p : ring) {
      p = p + 0.3f * p.x * axis;  // a shear keeps the polygon planar but tilted
      obj +=
          "v " + std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + "\n";
    }
    obj += "f";
    for (std::size_t i = 1; i <= ring.size(); ++i)
      obj += " " + std::to_string(i);
    obj += "\n";
    const LoadedMesh loaded = load_mesh_from_bytes(obj, MeshFormat::Obj, "concave.obj");
    EXPECT_EQ(loaded.mesh.face_count(), ring.size() - 2);
    expect_exact_cover(loaded.mesh, loaded.mesh.positions);
  }
}

TEST(MeshIo, KeyholePolygonIsFlaggedWhenTheReaderDropsRepeatedCorners) {
  // assimp's concave_polygon.obj joins a hole to its outline by a cut that visits two corners
  // twice; the parser drops the repeats (as OpenMesh's reader does) and the loader reports them.
  const LoadedMesh loaded = load_mesh(test::model_path("assimp/concave_polygon.obj"));
  ASSERT_EQ(loaded.report.polygons_read, 1u);
  bool warned = false;
  for (const std::string& w : loaded.report.warnings)
    warned |= w.rfind("2 repeated corners", 0) == 0;
  EXPECT_TRUE(warned);
}

TEST(MeshIo, QuadCubeSplitsIntoTwelveTriangles) {
  const LoadedMesh loaded = load_mesh(test::model_path("cgal/cube_quad.off"));
  EXPECT_EQ(loaded.report.polygons_read, 6u);
  EXPECT_EQ(loaded.mesh.face_count(), 12u);
  EXPECT_EQ(build_topology(loaded.mesh).boundary_edges, 0u);
}

TEST(MeshIo, DegenerateTrianglesAreRemovedAndCounted) {
  const LoadedMesh loaded = load_mesh(test::model_path("cgal/degtri_sliding.off"));
  EXPECT_EQ(loaded.report.degenerate_faces_removed, 4u);
  EXPECT_EQ(loaded.mesh.face_count(), 4u);
}

TEST(MeshIo, OpenModelsReportTheirBoundary) {
  EXPECT_EQ(build_topology(load_mesh(test::model_path("cgal/open_cube.off")).mesh).boundary_edges,
            4u);
}

TEST(MeshIo, SavedObjAndPlyReloadIdentically) {
  const LoadedMesh original = load_mesh(test::model_path("cgal/cow.off"));
  for (const char* ext : {".obj", ".ply", ".off"}) {
    SCOPED_TRACE(ext);
    const auto file = test::scratch_folder("saved") / (std::string("cow") + ext);
    save_mesh(original.mesh, file);
    const LoadedMesh again = load_mesh(file);
    std::filesystem::remove(file);
    EXPECT_EQ(again.mesh.positions, original.mesh.positions);  // 9 digits round-trip floats
    EXPECT_EQ(again.mesh.triangles, original.mesh.triangles);
  }
  EXPECT_THROW(save_mesh(original.mesh, std::filesystem::temp_directory_path() / "cow.stl"),
               InputError);
}

TEST(MeshIo, SavedOffReloadsIdentically) {
  const LoadedMesh original = load_mesh(test::model_path("cgal/cow.off"));
  const auto file = test::scratch_folder("saved") / "cow.off";
  save_mesh_off(original.mesh, file);
  const LoadedMesh again = load_mesh(file);
  std::filesystem::remove(file);
  ASSERT_EQ(again.mesh.vertex_count(), original.mesh.vertex_count());
  ASSERT_EQ(again.mesh.face_count(), original.mesh.face_count());
  for (std::size_t i = 0; i < original.mesh.vertex_count(); ++i)
    ASSERT_EQ(again.mesh.positions[i], original.mesh.positions[i]);  // 9 digits round-trip floats
  EXPECT_EQ(again.mesh.triangles, original.mesh.triangles);
}

TEST(MeshIo, ExtensionIsCaseInsensitive) {
  EXPECT_EQ(mesh_format_for("A.STL"), MeshFormat::Stl);
  EXPECT_EQ(mesh_format_for("b.Obj"), MeshFormat::Obj);
  EXPECT_THROW(mesh_format_for("c.blend"), InputError);
}

}  // namespace
}  // namespace glint
