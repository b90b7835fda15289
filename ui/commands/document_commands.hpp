#pragma once
// Undo commands of Studio. A highlight edit stores the document before and after (documents are
// small; even a painted region is a few hundred kilobytes); edits of one interaction merge. A
// texture edit stores the image before and after a stroke.

#include <string>

#include <QUndoCommand>

#include "glint/highlights/highlight_document.hpp"
#include "glint/render/image.hpp"

namespace glint::ui {

class StudioDocument;

class HighlightEditCommand : public QUndoCommand {
 public:
  static constexpr int kId = 1;
  HighlightEditCommand(StudioDocument& document, const QString& name, HighlightDocument before,
                       int layer_before, HighlightDocument after, int layer_after,
                       std::uint64_t interaction);
  void undo() override;
  void redo() override;
  int id() const override { return kId; }
  bool mergeWith(const QUndoCommand* other) override;
  std::uint64_t interaction() const { return interaction_; }
  // The next undo restores the document before and leaves the stack (a cancelled drag).
  void cancel_on_undo() { cancel_ = true; }

 private:
  StudioDocument& document_;
  HighlightDocument before_, after_;
  int layer_before_, layer_after_;
  std::uint64_t interaction_;
  bool cancel_ = false;
};

class TextureEditCommand : public QUndoCommand {
 public:
  // The edit is already applied when the command is pushed.
  TextureEditCommand(StudioDocument& document, const QString& name, std::string id, Image before,
                     Image after);
  void undo() override;
  void redo() override;

 private:
  StudioDocument& document_;
  std::string id_;
  Image before_, after_;
  bool applied_ = true;
};

}  // namespace glint::ui
