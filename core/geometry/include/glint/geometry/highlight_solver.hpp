#pragma once
// Where each highlight layer sits in the current frame: the maximal-intensity points inside the
// layer's region, the one the layer follows (nearest its stored anchor; without one, the broadest
// footprint — estimated from the per-vertex curvature, ProjectorBuilder::estimated_size() —
// outside the automatic footprints of the layers chosen before it — anchored layers
// first, then document order — so that two layers do not stack their stars on one maximum; ties
// broken by residual, then face), its automatic projector frame, and the frame
// with the artist's offsets applied. The choice is a function of the document, the light and the
// viewer only: no state from earlier calls. The search runs again only when the light, the viewer
// or the regions change: dragging a highlight changes offsets alone and costs no search. A layer
// pinned to the surface (AnchorMode::Surface) needs no search: it sits at its anchor (between two
// pin keys, at the surface point nearest the blend of their positions), with the automatic
// frame of that point, lit or not.

#include <optional>
#include <tuple>
#include <vector>

#include "glint/geometry/highlight_document.hpp"
#include "glint/geometry/maximal_intensity.hpp"
#include "glint/geometry/projector.hpp"

namespace glint {

struct SolvedLayer {
  bool found = false;  // a maximum lies in the region for this light and viewer
  IntensityMaximum maximum;
  ProjectorFrame automatic;  // the frame at the maximum
  ProjectorFrame frame;      // with the layer's offsets
};

struct SolveStats {
  double search_ms = 0;    // maximal-intensity searches of this call (0 when cached)
  std::size_t faces = 0;   // faces searched, over all layers
  std::size_t solved = 0;  // faces that reached the solve
  bool searched = false;
};

class HighlightSolver {
 public:
  HighlightSolver(const Surface& surface, const CurvatureField& curvature);

  // One entry per document layer (halfway-vector layers need no search and are not found).
  const std::vector<SolvedLayer>& solve(const HighlightDocument& document, const Viewer& viewer);
  const SolveStats& stats() const { return stats_; }
  // Drops the cached search (a result is the same with or without it).
  void reset();

  // The projector radius the document asks for, resolved against the model's size.
  double projector_radius(const HighlightDocument& document) const;

 private:
  const Array<std::uint8_t>* mask_for(std::size_t layer, const LayerRegion& region);
  std::optional<glm::dvec3> position_of(const SurfacePoint& point) const;  // none: not on the mesh
  // A surface-anchored layer's point this frame, as a maximum would be reported there.
  std::optional<IntensityMaximum> pinned_point(const HighlightLayer& layer,
                                               const Illumination& lit) const;
  std::size_t choose(const std::vector<IntensityMaximum>& candidates,
                     const std::vector<glm::vec2>& sizes, const std::optional<SurfacePoint>& anchor,
                     const std::vector<ProjectorFrame>& taken) const;

  const Surface& surface_;
  const CurvatureField& curvature_;
  MaximaFinder finder_;
  ProjectorBuilder builder_;
  double diagonal_;
  std::vector<SolvedLayer> solved_;
  std::vector<std::optional<SurfacePoint>> anchors_;  // what the current choice was made for
  std::vector<LayerRegion> mask_regions_;
  std::vector<Array<std::uint8_t>> masks_;
  // What the last search depended on.
  std::optional<Illumination> searched_for_;
  std::vector<LayerRegion> searched_regions_;
  std::vector<HighlightMethod> searched_methods_;
  std::vector<bool> searched_pinned_;
  struct Pinned {
    std::tuple<Index, double, double, double, double> key;  // face, α, β, σ, radius
    std::optional<ProjectorFrame> frame;
  };
  std::vector<Pinned> pinned_;
  double searched_sigma_ = 0, searched_radius_ = 0;
  std::vector<std::vector<IntensityMaximum>> maxima_;  // per layer, from the last search
  std::vector<std::vector<glm::vec2>> sizes_;          // their footprints, estimated
  std::vector<std::vector<std::optional<ProjectorFrame>>> frames_;  // built when chosen
  ProjectorOptions projector_options_;
  SolveStats stats_;
};

}  // namespace glint
