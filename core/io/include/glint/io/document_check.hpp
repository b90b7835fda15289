#pragma once
// What a highlight document says about its model that the model contradicts: region faces or a
// part beyond the model's, an anchor on a face it does not have. The sidecar reader cannot see
// these (it reads the document alone); Studio and `glint check` report them once the model is
// loaded, with the fallback each gets (faces beyond the model are ignored, so is an anchor; a
// missing part leaves the layer without a lit point).

#include <string>
#include <vector>

#include "glint/highlights/highlight_document.hpp"

namespace glint {

struct DocumentWarning {
  std::string pointer;  // JSON pointer of the field, e.g. /layers/2/region/faces
  std::string reason;   // what is wrong and what Glint does instead
};

std::vector<DocumentWarning> check_document_fits_model(const HighlightDocument& document,
                                                       std::size_t face_count,
                                                       std::size_t component_count);

}  // namespace glint
