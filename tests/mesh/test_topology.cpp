#include <gtest/gtest.h>

#include "glint/mesh/mesh_topology.hpp"

#include "shapes.hpp"

namespace glint {
namespace {

TEST(Topology, ClosedSphereSatisfiesEuler) {
  for (int level = 0; level <= 4; ++level) {
    const TriangleMesh m = test::make_icosphere(level);
    const MeshTopology t = build_topology(m);
    EXPECT_EQ(long(m.vertex_count()) - long(t.edges.size()) + long(m.face_count()), 2);
    EXPECT_EQ(t.boundary_edges, 0u);
    EXPECT_EQ(t.non_manifold_edges, 0u);
    EXPECT_EQ(t.inconsistent_edges, 0u);
    EXPECT_EQ(t.component_count, 1u);
    EXPECT_EQ(2 * t.edges.size(), 3 * m.face_count());  // closed triangle mesh
  }
}

TEST(Topology, OpenCylinderHasTwoBoundaryLoops) {
  const TriangleMesh m = test::make_cylinder(1.0, 2.0, 24, 5);
  const MeshTopology t = build_topology(m);
  EXPECT_EQ(t.boundary_edges, 48u);
  EXPECT_EQ(long(m.vertex_count()) - long(t.edges.size()) + long(m.face_count()), 0);  // annulus
}

TEST(Topology, ThreeFacesOnOneEdgeAreNonManifold) {
  TriangleMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  m.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  const MeshTopology t = build_topology(m);
  EXPECT_EQ(t.non_manifold_edges, 1u);
  EXPECT_EQ(t.edge_face_count[0], 3u);  // edge (0, 1) sorts first
  EXPECT_EQ(t.edges[0], glm::uvec2(0, 1));
}

TEST(Topology, ComponentsAndIsolatedVertices) {
  TriangleMesh m = test::make_icosphere(1);
  const std::size_t offset = m.vertex_count();
  TriangleMesh second = test::make_icosphere(0);
  for (const glm::vec3& p : second.positions)
    m.positions.push_back(p + glm::vec3(5, 0, 0));
  for (const glm::uvec3& f : second.triangles)
    m.triangles.push_back(f + glm::uvec3(Index(offset)));
  m.positions.push_back({9, 9, 9});  // used by no face
  const MeshTopology t = build_topology(m);
  EXPECT_EQ(t.component_count, 2u);
  EXPECT_EQ(t.isolated_vertices, 1u);
  EXPECT_EQ(t.face_component.front(), 0u);
  EXPECT_EQ(t.face_component.back(), 1u);
}

TEST(Topology, FlippedFaceIsReportedAsInconsistent) {
  TriangleMesh m = test::make_icosphere(1);
  std::swap(m.triangles[3].y, m.triangles[3].z);
  EXPECT_EQ(build_topology(m).inconsistent_edges, 3u);
}

TEST(Topology, AdjacencyRowsAreSymmetric) {
  const TriangleMesh m = test::make_torus(3, 1, 12, 8);
  const MeshTopology t = build_topology(m);
  for (Index v = 0; v < m.vertex_count(); ++v) {
    EXPECT_EQ(t.vertex_offsets[v + 1] - t.vertex_offsets[v], 6u);  // regular torus grid
    for (Index k = t.vertex_offsets[v]; k < t.vertex_offsets[v + 1]; ++k) {
      const glm::uvec2 e = t.edges[t.vertex_edges[k]];
      EXPECT_TRUE((e.x == v && e.y == t.vertex_neighbors[k])
                  || (e.y == v && e.x == t.vertex_neighbors[k]));
    }
  }
  for (std::size_t f = 0; f < m.face_count(); ++f)
    for (int k = 0; k < 3; ++k) {
      const glm::uvec2 e = t.edges[t.face_edges[f][k]];
      const Index a = m.triangles[f][k], b = m.triangles[f][(k + 1) % 3];
      EXPECT_EQ(e, glm::uvec2(std::min(a, b), std::max(a, b)));
    }
}

}  // namespace
}  // namespace glint
