#pragma once
// The document an artist edits in Studio: the character (its surface and curvature, read-only
// once loaded), the highlight document saved in the sidecar, the textures its layers use, the
// current layer, the current frame, and the undo stack every edit goes through. Widgets never
// change the highlight document directly: they call edit(), which records an undoable command.
//
// Two documents: highlights() is the keyed document that is saved; shown() is the still document
// of the current frame that panels and views display, with the changes since the key (edits of
// keyed channels made without auto-key, kept on show until the frame changes or they are keyed).
// edit() works on shown() and writes the change back into the keys (document_keys.hpp).

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <QObject>
#include <QString>
#include <QUndoStack>

#include "glint/highlights/highlight_document.hpp"
#include "glint/io/open_model.hpp"
#include "glint/shot/document_keys.hpp"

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
  // A character's views pose the surface for the frame they draw (ShotScene); the curvature is
  // that of the pose it is in.
  Surface& posable_surface() { return *model_->surface; }
  // Evaluated where it is read (the UI thread's: a view completes it when it draws halfway-vector
  // layers).
  const CurvatureField& curvature() const {
    return model_->surface->curvature_on_demand(CurvatureOptions{});
  }
  // A character with clips to play.
  bool has_clips() const { return has_model() && !model_->scene.clips.empty(); }
  const HighlightDocument& highlights() const { return highlights_; }
  const HighlightDocument& shown() const { return shown_document_; }
  const std::filesystem::path& sidecar_path() const { return sidecar_; }
  TextureStore& textures() { return textures_; }
  QUndoStack* undo_stack() { return &undo_; }

  // Replaces everything (a newly opened model); the undo history starts empty.
  void adopt(std::unique_ptr<LoadedModel> model, HighlightDocument highlights);

  int current_layer() const { return current_layer_; }
  void set_current_layer(int index);
  const HighlightLayer* layer(int index) const;

  // The current frame (the timeline's; not an undo step, it drops the changes since the key).
  int frame() const { return highlights_.timeline.current; }
  void set_frame(int frame);
  bool auto_key() const { return auto_key_; }
  void set_auto_key(bool on);
  // Keyed channels changed on this frame and not keyed (shown in orange, keyed by insert_keys).
  const std::vector<ChannelId>& changed_since_key() const { return unkeyed_; }
  bool changed_since_key(const ChannelId& channel) const;
  // Drops the changes since the key (what Undo does first while there are any); false if none.
  bool drop_changes_since_key();
  // Keys the channels on the current frame with the values shown; one undo step.
  void insert_keys(const QString& name, const std::vector<ChannelId>& channels);
  // Keys the camera on the current frame as the view shows it; one undo step.
  void insert_camera_key(const CameraState& camera);
  // Removes the channels' keys on the current frame; one undo step. False when there were none.
  bool remove_keys_on_frame(const QString& name, const std::vector<ChannelId>& channels);
  // An edit of the keyed document itself (keys, the timeline); one undo step.
  void edit_keys(const QString& name, const std::function<void(HighlightDocument&)>& change);

  // One undoable edit of the highlight document, as shown on the current frame. Edits made between
  // begin_interaction() and end_interaction() (a drag, a slider move, a brush stroke) merge into
  // one undo step.
  void edit(const QString& name, const std::function<void(HighlightDocument&)>& change);
  void edit_layer(int index, const QString& name,
                  const std::function<void(HighlightLayer&)>& change);
  // Where each layer's highlight is now (the main view's solve), for anchoring: an edit anchors
  // every unanchored projected layer to the maximum it shows, in the same undo step, so that it
  // keeps showing it whatever the edit changes (the choice is document state, not history).
  void set_shown_maxima(std::function<std::optional<SurfacePoint>(int layer)> shown);
  std::optional<SurfacePoint> shown_maximum(int layer) const {
    return shown_ ? shown_(layer) : std::nullopt;
  }
  void begin_interaction();
  void end_interaction();
  // Takes back every edit since begin_interaction() (and the changes since the key it made), as
  // if the interaction never happened: Esc during a drag.
  void cancel_interaction();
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
  void frame_changed(int frame);
  void texture_changed(const QString& id);
  void modified_changed(bool modified);

 private:
  void emit_modified();
  void push(const QString& name, HighlightDocument after);
  void keep_pins(HighlightDocument& after) const;
  void refresh_shown();

  std::unique_ptr<LoadedModel> model_;
  HighlightDocument highlights_;
  HighlightDocument shown_document_;
  std::vector<ChannelId> unkeyed_;
  HighlightDocument unkeyed_values_;  // a still document holding the values of unkeyed_
  bool auto_key_ = false;
  bool keep_unkeyed_ = false;  // an edit's own push keeps the changes it reports
  std::filesystem::path sidecar_;
  TextureStore textures_;
  QUndoStack undo_;
  std::function<std::optional<SurfacePoint>(int layer)> shown_;
  int current_layer_ = -1;
  std::uint64_t interaction_ = 0;
  int interaction_index_ = 0;  // the undo index when the interaction began
  int interaction_frame_ = 0;  // and the frame
  std::vector<ChannelId> interaction_unkeyed_;
  HighlightDocument interaction_unkeyed_values_;
  std::uint64_t next_interaction_ = 1;
  bool last_modified_ = false;
};

}  // namespace glint::ui
