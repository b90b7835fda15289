#pragma once
// Where each highlight layer sits in the current frame: the maximal-intensity points inside the
// layer's region, the one the layer follows (nearest its stored anchor; without one, the broadest
// footprint — estimated from the per-vertex curvature, ProjectorBuilder::estimated_size() —
// outside the automatic footprints of the layers chosen before it — anchored layers
// first, then document order — so that two layers do not stack their stars on one maximum; ties
// broken by residual, then face), its automatic projector frame, and the frame
// with the artist's offsets applied. An anchored layer searches only near its anchor
// (MaximaFinder::nearest finds the same maximum a full search would). The choice is a function
// of the document, the light and the viewer only: no state from earlier calls. A layer searches
// again only when the light, the viewer, its region or its anchor change: dragging a highlight
// changes offsets alone and costs no search. A layer
// pinned to the surface (AnchorMode::Surface) needs no search: it sits at its anchor (between two
// pin keys, at the surface point nearest the blend of their positions), with the automatic
// frame of that point, lit or not.

#include <optional>
#include <tuple>
#include <vector>

#include "glint/highlights/highlight_document.hpp"
#include "glint/highlights/maximal_intensity.hpp"
#include "glint/highlights/projector.hpp"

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
  const Surface& surface() const { return surface_; }
  // Drops the cached search (a result is the same with or without it).
  void reset();

  // The projector radius the document asks for, resolved against the model's size (a
  // character's at its rest pose, so that it keeps its size while the character moves).
  double projector_radius(const HighlightDocument& document) const;

 private:
  const Array<std::uint8_t>* mask_for(std::size_t layer, const LayerRegion& region);
  std::optional<glm::dvec3> position_of(const SurfacePoint& point) const;  // none: not on the mesh
  // A surface-anchored layer's point this frame, as a maximum would be reported there.
  std::optional<IntensityMaximum> pinned_point(const HighlightLayer& layer,
                                               const Illumination& lit) const;
  std::size_t choose(const std::vector<IntensityMaximum>& candidates,
                     const std::vector<glm::vec2>& sizes,
                     const std::vector<ProjectorFrame>& taken) const;

  // One layer's search and what it depended on. A layer with an anchor on the mesh searches
  // only near it (MaximaFinder::nearest: the one maximum it would choose from a full search).
  struct LayerSearch {
    bool valid = false;
    Illumination illumination;
    LayerRegion region;
    std::optional<glm::dvec3> near;  // the anchor's position, when searched near it
    double sigma = 0, radius = 0;
    std::vector<IntensityMaximum> maxima;
    std::vector<glm::vec2> sizes;                       // their footprints, estimated
    std::vector<std::optional<ProjectorFrame>> frames;  // built when chosen
    bool answers(const Illumination& i, const LayerRegion& r, const std::optional<glm::dvec3>& n,
                 double s, double rad) const {
      return valid && illumination == i && region == r && near == n && sigma == s && radius == rad;
    }
  };
  // Brings layer `layer`'s search up to date, from an earlier layer's when it asks the same.
  void search(std::size_t layer, const HighlightLayer& l, const Illumination& illumination,
              const std::optional<glm::dvec3>& near, double sigma, double radius);
  // The maximal-intensity search itself, into `out`.
  void find_maxima(std::size_t layer, const LayerRegion& region, const Illumination& illumination,
                   const std::optional<glm::dvec3>& near, double sigma, double radius,
                   LayerSearch& out);

  const Surface& surface_;
  const CurvatureField& curvature_;
  MaximaFinder finder_;
  ProjectorBuilder builder_;
  double diagonal_;
  std::vector<SolvedLayer> solved_;
  std::vector<std::optional<SurfacePoint>> anchors_;  // what the current choice was made for
  std::vector<LayerRegion> mask_regions_;
  std::vector<Array<std::uint8_t>> masks_;
  std::vector<LayerSearch> searches_;
  std::vector<bool> searched_layers_;  // which layers the current choice searched for
  struct Pinned {
    std::tuple<Index, double, double, double, double> key;  // face, α, β, σ, radius
    std::optional<ProjectorFrame> frame;
  };
  std::vector<Pinned> pinned_;
  SolveStats stats_;
};

}  // namespace glint
