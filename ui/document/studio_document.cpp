#include "document/studio_document.hpp"

#include <algorithm>
#include <system_error>

#include "glint/io/file_set.hpp"
#include "glint/io/sidecar.hpp"
#include "glint/mesh/closest_point.hpp"
#include "glint/mesh/error.hpp"
#include "glint/shot/document_at_frame.hpp"

#include "commands/document_commands.hpp"

namespace glint::ui {

StudioDocument::StudioDocument(QObject* parent) : QObject(parent) {
  connect(&undo_, &QUndoStack::cleanChanged, this, [this] { emit_modified(); });
  connect(&undo_, &QUndoStack::indexChanged, this, [this] { emit_modified(); });
}

StudioDocument::~StudioDocument() = default;

void StudioDocument::emit_modified() {
  const bool now = modified();
  if (now != last_modified_) {
    last_modified_ = now;
    Q_EMIT modified_changed(now);
  }
}

void StudioDocument::adopt(std::unique_ptr<LoadedModel> model, HighlightDocument highlights) {
  undo_.clear();
  sidecar_ = model->sidecar;
  model_ = std::move(model);
  highlights_ = std::move(highlights);
  unkeyed_.clear();
  refresh_shown();
  textures_.clear();
  textures_.set_base_dir(sidecar_.parent_path());
  current_layer_ = highlights_.layers.empty() ? -1 : 0;
  interaction_ = 0;
  Q_EMIT model_replaced();
  Q_EMIT changed();
  Q_EMIT current_layer_changed(current_layer_);
  last_modified_ = !modified();
  emit_modified();
}

void StudioDocument::set_current_layer(int index) {
  if (index < -1 || index >= int(highlights_.layers.size())) index = -1;
  if (index == current_layer_) return;
  current_layer_ = index;
  Q_EMIT current_layer_changed(index);
}

const HighlightLayer* StudioDocument::layer(int index) const {
  if (index < 0 || index >= int(shown_document_.layers.size())) return nullptr;
  return &shown_document_.layers[std::size_t(index)];
}

void StudioDocument::refresh_shown() {
  shown_document_ = document_at_frame(highlights_, frame());
  // A pinned layer between two pin keys: its point as the solver places it (the surface point
  // nearest the blend), so that the fields, I and a drag start from what is shown.
  if (model_)
    for (HighlightLayer& l : shown_document_.layers) {
      if (!l.pin_segment || !l.anchor) continue;
      l.anchor =
          pinned_between(surface().mesh(), *l.anchor, l.pin_segment->to, l.pin_segment->progress);
      l.pin_segment.reset();
    }
  for (const ChannelId& c : unkeyed_)
    copy_value(unkeyed_values_, shown_document_, c);
}

void StudioDocument::set_frame(int frame) {
  const Timeline& t = highlights_.timeline;
  frame = std::clamp(frame, t.first, t.last);
  if (frame == t.current && unkeyed_.empty()) return;
  highlights_.timeline.current = frame;
  unkeyed_.clear();
  refresh_shown();
  Q_EMIT frame_changed(frame);
  Q_EMIT changed();
}

bool StudioDocument::drop_changes_since_key() {
  if (unkeyed_.empty()) return false;
  unkeyed_.clear();
  refresh_shown();
  Q_EMIT changed();
  return true;
}

void StudioDocument::set_auto_key(bool on) {
  auto_key_ = on;
}

bool StudioDocument::changed_since_key(const ChannelId& channel) const {
  return std::find(unkeyed_.begin(), unkeyed_.end(), channel) != unkeyed_.end();
}

void StudioDocument::keep_pins(HighlightDocument& after) const {
  // A layer pinned to the surface always has its point (the sidecar refuses one without): the
  // point it shows now, else it follows the light again.
  for (HighlightLayer& l : after.layers) {
    if (l.anchor_mode != AnchorMode::Surface || l.anchor || !l.keys.pin.empty()) continue;
    const HighlightLayer* shown = find_layer(shown_document_, l.id);
    if (shown && shown->anchor)
      l.anchor = shown->anchor;
    else
      l.anchor_mode = AnchorMode::Maximum;
  }
}

void StudioDocument::push(const QString& name, HighlightDocument after) {
  keep_pins(after);
  int layer_after = current_layer_;
  if (layer_after >= int(after.layers.size())) layer_after = int(after.layers.size()) - 1;
  undo_.push(new HighlightEditCommand(*this, name, highlights_, current_layer_, std::move(after),
                                      layer_after, interaction_));
}

void StudioDocument::insert_keys(const QString& name, const std::vector<ChannelId>& channels) {
  HighlightDocument after = highlights_;
  for (const ChannelId& c : channels)
    insert_key(after, c, frame(), shown_document_);
  std::erase_if(unkeyed_, [&](const ChannelId& c) {
    return std::find(channels.begin(), channels.end(), c) != channels.end();
  });
  if (after == highlights_) {
    refresh_shown();
    Q_EMIT changed();
    return;
  }
  keep_unkeyed_ = true;
  push(name, std::move(after));
  keep_unkeyed_ = false;
}

void StudioDocument::insert_camera_key(const CameraState& camera) {
  HighlightDocument after = highlights_;
  if (after.camera_keys.empty()) after.camera = camera;
  HighlightDocument values = shown_document_;
  values.camera = camera;
  insert_key(after, ChannelId::camera(), frame(), values);
  push(tr("Key Camera"), std::move(after));
}

bool StudioDocument::remove_keys_on_frame(const QString& name,
                                          const std::vector<ChannelId>& channels) {
  HighlightDocument after = highlights_;
  bool any = false;
  for (const ChannelId& c : channels)
    any = remove_key(after, {c, frame()}) || any;
  if (any) push(name, std::move(after));
  return any;
}

void StudioDocument::edit_keys(const QString& name,
                               const std::function<void(HighlightDocument&)>& change) {
  HighlightDocument after = highlights_;
  change(after);
  const Timeline& t = after.timeline;
  after.timeline.current = std::clamp(t.current, t.first, std::max(t.first, t.last));
  if (after == highlights_) return;
  push(name, std::move(after));
}

void StudioDocument::edit(const QString& name,
                          const std::function<void(HighlightDocument&)>& change) {
  HighlightDocument after = shown_document_;
  change(after);
  if (after == shown_document_) return;
  // Anchors follow the maximum shown on a still document; on a keyed one, where the shot is
  // tracked from its first frame, only an edit there anchors (elsewhere it would move the whole
  // shot's choice to what one frame happens to show).
  const bool anchors =
      !highlights_.animated() || highlights_.timeline.current == highlights_.timeline.first;
  if (anchors && shown_ && after.layers.size() == shown_document_.layers.size()) {
    for (std::size_t i = 0; i < after.layers.size(); ++i) {
      HighlightLayer& l = after.layers[i];
      const HighlightLayer& before = shown_document_.layers[i];
      // A region or anchor the edit sets itself is the artist's choice; layers added, removed or
      // reordered are matched by position only, so they are left alone.
      if (l.anchor || before.anchor || l.method != HighlightMethod::ProjectedTexture
          || !(l.region == before.region))
        continue;
      l.anchor = shown_(int(i));
    }
  }
  FrameEdit written = apply_frame_edit(highlights_, shown_document_, after, frame(), auto_key_);
  for (const ChannelId& c : written.unkeyed)
    if (!changed_since_key(c)) unkeyed_.push_back(c);
  unkeyed_values_ = std::move(after);
  if (written.document == highlights_) {
    // Only changes since the key: shown, not yet part of the document.
    refresh_shown();
    Q_EMIT changed();
    return;
  }
  keep_unkeyed_ = true;
  push(name, std::move(written.document));
  keep_unkeyed_ = false;
}

void StudioDocument::edit_layer(int index, const QString& name,
                                const std::function<void(HighlightLayer&)>& change) {
  if (!layer(index)) return;
  edit(name, [&](HighlightDocument& d) { change(d.layers[std::size_t(index)]); });
}

void StudioDocument::set_shown_maxima(std::function<std::optional<SurfacePoint>(int)> shown) {
  shown_ = std::move(shown);
}

void StudioDocument::begin_interaction() {
  interaction_ = next_interaction_++;
  interaction_index_ = undo_.index();
  interaction_frame_ = frame();
  interaction_unkeyed_ = unkeyed_;
  interaction_unkeyed_values_ = unkeyed_values_;
}

void StudioDocument::cancel_interaction() {
  const std::uint64_t serial = interaction_;
  interaction_ = 0;
  if (serial == 0) return;
  // The interaction's edits merged into one command, the last one pushed.
  if (undo_.index() > interaction_index_) {
    const auto* last = dynamic_cast<const HighlightEditCommand*>(undo_.command(undo_.index() - 1));
    if (last && last->interaction() == serial) {
      // The stack hands out its commands as const; this one is ours to retire.
      const_cast<HighlightEditCommand*>(last)->cancel_on_undo();
      keep_unkeyed_ = true;
      undo_.undo();
      keep_unkeyed_ = false;
    }
  }
  // The changes since the key of the frame the interaction began on; on another frame (the
  // timeline moved during the drag) there are none to bring back.
  if (frame() == interaction_frame_) {
    unkeyed_ = std::move(interaction_unkeyed_);
    unkeyed_values_ = std::move(interaction_unkeyed_values_);
  } else {
    unkeyed_.clear();
  }
  refresh_shown();
  Q_EMIT changed();
}
void StudioDocument::end_interaction() {
  interaction_ = 0;
}

void StudioDocument::restore(const HighlightDocument& highlights, int current_layer) {
  // The frame is where the artist is, not part of an edit.
  const int frame = highlights_.timeline.current;
  highlights_ = highlights;
  const Timeline& t = highlights_.timeline;
  highlights_.timeline.current = std::clamp(frame, t.first, t.last);
  if (!keep_unkeyed_) unkeyed_.clear();
  refresh_shown();
  if (highlights_.timeline.current != frame) Q_EMIT frame_changed(highlights_.timeline.current);
  Q_EMIT changed();
  if (current_layer >= int(highlights_.layers.size()))
    current_layer = int(highlights_.layers.size()) - 1;
  if (current_layer != current_layer_) {
    current_layer_ = current_layer;
    Q_EMIT current_layer_changed(current_layer_);
  }
}

void StudioDocument::notify_texture_changed(const std::string& id) {
  Q_EMIT texture_changed(QString::fromStdString(id));
  emit_modified();
}

void StudioDocument::record_texture_edit(const std::string& id, Image before, const QString& name) {
  const Image* now = textures_.find(id);
  if (!now) return;
  undo_.push(new TextureEditCommand(*this, name, id, std::move(before), *now));
  emit_modified();
}

std::string StudioDocument::model_stem() const {
  return model_ ? model_->path.stem().string() : std::string("untitled");
}

std::string StudioDocument::make_layer_texture_editable(int index) {
  const HighlightLayer* l = layer(index);
  if (!l) return {};
  if (!TextureStore::is_builtin(l->texture) && textures_.editable(l->texture)) return l->texture;
  const Image* source = textures_.find(l->texture);
  Image copy = source ? *source : make_image(256, 256, 255, 255, 255, 0);
  std::string name =
      TextureStore::is_builtin(l->texture) ? l->texture.substr(8) : std::string("texture");
  const std::string id = textures_.new_painted_id(model_stem(), name);
  textures_.put(id, std::move(copy), true);
  edit_layer(index, tr("Make Texture Paintable"),
             [&](HighlightLayer& layer) { layer.texture = id; });
  return id;
}

std::vector<std::string> StudioDocument::save(const std::filesystem::path& given,
                                              const CameraState& camera) {
  if (!model_) return {};
  HighlightDocument out = highlights_;
  std::error_code ec;
  const std::filesystem::path sidecar = std::filesystem::absolute(given, ec).lexically_normal();
  const std::filesystem::path new_base = sidecar.parent_path();
  // The sidecar names the model relative to its own folder, never above it (a sidecar must not
  // lead a reader outside its folder): refused before anything is written.
  const std::filesystem::path model_file =
      std::filesystem::weakly_canonical(std::filesystem::absolute(model_->path, ec), ec)
          .lexically_relative(
              std::filesystem::weakly_canonical(std::filesystem::absolute(new_base, ec), ec));
  if (model_file.empty() || *model_file.begin() == "..")
    throw InputError(sidecar.string(), "",
                     "a document is saved in its model's folder or a folder above it, so that it "
                     "names the model by a relative path; "
                         + model_->path.string() + " is not below " + new_base.string());
  if (!std::filesystem::is_regular_file(model_->path, ec))
    throw InputError(model_->path.string(), "",
                     "the model file has vanished since it was opened; a document names its "
                     "model, so put the model back (or a copy of it) before saving");
  // A texture file outside the document's folder (imported from elsewhere) is copied into
  // `<stem>.textures/`: the sidecar names only files below its folder, and painting never writes
  // back to someone else's file.
  auto outside = [](const std::filesystem::path& relative) {
    return relative.empty() || relative.is_absolute() || *relative.begin() == "..";
  };
  const bool moved = std::filesystem::absolute(new_base, ec)
                     != std::filesystem::absolute(textures_.base_dir(), ec);
  // Saved elsewhere: textures on disk are named again relative to the new folder; unsaved ones
  // keep their relative names and are written there. The new store replaces the old one only once
  // the whole set is on disk.
  TextureStore relocated;
  TextureStore& store = moved ? relocated : textures_;
  if (moved) relocated.set_base_dir(new_base);
  for (std::size_t i = 0; i < out.layers.size(); ++i) {
    HighlightLayer& l = out.layers[i];
    const std::string& old_id = highlights_.layers[i].texture;
    if (TextureStore::is_builtin(old_id)) continue;
    bool unsaved = textures_.unsaved(old_id);
    std::filesystem::path relative = std::filesystem::path(old_id).lexically_normal();
    if (moved && !unsaved) {
      relative = std::filesystem::absolute(textures_.file_for(old_id), ec)
                     .lexically_relative(std::filesystem::absolute(new_base, ec));
      l.texture = relative.generic_string();
    }
    const Image* image = textures_.find(old_id);
    if (outside(relative) && !image)
      throw InputError(textures_.file_for(old_id).string(), "",
                       "lies outside the document's folder and cannot be read, so it cannot be "
                       "copied beside the document: "
                           + textures_.error(old_id));
    if (!unsaved && outside(relative)) {
      l.texture = store.new_painted_id(model_stem(), std::filesystem::path(old_id).stem().string());
      unsaved = true;
    }
    if (moved && image) relocated.put(l.texture, *image, unsaved);
    if (!moved && unsaved && l.texture != old_id) textures_.put(l.texture, *image, true);
  }
  out.model_file = model_file.generic_string();
  out.model_sha256 = model_->sha256;
  out.camera = camera;

  // Every file the sidecar names is written (or found on disk), with the sidecar, as one set.
  std::vector<std::string> named;
  for (const HighlightLayer& l : out.layers)
    named.push_back(l.texture);
  std::vector<std::string> missing;
  std::vector<FileInSet> files = store.files_to_save(named, missing);
  const std::string text = sidecar_to_json(out);
  files.push_back({sidecar, [&text](std::ostream& stream) { stream << text; }});
  // A sidecar that could not be read when the model was opened is kept, not overwritten.
  if (!model_->sidecar_problem.empty() && std::filesystem::exists(sidecar, ec)) {
    std::filesystem::path backup = sidecar;
    backup += ".unreadable";
    std::filesystem::copy_file(sidecar, backup, std::filesystem::copy_options::overwrite_existing,
                               ec);
    if (ec)
      throw InputError(backup.string(), "",
                       "cannot keep the unreadable document before saving: " + ec.message());
  }
  write_file_set(files);
  model_->sidecar_problem.clear();
  store.mark_saved();
  if (moved) textures_ = std::move(relocated);
  sidecar_ = sidecar;
  const bool layers_renamed = out.layers != highlights_.layers;
  highlights_ = std::move(out);
  refresh_shown();
  // Earlier steps name textures relative to the old folder: they cannot be undone into this one.
  if (layers_renamed) {
    undo_.clear();
    Q_EMIT changed();
  }
  undo_.setClean();
  emit_modified();
  return missing;
}

}  // namespace glint::ui
