#pragma once
// The highlight texture projector (the survey's eq. 9–10): a parallel projection centred at the
// maximal-intensity point, looking along −N, with up = e_max and right = e_min taken from the
// curvature tensor interpolated at the point; V = [e_min e_max −N]ᵀ (x right, y up, z along look).
// Each axis is sized by the curvature along it:
//
//   s = min(2r, (2/|κ|)·sqrt(1 − σ²))
//
// the width of the cap where N·N_max ≥ σ on a sphere of radius 1/|κ|, capped at the curvature
// ball's diameter (the estimate knows nothing beyond it).

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "glint/highlights/maximal_intensity.hpp"
#include "glint/mesh/curvature.hpp"
#include "glint/mesh/surface.hpp"

namespace glint {

struct ProjectorFrame {
  glm::vec3 center{0.f};
  glm::vec3 right{1.f, 0.f, 0.f};  // e_min
  glm::vec3 up{0.f, 1.f, 0.f};     // e_max; right × up = −look
  glm::vec3 look{0.f, 0.f, -1.f};  // −N
  glm::vec2 size{1.f};             // s_u (along right), s_v (along up)
  glm::vec2 kappa{0.f};            // curvature along right and along up
  float depth_range = 1.f;         // texture only where |(p − c)·look| ≤ depth_range
};

struct ProjectorOptions {
  double sigma = 0.9;  // cosine at the highlight's edge
  // Curvature scale of the frame: 0 interpolates the per-vertex field (whose ball radius then
  // caps the size); r > 0 evaluates the tensor in a ball of radius r around the maximum, the
  // highlight's own scale, and caps the size at 2r.
  double radius = 0.0;
};

// Builds projector frames for one surface and curvature field, keeping scratch between calls
// (one per frame loop).
class ProjectorBuilder {
 public:
  ProjectorBuilder(const Surface& surface, const CurvatureField& curvature);
  ProjectorFrame build(const IntensityMaximum& maximum, const ProjectorOptions& options = {});
  // The footprint's size from the per-vertex curvature field interpolated at the maximum, capped
  // as build() caps it: a cheap stand-in for ranking many maxima (a raw scan has thousands),
  // where build() evaluates the tensor in a ball for each.
  glm::vec2 estimated_size(const IntensityMaximum& maximum, const ProjectorOptions& options) const;

 private:
  const Surface& surface_;
  const CurvatureField& curvature_;
  CurvatureProbe probe_;
};

// One frame, without keeping scratch.
ProjectorFrame make_projector(const IntensityMaximum& maximum, const CurvatureField& curvature,
                              const Surface& surface, const ProjectorOptions& options = {});

// The artist's edits, relative to the automatic frame.
struct ProjectorOffsets {
  float translate_u = 0.f;  // along right, in units of s_u
  float translate_v = 0.f;  // along up, in units of s_v
  float rotation = 0.f;     // radians about look, counter-clockwise as the projector sees it
  float scale_u = 1.f;
  float scale_v = 1.f;

  bool operator==(const ProjectorOffsets&) const = default;
};

ProjectorFrame apply_offsets(const ProjectorFrame& frame, const ProjectorOffsets& offsets);

// The frame a width × height texture is projected with: the texture keeps its aspect inside the
// footprint, its longer side across the footprint's side, the other shortened (s_v · h/w for a
// wide texture, s_u · w/h for a tall one). The curvature's stretch of the footprint stays; a
// square texture, or a size that is not positive, leaves the frame as it is. Gizmo, renderer
// and exports all use this frame.
ProjectorFrame fit_texture_aspect(const ProjectorFrame& frame, int width, int height);

// Texture coordinates u = (p − c)·right / s_u + ½, v = (p − c)·up / s_v + ½, the single CPU
// definition of the projection (the shader mirrors it).
glm::vec2 projective_texcoord(const ProjectorFrame& frame, const glm::vec3& p);
// True where the projector may texture the point: the surface faces it (N·(−look) > 0) and the
// point lies within the depth range, inside the [0,1]² footprint.
bool projector_covers(const ProjectorFrame& frame, const glm::vec3& p, const glm::vec3& normal);

void projective_texcoords(const ProjectorFrame& frame, const Array<glm::vec3>& positions,
                          const Array<glm::vec3>& normals, Array<glm::vec2>& uv,
                          Array<std::uint8_t>& covered);

}  // namespace glint
