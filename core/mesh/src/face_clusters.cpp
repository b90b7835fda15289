#include "glint/mesh/face_clusters.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "glint/mesh/parallel.hpp"

#include "morton_order.hpp"

namespace glint {

float normal_spread_tolerance(const glm::vec3& n0, const glm::vec3& n1, const glm::vec3& n2) {
  return 1.f
         - std::min(std::min(glm::dot(n0, n1), glm::dot(n1, n2)), std::min(glm::dot(n2, n0), 1.f));
}

namespace {

Array<Index> face_order(const TriangleMesh& mesh, const Array<glm::vec3>& positions) {
  Array<glm::vec3> centroids(mesh.face_count());
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    const glm::uvec3& t = mesh.triangles[f];
    centroids[f] = (positions[t.x] + positions[t.y] + positions[t.z]) / 3.f;
  }
  return detail::morton_order(centroids);
}

// A 64-bit fingerprint of the order and the faces it numbers: `faces`, `corners` and `vertices`
// together give every face's corners in the mesh's numbering. Equal for equal orders of equal
// meshes, different otherwise but with odds of about 2⁻⁶⁴. Four independent lanes read the
// arrays in sequence (a few milliseconds at a million faces); splitmix64's finaliser joins them.
std::uint64_t fingerprint(const FaceClusters& fc, std::size_t vertex_count) {
  const auto step = [](std::uint64_t h, std::uint64_t x) {
    h = (h ^ x) * 0x9e3779b97f4a7c15ull;
    return h ^ (h >> 29);
  };
  const auto finish = [](std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  };
  std::uint64_t lane[4] = {fc.faces.size(), vertex_count, 0x243f6a8885a308d3ull,
                           0x13198a2e03707344ull};
  for (std::size_t i = 0; i < fc.faces.size(); ++i) {
    lane[0] = step(lane[0], fc.faces[i]);
    lane[1] = step(lane[1], fc.corners[i].x);
    lane[2] = step(lane[2], fc.corners[i].y);
    lane[3] = step(lane[3], fc.corners[i].z);
  }
  for (std::size_t j = 0; j < fc.vertices.size(); ++j)
    lane[j & 3] = step(lane[j & 3], fc.vertices[j]);
  std::uint64_t h = 0;
  for (const std::uint64_t l : lane)
    h = finish(h ^ l);
  return h == 0 ? 1 : h;  // 0 stands for the mesh's own order
}

// A cone around the normalised mean, widened a little so float rounding never makes it too tight.
template <typename Each>
NormalCone cone_of(Each&& each) {
  glm::vec3 sum(0.f);
  each([&](const glm::vec3& n) { sum += n; });
  NormalCone cone;
  const float length = glm::length(sum);
  if (!(length > 0.f)) return cone;
  cone.axis = sum / length;
  float lowest = 1.f;
  each([&](const glm::vec3& n) { lowest = std::min(lowest, glm::dot(n, cone.axis)); });
  cone.cos_half = std::max(-1.f, lowest - 1e-5f);
  cone.sin_half = std::sqrt(std::max(0.f, 1.f - cone.cos_half * cone.cos_half));
  return cone;
}

}  // namespace

namespace {

// Bounds of `count` faces: their unit normals, and their corners' vertex normals (three a face).
NormalBounds bounds_of(const glm::vec3* face_normals, const glm::vec3* corner_normals,
                       std::size_t count) {
  NormalBounds b;
  b.face_normals = cone_of([&](auto&& visit) {
    for (std::size_t i = 0; i < count; ++i)
      visit(face_normals[i]);
  });
  b.vertex_normals = cone_of([&](auto&& visit) {
    for (std::size_t i = 0; i < 3 * count; ++i)
      visit(corner_normals[i]);
  });
  for (std::size_t i = 0; i < count; ++i) {
    const glm::vec3* n = corner_normals + 3 * i;
    b.spread_tolerance = std::max(b.spread_tolerance, normal_spread_tolerance(n[0], n[1], n[2]));
  }
  const double cos_n = b.vertex_normals.cos_half;
  if (cos_n > 0.0) {
    const double q = direction_cull_margin(b.spread_tolerance) / cos_n;
    if (q < 0.5) {
      const double alpha = std::acos(std::min(1.0, cos_n)) + std::asin(q);
      if (alpha < 3.0) {
        b.direction_cos = float(std::cos(alpha));
        b.direction_sin = float(std::sin(alpha));
      }
    }
  }
  return b;
}

}  // namespace

