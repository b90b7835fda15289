#pragma once
// What a highlight document says about its model that the model contradicts: region faces or a
// part beyond the model's, an anchor on a face it does not have. The sidecar reader cannot see
// these (it reads the document alone); Studio and `glint check` report them once the model is
// loaded, with the fallback each gets (faces beyond the model are ignored, so is an anchor; a
// missing part leaves the layer without a lit point). And where a region names a part of a
// character, which faces it holds.

#include <string>
#include <vector>

#include "glint/character/scene_contents.hpp"
#include "glint/highlights/highlight_document.hpp"

namespace glint {

struct DocumentWarning {
  std::string pointer;  // JSON pointer of the field, e.g. /layers/2/region/faces
  std::string reason;   // what is wrong and what Glint does instead
};

// `scene`: the model's parts (empty for a mesh file), for regions that name one.
std::vector<DocumentWarning> check_document_fits_model(const HighlightDocument& document,
                                                       std::size_t face_count,
                                                       std::size_t component_count,
                                                       const SceneContents& scene);

// The region of the part named `name` (a material, mesh or node of `scene`), with its faces.
LayerRegion part_region(const SceneContents& scene, const std::string& name);

// Gives every region that names a part the faces of that part (part_region); a name no part has
// gets none (check_document_fits_model says so). Other regions are left alone.
void resolve_part_regions(HighlightDocument& document, const SceneContents& scene);

}  // namespace glint
