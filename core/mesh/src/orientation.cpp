#include "glint/mesh/orientation.hpp"

#include <utility>
#include <vector>

#include <glm/geometric.hpp>

namespace glint {

namespace {

// Whether face f traverses edge e from its lower to its higher vertex.
bool forward(const TriangleMesh& mesh, const MeshTopology& topo, Index f, Index e) {
  for (int k = 0; k < 3; ++k)
    if (topo.face_edges[f][k] == e) return mesh.triangles[f][k] == topo.edges[e].x;
  return false;
}

// Six times face f's signed-volume contribution, p0 · (p1 × p2).
double volume_term(const TriangleMesh& mesh, Index f) {
  const glm::uvec3 t = mesh.triangles[f];
  return glm::dot(glm::dvec3(mesh.positions[t.x]),
                  glm::cross(glm::dvec3(mesh.positions[t.y]), glm::dvec3(mesh.positions[t.z])));
}

// A closed, consistent mesh is inside out where one of its components encloses negative volume.
bool inside_out_anywhere(const TriangleMesh& mesh, const MeshTopology& topo) {
  std::vector<double> volume(topo.component_count, 0.0);
  for (std::size_t f = 0; f < mesh.face_count(); ++f)
    volume[topo.face_component[f]] += volume_term(mesh, Index(f));
  for (double v : volume)
    if (v < 0) return true;
  return false;
}

}  // namespace

OrientationReport orient_outward(TriangleMesh& mesh, MeshTopology& topo) {
  OrientationReport report;
  if (topo.inconsistent_edges == 0 && topo.boundary_edges == 0 && topo.non_manifold_edges == 0
      && !inside_out_anywhere(mesh, topo))
    return report;  // the common case, decided without the walk below
  const std::size_t nf = mesh.face_count();
  constexpr std::uint8_t kUnseen = 2;
  std::vector<std::uint8_t> flip(nf, kUnseen);
  std::vector<Index> patch, queue;
  for (Index seed = 0; seed < nf; ++seed) {
    if (flip[seed] != kUnseen) continue;
    // Breadth-first over manifold edges: each face's flip relative to the seed.
    patch.clear();
    queue.assign(1, seed);
    flip[seed] = 0;
    bool closed = true, orientable = true;
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const Index f = queue[q];
      patch.push_back(f);
      for (int k = 0; k < 3; ++k) {
        const Index e = topo.face_edges[f][k];
        if (!topo.is_manifold(e)) {
          closed = false;
          continue;
        }
        const glm::uvec2 faces = topo.edge_faces[e];
        const Index g = faces.x == f ? faces.y : faces.x;
        // Same direction along the shared edge: the two disagree, one must turn.
        const bool disagree = forward(mesh, topo, f, e) == forward(mesh, topo, g, e);
        const std::uint8_t wanted = std::uint8_t(flip[f] ^ std::uint8_t(disagree));
        if (flip[g] == kUnseen) {
          flip[g] = wanted;
          queue.push_back(g);
        } else if (flip[g] != wanted) {
          orientable = false;
        }
      }
    }
    if (!orientable) {
      ++report.non_orientable_patches;
      for (Index f : patch)
        flip[f] = 0;  // left as the file has it
      continue;
    }
    // The majority decides (the fewest faces turn); then a closed patch must enclose positive
    // volume: Σ p0 · (p1 × p2) / 6 over its faces, in their new orientation.
    std::size_t flipped = 0;
    for (Index f : patch)
      flipped += flip[f];
    bool invert = 2 * flipped > patch.size();
    if (closed) {
      double volume = 0;
      for (Index f : patch) {
        const double s = volume_term(mesh, f);
        volume += (flip[f] != 0) != invert ? -s : s;
      }
      if (volume < 0) {
        invert = !invert;
        ++report.patches_turned_outward;
      }
    }
    for (Index f : patch) {
      flip[f] = std::uint8_t((flip[f] != 0) != invert);
      if (flip[f]) {
        // (t0, t2, t1): edges (t0 t2, t2 t1, t1 t0) are the old third, second and first.
        std::swap(mesh.triangles[f].y, mesh.triangles[f].z);
        std::swap(topo.face_edges[f].x, topo.face_edges[f].z);
        ++report.faces_flipped;
      }
    }
  }
  if (report.faces_flipped > 0) {
    topo.inconsistent_edges = 0;
    for (std::size_t e = 0; e < topo.edges.size(); ++e)
      if (topo.is_manifold(e)) {
        const glm::uvec2 faces = topo.edge_faces[e];
        topo.inconsistent_edges +=
            forward(mesh, topo, faces.x, Index(e)) == forward(mesh, topo, faces.y, Index(e));
      }
  }
  return report;
}

std::vector<std::string> describe(const OrientationReport& o) {
  std::vector<std::string> lines;
  if (o.patches_turned_outward > 0)
    lines.push_back(std::to_string(o.patches_turned_outward)
                    + " closed parts were inside out and were turned outward");
  if (o.faces_flipped > 0)
    lines.push_back(std::to_string(o.faces_flipped)
                    + " faces in all were turned to face outward and agree with their neighbours");
  if (o.non_orientable_patches > 0)
    lines.push_back(std::to_string(o.non_orientable_patches)
                    + " parts cannot be oriented consistently and were left as read");
  return lines;
}

}  // namespace glint
