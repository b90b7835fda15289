#include "glint/highlights/projector.hpp"

#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "glint/mesh/parallel.hpp"

namespace glint {

namespace {

float axis_size(double kappa, double cap, double sigma) {
  const double k = std::abs(kappa);
  const double from_curvature = k > 0 ? 2.0 / k * std::sqrt(std::max(0.0, 1.0 - sigma * sigma))
                                      : std::numeric_limits<double>::infinity();
  return float(std::min(2.0 * cap, from_curvature));
}

}  // namespace

ProjectorBuilder::ProjectorBuilder(const Surface& surface, const CurvatureField& curvature)
    : surface_(surface),
      curvature_(curvature),
      probe_(surface.mesh(), surface.topology(), surface.face_normals()) {}

ProjectorFrame ProjectorBuilder::build(const IntensityMaximum& maximum,
                                       const ProjectorOptions& options) {
  const glm::vec3 n = glm::normalize(glm::vec3(maximum.normal));
  PrincipalCurvature pc;
  double cap = curvature_.radius;
  if (options.radius > 0) {
    CurvatureOptions at_scale = curvature_.options;
    at_scale.radius = options.radius;
    pc = probe_.at(maximum.face, glm::vec3(maximum.position), n, at_scale);
    cap = options.radius;
  } else {
    pc = principal_curvature_at(curvature_, surface_.mesh(), surface_.vertex_normals(),
                                maximum.face, maximum.alpha, maximum.beta);
  }
  ProjectorFrame frame;
  frame.center = glm::vec3(maximum.position);
  frame.look = -n;
  // principal_curvature() returns a right-handed (emin, emax, n) with a canonical emin sign.
  frame.right = pc.emin;
  frame.up = pc.emax;
  if (!(glm::length(frame.right) > 0.5f)) {  // no curvature information: any tangent frame
    const glm::vec3 helper = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    frame.right = glm::normalize(glm::cross(helper, n));
    frame.up = glm::cross(n, frame.right);
  }
  frame.kappa = {pc.kmin, pc.kmax};
  frame.size = {axis_size(pc.kmin, cap, options.sigma), axis_size(pc.kmax, cap, options.sigma)};
  frame.depth_range = std::max(frame.size.x, frame.size.y);
  return frame;
}

glm::vec2 ProjectorBuilder::estimated_size(const IntensityMaximum& maximum,
                                           const ProjectorOptions& options) const {
  const PrincipalCurvature pc =
      principal_curvature_at(curvature_, surface_.mesh(), surface_.vertex_normals(), maximum.face,
                             maximum.alpha, maximum.beta);
  const double cap = options.radius > 0 ? options.radius : curvature_.radius;
  return {axis_size(pc.kmin, cap, options.sigma), axis_size(pc.kmax, cap, options.sigma)};
}

ProjectorFrame make_projector(const IntensityMaximum& maximum, const CurvatureField& curvature,
                              const Surface& surface, const ProjectorOptions& options) {
  return ProjectorBuilder(surface, curvature).build(maximum, options);
}

ProjectorFrame apply_offsets(const ProjectorFrame& frame, const ProjectorOffsets& o) {
  ProjectorFrame out = frame;
  out.center = frame.center + o.translate_u * frame.size.x * frame.right
               + o.translate_v * frame.size.y * frame.up;
  const float c = std::cos(o.rotation), s = std::sin(o.rotation);
  out.right = c * frame.right + s * frame.up;
  out.up = -s * frame.right + c * frame.up;
  out.size = {frame.size.x * o.scale_u, frame.size.y * o.scale_v};
  out.depth_range = frame.depth_range * std::max(o.scale_u, o.scale_v);
  return out;
}

glm::vec2 projective_texcoord(const ProjectorFrame& frame, const glm::vec3& p) {
  const glm::vec3 d = p - frame.center;
  return {glm::dot(d, frame.right) / frame.size.x + 0.5f,
          glm::dot(d, frame.up) / frame.size.y + 0.5f};
}

bool projector_covers(const ProjectorFrame& frame, const glm::vec3& p, const glm::vec3& normal) {
  if (!(glm::dot(normal, -frame.look) > 0.f)) return false;
  if (!(std::abs(glm::dot(p - frame.center, frame.look)) <= frame.depth_range)) return false;
  const glm::vec2 uv = projective_texcoord(frame, p);
  return uv.x >= 0.f && uv.x <= 1.f && uv.y >= 0.f && uv.y <= 1.f;
}

void projective_texcoords(const ProjectorFrame& frame, const Array<glm::vec3>& positions,
                          const Array<glm::vec3>& normals, Array<glm::vec2>& uv,
                          Array<std::uint8_t>& covered) {
  uv.resize(positions.size());
  covered.resize(positions.size());
  const auto n = static_cast<std::ptrdiff_t>(positions.size());
#pragma omp parallel for schedule(static) if (n > kParallelFrom)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    uv[i] = projective_texcoord(frame, positions[i]);
    covered[i] = projector_covers(frame, positions[i], normals[i]) ? 1 : 0;
  }
}

ProjectorFrame fit_texture_aspect(const ProjectorFrame& frame, int width, int height) {
  ProjectorFrame fitted = frame;
  if (width <= 0 || height <= 0 || width == height) return fitted;
  if (width > height)
    fitted.size.y *= float(height) / float(width);
  else
    fitted.size.x *= float(width) / float(height);
  return fitted;
}

}  // namespace glint
