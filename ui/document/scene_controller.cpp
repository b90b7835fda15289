#include "document/scene_controller.hpp"

#include <chrono>
#include <stdexcept>

#include <vtkRenderer.h>

#include "glint/geometry/builtin_id.hpp"
#include "glint/render/camera_navigation.hpp"
#include "glint/render/document_layers.hpp"

#include "document/studio_document.hpp"

namespace glint::ui {

SceneController::SceneController(StudioDocument& document, QObject* parent)
    : QObject(parent), document_(document), renderer_(std::make_unique<ToonRenderer>()) {
  connect(&document_, &StudioDocument::model_replaced, this, &SceneController::model_replaced);
  connect(&document_, &StudioDocument::changed, this, &SceneController::document_changed);
  connect(&document_, &StudioDocument::texture_changed, this, [this] { Q_EMIT needs_render(); });
  if (document_.has_model()) model_replaced();
}

SceneController::~SceneController() = default;

void SceneController::model_replaced() {
  solver_.reset();
  shot_.reset();
  renderer_->set_surface(document_.surface(), document_.curvature());
  solver_ = std::make_unique<HighlightSolver>(document_.surface(), document_.curvature());
  shot_ = std::make_unique<ShotSolver>(document_.surface(), document_.curvature());
  ramp_.clear();
  document_changed();
}

void SceneController::set_filter(const ViewFilter& filter) {
  const bool mask_changed = filter.mask != filter_.mask;
  filter_ = filter;
  refresh_filtered();
  if (mask_changed) renderer_->set_mask_mode(filter.mask);
  if (solver_) solver_->reset();
  Q_EMIT needs_render();
}

void SceneController::set_silhouettes(const SilhouetteStyle& style) {
  renderer_->set_silhouettes(style);
  Q_EMIT needs_render();
}

void SceneController::document_changed() {
  refresh_filtered();
  if (!document_.has_model()) return;
  const HighlightDocument& d = document_.shown();
  renderer_->set_light(d.light);
  renderer_->set_base_color(d.base_color);
  if (d.ramp != ramp_) {
    ramp_ = d.ramp;
    try {
      renderer_->set_ramp(builtin_ramp(builtin_name(d.ramp).value_or(d.ramp)));
    } catch (const std::invalid_argument&) {
      renderer_->set_ramp(builtin_ramp("three-band"));
    }
  }
  Q_EMIT needs_render();
}

void SceneController::refresh_filtered() {
  if (!filter_.only_layer) {
    filtered_ = {};
    return;
  }
  filtered_ = document_.shown();
  const int index = *filter_.only_layer;
  if (index < 0 || index >= int(filtered_.layers.size())) {
    filtered_.layers.clear();
    return;
  }
  HighlightLayer one = std::move(filtered_.layers[std::size_t(index)]);
  one.visible = true;
  one.solo = false;
  if (filter_.method_override) one.method = *filter_.method_override;
  filtered_.layers.assign(1, std::move(one));
}

const SolvedLayer* SceneController::solved_layer(int index) const {
  if (filter_.only_layer) index = index == *filter_.only_layer ? 0 : -1;
  if (index < 0 || index >= int(solved_.size())) return nullptr;
  return &solved_[std::size_t(index)];
}

void SceneController::solve_tracked() {
  // The shot as the CLI renders it, tracked from its first frame, seen from this view's camera
  // unless the camera is keyed; the offsets shown (changes since the key included) on top.
  HighlightDocument shot = document_.highlights();
  if (shot.camera_keys.empty()) shot.camera = camera_state(renderer_->camera());
  const TrackedFrame& tracked = shot_->solve(shot, document_.frame());
  const HighlightDocument& shown = document_.shown();
  solved_.resize(tracked.layers.size());
  for (std::size_t i = 0; i < solved_.size(); ++i) {
    solved_[i] = tracked.layers[i].solved;
    if (solved_[i].found && i < shown.layers.size())
      solved_[i].frame = apply_offsets(solved_[i].automatic, shown.layers[i].offsets);
  }
  stats_.searched = shot_->frames_solved() != solved_before_;
  solved_before_ = shot_->frames_solved();
}

void SceneController::prepare_frame() {
  if (!solver_) return;
  // Built when the document or the filter changes, never per frame.
  const HighlightDocument& d = filter_.only_layer ? filtered_ : document_.shown();
  if (!filter_.only_layer && document_.highlights().animated()) {
    const auto start = std::chrono::steady_clock::now();
    solve_tracked();
    if (stats_.searched) {
      stats_.search_ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
              .count();
      stats_.faces = stats_.solved = 0;
    }
  } else {
    solved_ = solver_->solve(d, renderer_->viewer());
    const SolveStats& s = solver_->stats();
    stats_.searched = s.searched;
    if (s.searched) {
      stats_.search_ms = s.search_ms;
      stats_.faces = s.faces;
      stats_.solved = s.solved;
    }
  }
  TextureStore& textures = document_.textures();
  DocumentLayers drawn = document_layers(d, solved_, [&](const std::string& id) {
    return TextureRef{textures.find(id), textures.version(id)};
  });
  render_layers_ = std::move(drawn.layers);
  not_drawn_ = drawn.not_drawn;
  renderer_->set_layers(render_layers_);
}

}  // namespace glint::ui
