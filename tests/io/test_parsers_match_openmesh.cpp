// Glint's own parsers against an independent reader: OpenMesh 9's readers, given the same bytes,
// must find the same vertices and the same faces on every real model the setup fetches (OFF, OBJ,
// PLY and STL, ASCII and binary). OpenMesh reads well-formed files well; it is the malformed
// ones (tests/data/repro) where the two used to disagree, and Glint's parser alone decides.

#include <algorithm>
#include <fstream>

#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "glint/io/mesh_io.hpp"

#include "models.hpp"
#include "openmesh_reference_importer.hpp"

namespace glint {
namespace {

struct Reference {
  Array<glm::vec3> positions;
  std::vector<std::vector<Index>> polygons;
};

Reference read_with_openmesh(const std::filesystem::path& file) {
  test::SoupImporter soup(std::size_t(1) << 26, std::size_t(1) << 26);
  OpenMesh::IO::Options options;
  const std::string ext = file.extension().string();
  std::ifstream probe(file, std::ios::binary);
  std::string head(5, '\0');
  probe.read(head.data(), 5);
  if (ext == ".ply") {
    std::string header((std::istreambuf_iterator<char>(probe)), {});
    if (header.find("binary_little_endian") != std::string::npos)
      options += OpenMesh::IO::Options::Binary;
  }
  if (ext == ".stl" && head != "solid") options += OpenMesh::IO::Options::Binary;
  std::ifstream in(file, std::ios::binary);
  EXPECT_TRUE(OpenMesh::IO::IOManager().read(in, ext.substr(1), soup, options)) << file;
  Reference r;
  r.positions = std::move(soup.positions);
  for (std::size_t f = 0; f < soup.polygon_count(); ++f)
    r.polygons.emplace_back(soup.corners.begin() + std::ptrdiff_t(soup.offsets[f]),
                            soup.corners.begin() + std::ptrdiff_t(soup.offsets[f + 1]));
  return r;
}

// Glint's rule for a triangle it drops (mesh_io.cpp): repeated corners or no area.
bool degenerate(const Array<glm::vec3>& p, const std::vector<Index>& t) {
  if (t.size() != 3 || t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) return true;
  const glm::dvec3 a = p[t[0]], b = p[t[1]], c = p[t[2]];
  const double longest = std::max({glm::length(b - a), glm::length(c - b), glm::length(a - c)});
  return !(glm::length(glm::cross(b - a, c - a)) > 1e-12 * longest * longest);
}

class ParsersMatchOpenMesh : public ::testing::TestWithParam<const char*> {};

TEST_P(ParsersMatchOpenMesh, SameVerticesAndFaces) {
  const std::filesystem::path file = test::model_path(GetParam());
  const LoadedMesh ours = load_mesh(file);
  const Reference theirs = read_with_openmesh(file);
  ASSERT_EQ(ours.mesh.vertex_count(), theirs.positions.size());
  for (std::size_t v = 0; v < theirs.positions.size(); ++v)
    ASSERT_EQ(ours.mesh.positions[v], theirs.positions[v]) << "vertex " << v;
  // Glint keeps the non-degenerate triangles in order; a polygon of k corners becomes k − 2
  // triangles on its own corners.
  std::size_t next = 0, dropped = 0;
  for (const std::vector<Index>& polygon : theirs.polygons) {
    if (polygon.size() == 3 && degenerate(theirs.positions, polygon)) {
      ++dropped;
      continue;
    }
    for (std::size_t k = 0; k + 2 < polygon.size(); ++k, ++next) {
      ASSERT_LT(next, ours.mesh.face_count());
      const glm::uvec3 t = ours.mesh.triangles[next];
      if (polygon.size() == 3) {
        ASSERT_EQ(t, glm::uvec3(polygon[0], polygon[1], polygon[2])) << "face " << next;
        continue;
      }
      for (int c = 0; c < 3; ++c)
        ASSERT_NE(std::find(polygon.begin(), polygon.end(), t[c]), polygon.end())
            << "triangle " << next << " leaves its polygon";
    }
  }
  EXPECT_EQ(next, ours.mesh.face_count());
  // OpenMesh's STL reader drops facets whose corners merged before handing them over; Glint
  // reads every facet and counts those as degenerate.
  const bool stl = file.extension() == ".stl";
  if (!stl) {
    EXPECT_EQ(ours.report.polygons_read, theirs.polygons.size());
  }
  EXPECT_EQ(ours.report.degenerate_faces_removed,
            dropped + (ours.report.polygons_read - theirs.polygons.size()));
}

INSTANTIATE_TEST_SUITE_P(RealModels, ParsersMatchOpenMesh,
                         ::testing::Values("cgal/bear.off", "cgal/cow.off", "cgal/armadillo.off",
                                           "cgal/bunny00.off", "cgal/man.off", "cgal/elephant.off",
                                           "cgal/mannequin-devil.off", "cgal/degtri_sliding.off",
                                           "cgal/open_cube.off", "cgal/pig.stl",
                                           "glmark2/bunny.obj", "assimp/box.obj", "assimp/cube.ply",
                                           "assimp/cube_binary.ply", "assimp/Spider_ascii.stl",
                                           "assimp/Spider_binary.stl"),
                         [](const auto& param_info) {
                           std::string n = param_info.param;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

}  // namespace
}  // namespace glint