void update_cluster_bounds(FaceClusters& fc, const TriangleMesh& mesh,
                           const Array<glm::vec3>& face_normals,
                           const Array<glm::vec3>& vertex_normals) {
  fc.face_normals.resize(fc.faces.size());
  fc.positions.resize(fc.vertices.size());
  fc.vertex_normals.resize(fc.vertices.size());
  const auto nv = static_cast<std::ptrdiff_t>(fc.vertices.size());
#pragma omp parallel for schedule(static) if (nv > kParallelFrom)
  for (std::ptrdiff_t j = 0; j < nv; ++j) {
    fc.positions[j] = mesh.positions[fc.vertices[j]];
    fc.vertex_normals[j] = vertex_normals[fc.vertices[j]];
  }
  // Cluster by cluster, its faces' corners are gathered once; the cluster's bounds and its
  // groups' are read from the copy.
  const auto nc = static_cast<std::ptrdiff_t>(fc.clusters.size());
#pragma omp parallel for schedule(static) if (nc * std::ptrdiff_t(kFacesPerCluster) > kParallelFrom)
  for (std::ptrdiff_t c = 0; c < nc; ++c) {
    FaceCluster& cluster = fc.clusters[c];
    glm::vec3 normals[3 * kFacesPerCluster], corners[3 * kFacesPerCluster];
    const std::size_t count = cluster.last - cluster.first;
    for (std::size_t i = 0; i < count; ++i) {
      const Index at = cluster.first + Index(i);
      fc.face_normals[at] = face_normals[fc.faces[at]];
      for (int k = 0; k < 3; ++k) {
        normals[3 * i + k] = fc.vertex_normals[fc.corners[at][k]];
        corners[3 * i + k] = fc.positions[fc.corners[at][k]];
      }
    }
    const glm::vec3* cluster_normals = &fc.face_normals[cluster.first];
    cluster.bounds = bounds_of(cluster_normals, normals, count);
    for (std::size_t g = 0; g < count; g += kFacesPerGroup) {
      const std::size_t n = std::min(kFacesPerGroup, count - g);
      fc.groups[(cluster.first + g) / kFacesPerGroup] =
          bounds_of(cluster_normals + g, normals + 3 * g, n);
    }
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (std::size_t i = 0; i < 3 * count; ++i) {
      lo = glm::min(lo, corners[i]);
      hi = glm::max(hi, corners[i]);
    }
    cluster.centre = 0.5f * (lo + hi);
    float radius = 0.f;
    for (std::size_t i = 0; i < 3 * count; ++i)
      radius = std::max(radius, glm::length(corners[i] - cluster.centre));
    cluster.radius = radius * (1.f + 1e-5f);
  }
}

FaceClusters build_face_clusters(const TriangleMesh& mesh, const Array<glm::vec3>& face_normals,
                                 const Array<glm::vec3>& vertex_normals,
                                 const Array<glm::vec3>* order_positions) {
  static_assert(kFacesPerCluster % kFacesPerGroup == 0, "groups must tile clusters");
  FaceClusters fc;
  fc.faces = face_order(mesh, order_positions ? *order_positions : mesh.positions);
  Array<Index> number(mesh.vertex_count(), kNoIndex);
  fc.corners.resize(fc.faces.size());
  for (std::size_t i = 0; i < fc.faces.size(); ++i) {
    const glm::uvec3& t = mesh.triangles[fc.faces[i]];
    for (int k = 0; k < 3; ++k) {
      Index& v = number[t[k]];
      if (v == kNoIndex) {
        v = Index(fc.vertices.size());
        fc.vertices.push_back(t[k]);
      }
      fc.corners[i][k] = v;
    }
  }
  for (std::size_t first = 0; first < fc.faces.size(); first += kFacesPerCluster) {
    FaceCluster cluster;
    cluster.first = static_cast<Index>(first);
    cluster.last = static_cast<Index>(std::min(fc.faces.size(), first + kFacesPerCluster));
    fc.clusters.push_back(cluster);
  }
  fc.order = fingerprint(fc, mesh.vertex_count());
  fc.groups.resize((fc.faces.size() + kFacesPerGroup - 1) / kFacesPerGroup);
  update_cluster_bounds(fc, mesh, face_normals, vertex_normals);
  return fc;
}

}  // namespace glint
