#pragma once
// The still document of one frame: every keyed channel replaced by its value there, no keys
// left. The one evaluation that the renderer, the solver, Studio and every exporter share.

#include "glint/geometry/highlight_document.hpp"

namespace glint {

HighlightDocument document_at_frame(const HighlightDocument& document, double frame);

// The keyed channels of one layer at a frame, written into `layer` (its keys are left alone).
void evaluate_layer(const HighlightLayer& keyed, double frame, HighlightLayer& layer);

}  // namespace glint
