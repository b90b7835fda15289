#include "document/scene_controller.hpp"

#include <stdexcept>

#include <vtkRenderer.h>

#include "glint/highlights/builtin_id.hpp"
#include "glint/mesh/parallel.hpp"
#include "glint/render/camera_navigation.hpp"
#include "glint/render/document_layers.hpp"

#include "document/studio_document.hpp"

namespace glint::ui {

SceneController::SceneController(StudioDocument& document, QObject* parent)
    : QObject(parent), document_(document), renderer_(std::make_unique<ToonRenderer>()) {
  connect(&document_, &StudioDocument::model_replaced, this, &SceneController::model_replaced);
  // Slices of 8 ms between events: the window stays responsive while the shot is tracked ahead.
  ahead_.setSingleShot(true);
  connect(&ahead_, &QTimer::timeout, this, [this] {
    if (scene_ && scene_->track_ahead(8.0)) ahead_.start(0);
  });
  connect(&document_, &StudioDocument::changed, this, &SceneController::document_changed);
  connect(&document_, &StudioDocument::texture_changed, this, [this] { Q_EMIT needs_render(); });
  if (document_.has_model()) model_replaced();
}

SceneController::~SceneController() = default;

void SceneController::model_replaced() {
  ahead_.stop();
  scene_.reset();
  renderer_->set_surface(document_.surface(), document_.curvature());
  // A character's frames are solved and drawn on their poses; the views share its surface.
  scene_ = document_.has_clips()
               ? std::make_unique<ShotScene>(document_.posable_surface(), document_.model().scene)
               : std::make_unique<ShotScene>(document_.surface(), document_.curvature());
  // Poses are computed on a thread: scrubbing and playing never wait for one.
  if (document_.has_clips())
    scene_->track_in_background([this] {
      // A frame ready before the view drew it was taken then: only a view left waiting redraws.
      QMetaObject::invokeMethod(
          this,
          [this] {
            if (stats_.pending) Q_EMIT needs_render();
          },
          Qt::QueuedConnection);
    });
  ramp_.clear();
  document_changed();
}

void SceneController::set_filter(const ViewFilter& filter) {
  filter_ = filter;
  refresh_filtered();
  if (scene_) scene_->reset();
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

void SceneController::prepare_frame() {
  if (!scene_) return;
  // A filtered view (the compare panes) draws one layer of the frame as a still document.
  const HighlightDocument& shown = filter_.only_layer ? filtered_ : document_.shown();
  const HighlightDocument& keyed = filter_.only_layer ? filtered_ : document_.highlights();
  TextureStore& textures = document_.textures();
  // The silhouettes of a large model that keeps its pose (no clips) are found on one core while
  // the search takes the other; the render waits for them. A small one's take less than
  // starting the worker (the bear's: 0.3 ms, against waits of a millisecond on a busy machine).
  constexpr std::size_t kSilhouettesBesideFrom = 65536;  // faces
  ThreadLoan* worker =
      !document_.has_clips() && document_.surface().mesh().face_count() >= kSilhouettesBesideFrom
          ? renderer_->prefetch_silhouettes()
          : nullptr;
  // The search on this core, its loops shared with the worker once that is done.
  const ShotScene::Frame& f = [&]() -> const ShotScene::Frame& {
    const ThreadLoan::Use search_beside(worker);
    return scene_->prepare(
        keyed, shown, document_.frame(), camera_state(renderer_->camera()), renderer_->viewer(),
        [&](const std::string& id) {
          return TextureRef{textures.find(id), textures.version(id)};
        },
        !filter_.only_layer && !document_.changed_since_key().empty());
  }();
  stats_.pending = f.pending;
  if (f.pending) return;  // the last complete frame stays on show until this one is ready
  solved_ = f.solved;
  stats_.searched = f.searched;
  stats_.search_ms = f.search_ms;
  stats_.faces = f.faces;
  stats_.solved = f.solved_faces;
  not_drawn_ = f.layers.not_drawn;
  renderer_->update_pose();  // nothing unless the frame's pose is new
  renderer_->set_layers(f.layers.layers);
  layers_shown_ = f.layers.layers;
  pose_shown_ = document_.surface().pose_id();
  if (!filter_.only_layer && keyed.animated() && !ahead_.isActive()) ahead_.start(0);
}

}  // namespace glint::ui
