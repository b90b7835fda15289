#pragma once
// The document an artist edits in Studio: the character (its surface and curvature, read-only
// once loaded), the highlight document saved in the sidecar, the textures its layers use, the
// current layer, and the undo stack every edit goes through. Widgets never change the highlight
// document directly: they call edit(), which records an undoable command.

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <QObject>
#include <QString>
#include <QUndoStack>

#include "glint/geometry/highlight_document.hpp"
#include "glint/geometry/open_model.hpp"

#include "document/texture_store.hpp"

namespace glint::ui {

class StudioDocument : public QObject {
  Q_OBJECT

 public:
  explicit StudioDocument(QObject* parent = nullptr);
  ~StudioDocument() override;

  bool has_model() const { return model_ != nullptr; }
  const LoadedModel& model() const { return *model_; }
  const Surface& surface() const { return *model_->surface; }
  const CurvatureField& curvature() const { return *model_->curvature; }
  const HighlightDocument& highlights() const { return highlights_; }
  const std::filesystem::path& sidecar_path() const { return sidecar_; }
  TextureStore& textures() { return textures_; }
  QUndoStack* undo_stack() { return &undo_; }

  // Replaces everything (a newly opened model); the undo history starts empty.
  void adopt(std::unique_ptr<LoadedModel> model, HighlightDocument highlights);

  int current_layer() const { return current_layer_; }
  void set_current_layer(int index);
  const HighlightLayer* layer(int index) const;

  // One undoable edit of the highlight document. Edits made between begin_interaction() and
  // end_interaction() (a drag, a slider move, a brush stroke) merge into one undo step.
  void edit(const QString& name, const std::function<void(HighlightDocument&)>& change);
  void edit_layer(int index, const QString& name,
                  const std::function<void(HighlightLayer&)>& change);
  // Where each layer's highlight is now (the main view's solve), for anchoring: an edit anchors
  // every unanchored projected layer to the maximum it shows, in the same undo step, so that it
  // keeps showing it whatever the edit changes (the choice is document state, not history).
  void set_shown_maxima(std::function<std::optional<SurfacePoint>(int layer)> shown);
  void begin_interaction();
  void end_interaction();
  bool interacting() const { return interaction_ != 0; }

  // The texture of a layer, replaced in place by painting: records the before and after images.
  void record_texture_edit(const std::string& id, Image before, const QString& name);
  // Copies a built-in (or any) texture into a new painted texture and assigns it to the layer;
  // returns the new id. Undoable.
  std::string make_layer_texture_editable(int layer);
  std::string model_stem() const;

  // Saves the sidecar and every texture it names as one set that appears whole or not at all
  // (file_set.hpp); throws InputError naming the file, and then nothing changed on disk or here.
  // Returns the textures the sidecar names that are missing on disk and could not be written
  // (they were already missing when the document was opened).
  std::vector<std::string> save(const std::filesystem::path& sidecar, const CameraState& camera);
  bool modified() const { return !undo_.isClean() || textures_.any_unsaved(); }

  // Used by the undo commands.
  void restore(const HighlightDocument& highlights, int current_layer);
  void notify_texture_changed(const std::string& id);
  std::uint64_t interaction_serial() const { return interaction_; }

 Q_SIGNALS:
  void model_replaced();
  void changed();  // the highlight document changed (any edit, undo or redo)
  void current_layer_changed(int index);
  void texture_changed(const QString& id);
  void modified_changed(bool modified);

 private:
  void emit_modified();

  std::unique_ptr<LoadedModel> model_;
  HighlightDocument highlights_;
  std::filesystem::path sidecar_;
  TextureStore textures_;
  QUndoStack undo_;
  std::function<std::optional<SurfacePoint>(int layer)> shown_;
  int current_layer_ = -1;
  std::uint64_t interaction_ = 0;
  std::uint64_t next_interaction_ = 1;
  bool last_modified_ = false;
};

}  // namespace glint::ui
