#include "glint/io/open_model.hpp"

#include <chrono>

#include "glint/io/document_check.hpp"
#include "glint/io/sha256.hpp"
#include "glint/io/sidecar.hpp"
#include "glint/mesh/elapsed.hpp"
#include "glint/mesh/error.hpp"

namespace glint {

bool is_sidecar_file(const std::filesystem::path& file) {
  const std::string name = file.filename().string();
  const std::string suffix = ".glint.json";
  return name.size() > suffix.size()
         && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::unique_ptr<LoadedModel> open_model(
    const std::filesystem::path& file, const std::optional<std::filesystem::path>& sidecar_override,
    const OpenProgress& progress, CurvatureAtOpen curvature) {
  auto report = [&](const char* stage, double fraction) {
    if (progress && !progress(stage, fraction)) throw Cancelled();
  };
  auto model = std::make_unique<LoadedModel>();
  std::optional<HighlightDocument> highlights;
  // Absolute from here on: a document opened by a relative path (Studio started in the model's
  // folder) is saved and names its files exactly as one opened by an absolute path.
  auto absolute = [](const std::filesystem::path& p) {
    std::error_code error;
    return p.empty() ? p : std::filesystem::absolute(p, error).lexically_normal();
  };
  std::filesystem::path model_file = absolute(file);
  std::filesystem::path sidecar = absolute(sidecar_override.value_or(std::filesystem::path()));
  if (is_sidecar_file(file) && !sidecar_override) {
    // A sidecar opens its model.
    report("Reading the highlight document", 0.0);
    highlights = load_sidecar(file);
    sidecar = model_file;
    if (highlights->model_file.empty())
      throw InputError(file.string(), "/model/file", "the document names no model");
    model_file =
        (sidecar.parent_path() / std::filesystem::path(highlights->model_file)).lexically_normal();
  }
  if (sidecar.empty()) sidecar = sidecar_path_for(model_file);

  report("Reading the mesh", 0.02);
  const auto start = std::chrono::steady_clock::now();
  LoadedMesh mesh = load_mesh(model_file);
  model->path = model_file;
  model->report = std::move(mesh.report);
  model->scene = std::move(mesh.scene);
  model->bounds = bounding_box(mesh.mesh);
  model->sha256 = sha256_of_file(model_file);
  report("Building the topology", 0.3);
  model->surface = std::make_unique<Surface>(std::move(mesh.mesh));  // topology and orientation
  for (std::string& line : describe(model->surface->orientation()))
    model->report.warnings.push_back(std::move(line));
  model->surface->vertex_normals();
  model->load_ms = ms_since(start);

  const auto curvature_start = std::chrono::steady_clock::now();
  report("Estimating the curvature", 0.4);
  model->curvature =
      curvature == CurvatureAtOpen::OnDemand
          ? &model->surface->curvature_on_demand(CurvatureOptions{})
          : &model->surface->curvature(CurvatureOptions{}, [&](double f) {
              return !progress || progress("Estimating the curvature", 0.4 + 0.5 * f);
            });
  model->curvature_ms = ms_since(curvature_start);
  report("Grouping the faces", 0.92);
  model->surface->clusters();
  model->surface->vertex_order();

  report("Reading the highlight document", 0.97);
  model->sidecar = sidecar;
  if (!highlights) {
    std::error_code ec;
    if (std::filesystem::exists(sidecar, ec)) {
      try {
        highlights = load_sidecar(sidecar);
      } catch (const InputError& e) {
        model->sidecar_problem = e.file() + ": " + e.detail();
      }
    } else if (sidecar_override) {
      model->sidecar_problem.clear();  // a new document will be saved there
    }
  }
  if (highlights && !highlights->model_sha256.empty() && highlights->model_sha256 != model->sha256)
    model->report.warnings.push_back(
        sidecar.filename().string()
        + ": saved for a different version of this model; regions may not match");
  if (highlights) resolve_part_regions(*highlights, model->scene);
  if (highlights)
    for (const DocumentWarning& w :
         check_document_fits_model(*highlights, model->surface->mesh().face_count(),
                                   model->surface->topology().component_count, model->scene))
      model->report.warnings.push_back(sidecar.filename().string() + ": " + w.pointer + ": "
                                       + w.reason);
  model->highlights = std::move(highlights);
  report("Ready", 1.0);
  return model;
}

}  // namespace glint
