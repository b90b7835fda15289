#pragma once
// The still document of one frame: every keyed channel replaced by its value there, no keys
// left. The one evaluation that the renderer, the solver, Studio and every exporter share.

#include "glint/highlights/highlight_document.hpp"

namespace glint {

HighlightDocument document_at_frame(const HighlightDocument& document, double frame);

}  // namespace glint
