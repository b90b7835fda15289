#include "glint/highlights/highlight_solver.hpp"

#include <algorithm>
#include <chrono>
#include <tuple>

#include <glm/geometric.hpp>

#include "glint/mesh/bounds.hpp"
#include "glint/mesh/closest_point.hpp"
#include "glint/mesh/elapsed.hpp"

namespace glint {

HighlightSolver::HighlightSolver(const Surface& surface, const CurvatureField& curvature)
    : surface_(surface),
      curvature_(curvature),
      builder_(surface, curvature),
      diagonal_(bounding_box(surface.mesh(), surface.rest_positions()).diagonal()) {}

void HighlightSolver::reset() {
  searches_.clear();
  solved_.clear();
}

std::optional<glm::dvec3> HighlightSolver::position_of(const SurfacePoint& p) const {
  return surface_position(surface_.mesh(), p);
}

namespace {

// Whether a point lies in the footprint of a frame already given to another layer (within its
// rectangle, in front of it).
bool in_footprint(const ProjectorFrame& frame, const glm::dvec3& p) {
  const glm::dvec3 d = p - glm::dvec3(frame.center);
  return std::abs(glm::dot(d, glm::dvec3(frame.right))) <= 0.5 * double(frame.size.x)
         && std::abs(glm::dot(d, glm::dvec3(frame.up))) <= 0.5 * double(frame.size.y)
         && std::abs(glm::dot(d, glm::dvec3(frame.look))) <= double(frame.depth_range);
}

}  // namespace

std::size_t HighlightSolver::choose(const std::vector<IntensityMaximum>& candidates,
                                    const std::vector<glm::vec2>& sizes,
                                    const std::vector<ProjectorFrame>& taken) const {
  // A strict order on the candidates, so that the choice never depends on their order: maxima
  // inside a footprint another layer already shows after every free one (two layers on one model
  // show two highlights, not one star over another); then the broadest footprint, the smaller
  // residual, the lower face. (An anchored layer takes the maximum nearest its anchor, see
  // MaximaFinder::nearest.)
  auto key = [&](std::size_t k) {
    const bool covered = std::any_of(taken.begin(), taken.end(), [&](const ProjectorFrame& f) {
      return in_footprint(f, candidates[k].position);
    });
    const double broad = -double(std::min(sizes[k].x, sizes[k].y));
    return std::tuple(covered, broad, candidates[k].residual, candidates[k].face);
  };
  std::size_t best = 0;
  for (std::size_t k = 1; k < candidates.size(); ++k)
    if (key(k) < key(best)) best = k;
  return best;
}

double HighlightSolver::projector_radius(const HighlightDocument& d) const {
  return d.projector_radius > 0 ? d.projector_radius : 0.05 * diagonal_;
}

std::optional<IntensityMaximum> HighlightSolver::pinned_point(const HighlightLayer& layer,
                                                              const Illumination& lit) const {
  if (!layer.anchor) return std::nullopt;
  const std::optional<glm::dvec3> from = position_of(*layer.anchor);
  if (!from) return std::nullopt;
  // Between two keys: the surface point nearest the blend of their positions.
  const SurfacePoint at = layer.pin_segment
                              ? pinned_between(surface_.mesh(), *layer.anchor,
                                               layer.pin_segment->to, layer.pin_segment->progress)
                              : *layer.anchor;

  const TriangleMesh& m = surface_.mesh();
  const glm::uvec3 t = m.triangles[at.face];
  const Array<glm::vec3>& normals = surface_.vertex_normals();
  const double a = at.alpha, b = at.beta;
  IntensityMaximum out;
  out.face = at.face;
  out.alpha = a;
  out.beta = b;
  out.position = *position_of(at);
  const glm::dvec3 n = (1 - a - b) * glm::dvec3(normals[t.x]) + a * glm::dvec3(normals[t.y])
                       + b * glm::dvec3(normals[t.z]);
  out.normal = glm::length(n) > 0 ? glm::normalize(n) : glm::dvec3(0, 0, 1);
  out.halfway = glm::dvec3(halfway_vector(lit, glm::vec3(out.position)));
  out.residual = glm::length(out.normal - out.halfway);
  return out;
}

const Array<std::uint8_t>* HighlightSolver::mask_for(std::size_t layer, const LayerRegion& region) {
  if (region.kind == LayerRegion::Kind::Whole) return nullptr;
  if (mask_regions_.size() <= layer) {
    mask_regions_.resize(layer + 1);
    masks_.resize(layer + 1);
  }
  if (masks_[layer].empty() || !(mask_regions_[layer] == region)) {
    const std::size_t nf = surface_.mesh().face_count();
    Array<std::uint8_t>& mask = masks_[layer];
    mask.assign(nf, 0);
    if (region.kind == LayerRegion::Kind::Component) {
      const auto& component = surface_.topology().face_component;
      for (std::size_t f = 0; f < nf; ++f)
        mask[f] = component[f] == region.component;
    } else {
      for (const std::uint32_t f : region.faces)
        if (f < nf) mask[f] = 1;
    }
    mask_regions_[layer] = region;
  }
  return &masks_[layer];
}

void HighlightSolver::search(std::size_t i, const HighlightLayer& l,
                             const Illumination& illumination,
                             const std::optional<glm::dvec3>& near, double sigma, double radius) {
  LayerSearch& s = searches_[i];
  if (s.answers(illumination, l.region, near, sigma, radius)) return;
  const auto start = std::chrono::steady_clock::now();
  // Layers before this one are up to date: one with the same inputs already holds the answer
  // (two layers on the whole surface, say), and its frames are the ones this one would build.
  const LayerSearch* same = nullptr;
  for (std::size_t k = 0; k < i && !same; ++k)
    if (searches_[k].answers(illumination, l.region, near, sigma, radius)) same = &searches_[k];
  if (same)
    s = *same;
  else
    find_maxima(i, l.region, illumination, near, sigma, radius, s);
  stats_.search_ms += ms_since(start);
  stats_.searched = true;
}

void HighlightSolver::find_maxima(std::size_t i, const LayerRegion& region,
                                  const Illumination& illumination,
                                  const std::optional<glm::dvec3>& near, double sigma,
                                  double radius, LayerSearch& s) {
  MaximaOptions options;
  options.face_mask = mask_for(i, region);
  s.maxima.clear();
  if (near) {
    if (auto m = finder_.nearest(surface_, illumination, *near, radius, options))
      s.maxima.push_back(*m);
  } else {
    s.maxima = finder_.find(surface_, illumination, options);
  }
  stats_.faces += finder_.stats().faces;
  stats_.solved += finder_.stats().solved;
  // Every candidate's footprint size, estimated; the frame itself is built for the chosen one
  // only (it evaluates the curvature in a ball: thousands of maxima on a raw scan).
  ProjectorOptions projector;
  projector.sigma = sigma;
  projector.radius = radius;
  s.sizes.clear();
  for (const IntensityMaximum& m : s.maxima)
    s.sizes.push_back(builder_.estimated_size(m, projector));
  s.frames.assign(s.maxima.size(), std::nullopt);
  s.valid = true;
  s.illumination = illumination;
  s.region = region;
  s.near = near;
  s.sigma = sigma;
  s.radius = radius;
}

const std::vector<SolvedLayer>& HighlightSolver::solve(const HighlightDocument& document,
                                                       const Viewer& viewer) {
  const std::size_t n = document.layers.size();
  const Illumination illumination{document.light, viewer};
  const double radius = projector_radius(document);
  stats_ = {};
  searches_.resize(n);
  std::vector<bool> pinned(n), searched(n);
  for (std::size_t i = 0; i < n; ++i) {
    const HighlightLayer& l = document.layers[i];
    pinned[i] = l.anchor_mode == AnchorMode::Surface;
    searched[i] = l.method == HighlightMethod::ProjectedTexture && !pinned[i];
    if (!searched[i]) {
      searches_[i].valid = false;
      continue;
    }
    const std::optional<glm::dvec3> near = l.anchor ? position_of(*l.anchor) : std::nullopt;
    search(i, l, illumination, near, document.sigma, radius);
  }
  const bool same_anchors = anchors_.size() == n && [&] {
    for (std::size_t i = 0; i < n; ++i)
      if (!(anchors_[i] == document.layers[i].anchor)) return false;
    return true;
  }();
  if (stats_.searched || !same_anchors || solved_.size() != n || searched != searched_layers_) {
    searched_layers_ = searched;
    // The chosen maxima; kept until the next search or anchor change. Anchored layers choose
    // first (the artist placed them), then the others in document order, each avoiding the
    // footprints already shown.
    solved_.assign(n, {});
    std::vector<ProjectorFrame> taken;
    for (const bool anchored : {true, false})
      for (std::size_t i = 0; i < n; ++i) {
        LayerSearch& s = searches_[i];
        if (!searched[i] || s.maxima.empty() || document.layers[i].anchor.has_value() != anchored)
          continue;
        const std::size_t best = s.near ? 0 : choose(s.maxima, s.sizes, taken);
        std::optional<ProjectorFrame>& frame = s.frames[best];
        if (!frame) {
          ProjectorOptions projector;
          projector.sigma = document.sigma;
          projector.radius = radius;
          frame = builder_.build(s.maxima[best], projector);
        }
        solved_[i].found = true;
        solved_[i].maximum = s.maxima[best];
        solved_[i].automatic = *frame;
        taken.push_back(*frame);  // automatic: offsets never change a choice
      }
    anchors_.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      anchors_[i] = document.layers[i].anchor;
  }
  solved_.resize(n);
  // Layers pinned to the surface: their point, wherever the light is (no search; the frame is
  // built again only when the point or the sizing moves).
  pinned_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const HighlightLayer& l = document.layers[i];
    if (!pinned[i] || l.method != HighlightMethod::ProjectedTexture) continue;
    const std::optional<IntensityMaximum> m = pinned_point(l, illumination);
    solved_[i] = {};
    if (!m) continue;
    Pinned& cache = pinned_[i];
    const std::tuple<Index, double, double, double, double> key{m->face, m->alpha, m->beta,
                                                                document.sigma, radius};
    if (!cache.frame || cache.key != key) {
      ProjectorOptions options;
      options.sigma = document.sigma;
      options.radius = radius;
      cache.frame = builder_.build(*m, options);
      cache.key = key;
    }
    solved_[i].found = true;
    solved_[i].maximum = *m;
    solved_[i].automatic = *cache.frame;
  }
  for (std::size_t i = 0; i < n; ++i)
    if (solved_[i].found)
      solved_[i].frame = apply_offsets(solved_[i].automatic, document.layers[i].offsets);
  return solved_;
}

}  // namespace glint
