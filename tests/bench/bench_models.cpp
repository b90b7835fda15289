#include "bench_models.hpp"

#include <filesystem>
#include <map>
#include <mutex>

#include <glm/geometric.hpp>

#include "glint/io/mesh_io.hpp"
#include "glint/mesh/subdivision.hpp"
#include "glint/mesh/surface.hpp"

namespace glint::bench {

const TriangleMesh& real_model(const std::string& relative) {
  static std::map<std::string, TriangleMesh> cache;
  static std::mutex mutex;
  std::lock_guard lock(mutex);
  auto it = cache.find(relative);
  if (it == cache.end())
    it = cache.emplace(relative, load_mesh(std::filesystem::path(GLINT_MODELS_DIR) / relative).mesh)
             .first;
  return it->second;
}

const TriangleMesh& million_triangle_mesh() {
  static const TriangleMesh mesh = subdivide_loop(real_model("cgal/bunny00.off"), 2);
  return mesh;
}

const TriangleMesh& million_triangle_raw_scan() {
  static const TriangleMesh mesh = [] {
    TriangleMesh scan = million_triangle_mesh();
    const Surface surface{TriangleMesh(scan)};
    const Array<glm::vec3>& normals = surface.vertex_normals();
    double edges = 0;
    for (const glm::uvec3& t : scan.triangles)
      edges += glm::length(scan.positions[t.y] - scan.positions[t.x]);
    const float amplitude = float(edges / double(scan.face_count())) / 3.f;
    for (std::size_t v = 0; v < scan.positions.size(); ++v) {
      std::uint32_t h = std::uint32_t(v) * 2654435761u;  // Knuth's multiplicative hash
      h ^= h >> 15;
      h *= 2246822519u;
      h ^= h >> 13;
      const float noise = float(h & 0xffffu) / 65535.f * 2.f - 1.f;  // in [−1, 1]
      scan.positions[v] += amplitude * noise * normals[v];
    }
    return scan;
  }();
  return mesh;
}

namespace {

// The mesh as an OFF file in the temp folder; its path.
std::string written_to_temp(const TriangleMesh& mesh, const char* name) {
  const auto path = std::filesystem::temp_directory_path() / name;
  save_mesh_off(mesh, path);
  return path.string();
}

}  // namespace

const std::string& million_triangle_raw_scan_file() {
  static const std::string file =
      written_to_temp(million_triangle_raw_scan(), "glint-bench-raw-scan-1m.off");
  return file;
}

const std::string& million_triangle_file() {
  static const std::string file =
      written_to_temp(million_triangle_mesh(), "glint-bench-bunny-1m.off");
  return file;
}

}  // namespace glint::bench
