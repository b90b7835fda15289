#include "glint/mesh/mesh_topology.hpp"

#include <algorithm>
#include <numeric>

namespace glint {

namespace {

// Bucket every half-edge by its smaller vertex (a counting sort); within one small bucket the
// half-edges of one edge are neighbours after sorting by the larger vertex.
struct HalfEdge {
  Index other;   // larger vertex
  Index corner;  // 3 * face + k
};

void build_edges(const TriangleMesh& mesh, MeshTopology& topo) {
  const std::size_t nv = mesh.vertex_count(), nf = mesh.face_count();
  Array<Index> start(nv + 1, 0);
  for (const glm::uvec3& t : mesh.triangles)
    for (int k = 0; k < 3; ++k)
      ++start[std::min(t[k], t[(k + 1) % 3]) + 1];
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<HalfEdge> half(3 * nf);
  Array<Index> fill(start.begin(), start.end() - 1);
  for (std::size_t f = 0; f < nf; ++f) {
    const glm::uvec3& t = mesh.triangles[f];
    for (int k = 0; k < 3; ++k) {
      const Index a = t[k], b = t[(k + 1) % 3];
      half[fill[std::min(a, b)]++] = {std::max(a, b), static_cast<Index>(3 * f + k)};
    }
  }
  topo.face_edges.assign(nf, glm::uvec3(kNoIndex));
  for (Index v = 0; v < nv; ++v) {
    auto first = half.begin() + start[v], last = half.begin() + start[v + 1];
    std::sort(first, last, [](const HalfEdge& x, const HalfEdge& y) {
      return x.other != y.other ? x.other < y.other : x.corner < y.corner;
    });
    for (auto run = first; run != last;) {
      auto end = run;
      while (end != last && end->other == run->other)
        ++end;
      const auto e = static_cast<Index>(topo.edges.size());
      topo.edges.emplace_back(v, run->other);
      glm::uvec2 faces(kNoIndex);
      const auto count = static_cast<std::uint32_t>(end - run);
      // Orientation: the first two faces should traverse the edge in opposite directions.
      bool forward[2] = {false, false};
      for (auto h = run; h != end; ++h) {
        const Index f = h->corner / 3, k = h->corner % 3;
        topo.face_edges[f][k] = e;
        const auto i = static_cast<int>(h - run);
        if (i < 2) {
          faces[i] = f;
          forward[i] = mesh.triangles[f][k] == v;
        }
      }
      topo.edge_faces.push_back(faces);
      topo.edge_face_count.push_back(count);
      if (count == 1) ++topo.boundary_edges;
      if (count > 2) ++topo.non_manifold_edges;
      if (count == 2 && forward[0] == forward[1]) ++topo.inconsistent_edges;
      run = end;
    }
  }
}

void build_vertex_rows(const TriangleMesh& mesh, MeshTopology& topo) {
  const std::size_t nv = mesh.vertex_count();
  topo.vertex_offsets.assign(nv + 1, 0);
  for (const glm::uvec2& e : topo.edges) {
    ++topo.vertex_offsets[e.x + 1];
    ++topo.vertex_offsets[e.y + 1];
  }
  std::partial_sum(topo.vertex_offsets.begin(), topo.vertex_offsets.end(),
                   topo.vertex_offsets.begin());
  topo.vertex_neighbors.resize(2 * topo.edges.size());
  topo.vertex_edges.resize(2 * topo.edges.size());
  Array<Index> fill(topo.vertex_offsets.begin(), topo.vertex_offsets.end() - 1);
  for (std::size_t e = 0; e < topo.edges.size(); ++e) {
    const glm::uvec2& ab = topo.edges[e];
    topo.vertex_neighbors[fill[ab.x]] = ab.y;
    topo.vertex_edges[fill[ab.x]++] = static_cast<Index>(e);
    topo.vertex_neighbors[fill[ab.y]] = ab.x;
    topo.vertex_edges[fill[ab.y]++] = static_cast<Index>(e);
  }

  topo.vertex_face_offsets.assign(nv + 1, 0);
  for (const glm::uvec3& t : mesh.triangles)
    for (int k = 0; k < 3; ++k)
      ++topo.vertex_face_offsets[t[k] + 1];
  std::partial_sum(topo.vertex_face_offsets.begin(), topo.vertex_face_offsets.end(),
                   topo.vertex_face_offsets.begin());
  topo.vertex_faces.resize(3 * mesh.face_count());
  fill.assign(topo.vertex_face_offsets.begin(), topo.vertex_face_offsets.end() - 1);
  for (std::size_t f = 0; f < mesh.face_count(); ++f)
    for (int k = 0; k < 3; ++k)
      topo.vertex_faces[fill[mesh.triangles[f][k]]++] = static_cast<Index>(f);
  for (std::size_t v = 0; v < nv; ++v)
    topo.isolated_vertices += topo.vertex_face_offsets[v] == topo.vertex_face_offsets[v + 1];
}

Index find_root(Array<Index>& parent, Index x) {
  while (parent[x] != x)
    x = parent[x] = parent[parent[x]];
  return x;
}

void build_components(const TriangleMesh& mesh, MeshTopology& topo) {
  Array<Index> parent(mesh.vertex_count());
  std::iota(parent.begin(), parent.end(), Index{0});
  for (const glm::uvec2& e : topo.edges) {
    const Index a = find_root(parent, e.x), b = find_root(parent, e.y);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
  Array<Index> label(mesh.vertex_count(), kNoIndex);
  topo.face_component.resize(mesh.face_count());
  Index next = 0;
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    const Index root = find_root(parent, mesh.triangles[f].x);
    if (label[root] == kNoIndex) label[root] = next++;
    topo.face_component[f] = label[root];
  }
  topo.component_count = next;
}

}  // namespace

MeshTopology build_topology(const TriangleMesh& mesh) {
  MeshTopology topo;
  build_edges(mesh, topo);
  build_vertex_rows(mesh, topo);
  build_components(mesh, topo);
  return topo;
}

}  // namespace glint
