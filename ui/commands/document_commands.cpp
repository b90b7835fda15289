#include "commands/document_commands.hpp"

#include "document/studio_document.hpp"

namespace glint::ui {

HighlightEditCommand::HighlightEditCommand(StudioDocument& document, const QString& name,
                                           HighlightDocument before, int layer_before,
                                           HighlightDocument after, int layer_after,
                                           std::uint64_t interaction)
    : QUndoCommand(name),
      document_(document),
      before_(std::move(before)),
      after_(std::move(after)),
      layer_before_(layer_before),
      layer_after_(layer_after),
      interaction_(interaction) {}

void HighlightEditCommand::undo() {
  document_.restore(before_, layer_before_);
  if (cancel_) setObsolete(true);  // QUndoStack deletes it: nothing to redo
}
void HighlightEditCommand::redo() {
  document_.restore(after_, layer_after_);
}

bool HighlightEditCommand::mergeWith(const QUndoCommand* other) {
  const auto* next = static_cast<const HighlightEditCommand*>(other);
  if (interaction_ == 0 || next->interaction_ != interaction_) return false;
  after_ = next->after_;
  layer_after_ = next->layer_after_;
  return true;
}

TextureEditCommand::TextureEditCommand(StudioDocument& document, const QString& name,
                                       std::string id, Image before, Image after)
    : QUndoCommand(name),
      document_(document),
      id_(std::move(id)),
      before_(std::move(before)),
      after_(std::move(after)) {}

void TextureEditCommand::undo() {
  document_.textures().put(id_, before_, true);
  document_.notify_texture_changed(id_);
  applied_ = false;
}

void TextureEditCommand::redo() {
  if (applied_) return;  // the stroke itself applied it
  document_.textures().put(id_, after_, true);
  document_.notify_texture_changed(id_);
  applied_ = true;
}

}  // namespace glint::ui
