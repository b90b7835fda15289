#include "document/studio_document.hpp"
#include "viewport/tools/interaction.hpp"

namespace glint::ui {

DocumentEdit::DocumentEdit(StudioDocument& document) : document_(document) {
  document_.begin_interaction();
}

DocumentEdit::~DocumentEdit() {
  if (open_) document_.end_interaction();
}

void DocumentEdit::release() {
  open_ = false;
  document_.end_interaction();
}

void DocumentEdit::cancel() {
  open_ = false;
  document_.cancel_interaction();
}

}  // namespace glint::ui
