#pragma once
// Silhouette lines as the eye sees them. A dense mesh gives silhouette edges far shorter than a
// pixel (a 1.2M-triangle scan: 190k of them at 720p), and a renderer pays for each segment it
// draws. The edges are joined into chains through the vertices that have exactly two of them,
// and a chain's vertex is dropped when the segment that replaces its run passes within a
// tolerance of it: in pixels on screen, and within another in depth measured in pixels at the
// chain's distance (so that the segment does not sink behind the surface it outlines). Ends and
// branch vertices stay. The result depends on the view (a zoom changes what a pixel is), not only
// on the viewer the edges were extracted for.

#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "glint/mesh/array.hpp"
#include "glint/mesh/triangle_mesh.hpp"
#include "glint/mesh/vertex_numbering.hpp"

namespace glint {

// World space to screen pixels: a rigid world-to-eye transform (the eye looks down −z), then
// x and y times `pixels_per_unit` (orthographic), or x/−z and y/−z times the focal length in
// pixels (perspective). Pixels are measured from the view axis; only distances matter here.
struct ScreenMapping {
  glm::dmat4 world_to_eye{1.0};
  bool perspective = false;
  double pixels_per_unit = 1.0;

  bool operator==(const ScreenMapping&) const = default;
};

struct ChainSimplification {
  double tolerance_px = 0.25;  // on screen
  // In depth: a line sinks into the surface beside its rim only past the depth step the
  // surface takes back for it (one depth slope per pixel of the line's width, and more).
  double depth_tolerance_px = 1.0;
  int max_run = 32;  // at most this many edges become one segment (bounds the work per run)
};

class SilhouetteChains {
 public:
  // Segments (vertex pairs) drawing `edges` within the tolerance; valid until the next call.
  // A closed chain smaller than the tolerance becomes one segment from a vertex to itself (a
  // dot). Indices must be below positions.size().
  const Array<glm::uvec2>& simplify(const Array<glm::uvec2>& edges,
                                    const Array<glm::vec3>& positions, const ScreenMapping& mapping,
                                    const ChainSimplification& options = {});

 private:
  // Everything below is numbered by the silhouette's own vertices (a few per cent of a dense
  // mesh's), so that walking and simplifying read compact arrays instead of the mesh's.
  VertexNumbering numbering_;      // silhouette vertex → mesh vertex: numbering_.vertices()
  std::vector<glm::dvec3> eye_;    // per silhouette vertex: its eye-space position
  std::vector<glm::uvec2> edges_;  // the edges in silhouette numbering
  std::vector<std::uint32_t> degree_;
  std::vector<glm::uvec2> incident_;   // the first two edges at each silhouette vertex
  std::vector<std::uint8_t> visited_;  // per edge
  std::vector<Index> chains_;          // every chain's vertices, one after another
  std::vector<std::size_t> chain_starts_;
  std::vector<Index> forward_, backward_;
  std::vector<std::vector<glm::uvec2>> thread_results_;
  Array<glm::uvec2> result_;
};

}  // namespace glint
