#pragma once
// Draws a StudioDocument: the Qt adapter between the document and one view's toon renderer.
// ShotScene (core/render) turns the document into renderer state exactly as the CLI renders it —
// a keyed document at the current frame, tracked from its first frame. Document edits set
// uniforms only; the per-frame work (the search, which reruns only when the light, the viewer,
// the regions or the frame change) happens in prepare_frame(), just before VTK renders.

#include <memory>
#include <optional>
#include <vector>

#include <QObject>
#include <QTimer>

#include "glint/render/shot_scene.hpp"
#include "glint/render/toon_renderer.hpp"

namespace glint::ui {

class StudioDocument;

// Which layers a view draws, and how.
struct ViewFilter {
  std::optional<int> only_layer;                   // one layer alone (the compare views)
  std::optional<HighlightMethod> method_override;  // draw it with this method
};

struct FrameStats {
  double search_ms = 0;
  bool searched = false;
  std::size_t faces = 0, solved = 0;
  double render_ms = 0;
  bool pending = false;  // a character's frame still being posed: the last one is on show
};

class SceneController : public QObject {
  Q_OBJECT

 public:
  SceneController(StudioDocument& document, QObject* parent = nullptr);
  ~SceneController() override;

  ToonRenderer& renderer() { return *renderer_; }
  void set_filter(const ViewFilter& filter);
  const ViewFilter& filter() const { return filter_; }
  void set_silhouettes(const SilhouetteStyle& style);

  // Solves the layers for the renderer's camera and hands the frames to the renderer.
  void prepare_frame();
  const FrameStats& stats() const { return stats_; }
  // A character's posing thread, while the document has clips.
  BackgroundShot* background() { return scene_ ? scene_->background() : nullptr; }
  // The solved layers of the last frame, one per document layer (the filter's document when a
  // filter is set: then only `only_layer` is meaningful).
  const std::vector<SolvedLayer>& solved() const { return solved_; }
  const SolvedLayer* solved_layer(int index) const;
  // How many layers the renderer could not draw (beyond kMaxRenderLayers).
  int layers_not_drawn() const { return not_drawn_; }
  // What the last complete frame handed the renderer, and the surface's pose_id() then: another
  // renderer given these layers on the surface in that pose draws the same highlights (the
  // compare view's coverage masks).
  const std::vector<RenderLayer>& layers_shown() const { return layers_shown_; }
  std::uint64_t pose_shown() const { return pose_shown_; }

 Q_SIGNALS:
  void needs_render();

 private:
  void model_replaced();
  void document_changed();
  void refresh_filtered();

  StudioDocument& document_;
  std::unique_ptr<ToonRenderer> renderer_;
  std::unique_ptr<ShotScene> scene_;  // document → renderer layers, as the CLI renders them
  QTimer ahead_;                      // tracks the rest of a keyed shot while the UI is idle
  ViewFilter filter_;
  HighlightDocument filtered_;  // what a filtered view draws: the document with one layer
  std::vector<SolvedLayer> solved_;
  std::vector<RenderLayer> layers_shown_;
  std::uint64_t pose_shown_ = 0;
  FrameStats stats_;
  int not_drawn_ = 0;
  std::string ramp_;
};

}  // namespace glint::ui
