#pragma once
// One gesture in the viewport, from the press that starts it to the release that ends it — or
// to Esc, which cancels it and puts back everything it changed. StudioViewport starts one per
// press (the tool and the part under the cursor choose which) and hands it the moves; each kind
// lives in a file of its own. An interaction that edits the document makes one undo step.

#include <QPointF>
#include <QString>

#include "viewport/viewport_overlay.hpp"

namespace glint::ui {

class Interaction {
 public:
  virtual ~Interaction() = default;
  virtual void move(const QPointF& p, Qt::KeyboardModifiers modifiers) = 0;
  // The gesture is done: what it changed stays.
  virtual void release() {}
  // Esc: back to the state at the press.
  virtual void cancel() = 0;
  // What the overlay shows while it runs (the handle held, the light disc lit).
  virtual void overlay(OverlayState& state) const { (void)state; }
  // For the status bar: what Esc undoes.
  virtual QString name() const = 0;
};

class StudioDocument;

// An interaction that edits the document: its edits merge into one undo step (release ends it),
// and Esc takes them all back (StudioDocument::cancel_interaction).
class DocumentEdit : public Interaction {
 public:
  ~DocumentEdit() override;
  void release() override;
  void cancel() override;

 protected:
  explicit DocumentEdit(StudioDocument& document);

 private:
  StudioDocument& document_;
  bool open_ = true;
};

}  // namespace glint::ui
