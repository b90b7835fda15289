// A layer's region as a named part of a character: saved by name, given its faces when the
// document meets its model, and searched there. Two unit spheres side by side, a head (material
// Skin) at x = −3 and a sword (material Steel) at x = +3, lit and seen from +z: each has its
// maximal-intensity point at its front pole, (∓3, 0, 1).

#include <fstream>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "glint/highlights/highlight_solver.hpp"
#include "glint/io/document_check.hpp"
#include "glint/io/open_model.hpp"
#include "glint/io/sidecar.hpp"

#include "gltf_writer.hpp"
#include "models.hpp"

namespace glint {
namespace {

namespace fs = std::filesystem;

fs::path two_spheres_folder() {
  const fs::path dir = test::scratch_folder("part-regions");
  std::ofstream(dir / "knight.gltf") << test::two_sphere_character(3.0, 3);
  return dir;
}

HighlightDocument one_layer_on(const std::string& part) {
  HighlightDocument d;
  d.model_file = "knight.gltf";
  d.light = Light::directional({0, 0, 1});
  HighlightLayer l;
  l.id = 1;
  l.region.kind = LayerRegion::Kind::Part;
  l.region.part = part;
  d.layers = {l};
  return d;
}

// Opens the document saved beside the model and solves it for a viewer on +z.
std::vector<SolvedLayer> open_and_solve(const fs::path& dir, const HighlightDocument& d,
                                        std::unique_ptr<LoadedModel>& model) {
  save_sidecar(d, dir / "knight.glint.json");
  model = open_model(dir / "knight.glint.json");
  HighlightSolver solver(*model->surface, *model->curvature);
  return solver.solve(*model->highlights, Viewer::orthographic({0, 0, 1}));
}

TEST(PartRegions, AMaterialsFacesAreWhereTheLayerSearches) {
  const fs::path dir = two_spheres_folder();
  for (const auto& [part, x] : {std::pair<std::string, double>{"Steel", 3.0},
                                {"Skin", -3.0},
                                {"Sword", 3.0},
                                {"HeadMesh", -3.0}}) {
    SCOPED_TRACE(part);
    std::unique_ptr<LoadedModel> model;
    const std::vector<SolvedLayer> solved = open_and_solve(dir, one_layer_on(part), model);
    const LayerRegion& region = model->highlights->layers[0].region;
    // Resolved on open: the faces of one sphere, every one of them in the named part.
    EXPECT_EQ(region.faces.size(), model->surface->mesh().face_count() / 2);
    for (const std::uint32_t f : region.faces) {
      const ScenePart& p = model->scene.parts[model->scene.face_part[f]];
      ASSERT_TRUE(p.material == part || p.mesh == part || p.node == part);
    }
    ASSERT_EQ(solved.size(), 1u);
    ASSERT_TRUE(solved[0].found);
    // The front pole of that sphere, to within the icosphere's facets (edge ≈ 0.3 at level 3).
    EXPECT_LT(glm::distance(solved[0].maximum.position, glm::dvec3(x, 0, 1)), 0.1);
    EXPECT_TRUE(model->report.warnings.empty()) << model->report.warnings.front();
  }
}

TEST(PartRegions, ANameNoPartHasIsAWarningThatNamesTheMaterials) {
  const fs::path dir = two_spheres_folder();
  std::unique_ptr<LoadedModel> model;
  const std::vector<SolvedLayer> solved = open_and_solve(dir, one_layer_on("Gold"), model);
  ASSERT_EQ(model->report.warnings.size(), 1u);
  const std::string& w = model->report.warnings[0];
  EXPECT_NE(w.find("/layers/0/region/name"), std::string::npos) << w;
  EXPECT_NE(w.find("no part of the model is named 'Gold' (materials: 'Skin', 'Steel')"),
            std::string::npos)
      << w;
  EXPECT_TRUE(model->highlights->layers[0].region.faces.empty());
  ASSERT_EQ(solved.size(), 1u);
  EXPECT_FALSE(solved[0].found);  // no faces to search: no lit point, as the warning says
}

TEST(PartRegions, AMeshFileHasNoNamedParts) {
  HighlightDocument d = one_layer_on("Steel");
  const auto warnings = check_document_fits_model(d, 100, 1, SceneContents{});
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].pointer, "/layers/0/region/name");
  EXPECT_NE(warnings[0].reason.find("a mesh file"), std::string::npos);
  resolve_part_regions(d, SceneContents{});
  EXPECT_TRUE(d.layers[0].region.faces.empty());
}

}  // namespace
}  // namespace glint
