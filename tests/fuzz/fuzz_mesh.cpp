// One harness per mesh format (GLINT_FUZZ_FORMAT picks it at compile time): a mesh read from
// any bytes has finite positions and in-range, non-degenerate triangle indices.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "glint/io/mesh_io.hpp"

#include "fuzz_harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace glint;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  fuzz::refuse_clearly([&] {
    const LoadedMesh loaded = load_mesh_from_bytes(bytes, MeshFormat::GLINT_FUZZ_FORMAT, "input");
    const TriangleMesh& mesh = loaded.mesh;
    fuzz::require(mesh.face_count() > 0, "a mesh without faces was accepted");
    for (const glm::vec3& p : mesh.positions)
      fuzz::require(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z),
                    "a position is not finite");
    const std::size_t n = mesh.vertex_count();
    for (const glm::uvec3& t : mesh.triangles) {
      fuzz::require(t.x < n && t.y < n && t.z < n, "a corner index is out of range");
      fuzz::require(t.x != t.y && t.y != t.z && t.x != t.z, "a triangle repeats a corner");
    }
  });
  return 0;
}
