#pragma once
// A CPU rasterizer that reproduces what the GPU sees, as the oracle for the shaders: the same
// mesh, the same camera matrix (VTK's composite projection), pixel centres, a depth buffer and
// perspective-correct barycentric interpolation. For each visible pixel it asks a callback
// whether the pixel is covered, given the face and the barycentric weights of its corners.

#include <functional>

#include <glm/mat4x4.hpp>

#include "glint/mesh/triangle_mesh.hpp"
#include "glint/render/image.hpp"

class vtkRenderer;

namespace glint::test {

struct RasterCamera {
  glm::dmat4 world_to_clip{1.0};
  int width = 0, height = 0;

  // Window coordinates (x right, y up, pixel centres at +0.5) of a world point.
  glm::dvec3 to_window(const glm::dvec3& p) const;
};

// The camera of `renderer` drawing into a window of width × height pixels.
RasterCamera raster_camera(vtkRenderer* renderer, int width, int height);

using PixelShader = std::function<bool(Index face, const glm::dvec3& barycentric)>;

// A mask, white where the visible surface is covered; rows top first, like rendered images.
Image rasterize_mask(const TriangleMesh& mesh, const RasterCamera& camera,
                     const PixelShader& shade);

}  // namespace glint::test
