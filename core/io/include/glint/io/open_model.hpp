#pragma once
// Opening a character: reads and validates the mesh, builds its topology, orientation, normals
// and face clusters, estimates the curvature, and reads the highlight document (the sidecar)
// beside it or the one it was opened from. Studio runs it off the UI thread, the CLI on its own;
// both get the same model and the same warnings. Progress is reported and may cancel.

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "glint/highlights/highlight_document.hpp"
#include "glint/io/mesh_io.hpp"
#include "glint/io/mesh_report.hpp"
#include "glint/mesh/surface.hpp"

namespace glint {

struct LoadedModel {
  std::filesystem::path path;  // absolute, normalised
  std::unique_ptr<Surface> surface;
  // Owned by the surface: the rest pose's, valid until a view or a shot poses a character (then
  // ask surface->curvature() for the pose's). Opened with CurvatureAtOpen::OnDemand, it is for
  // one thread until complete (CurvatureField::complete()).
  const CurvatureField* curvature = nullptr;
  LoadReport report;    // parser warnings, orientation, document problems
  SceneContents scene;  // a scene file's parts, bones and clips
  BoundingBox bounds;   // of the vertices faces use
  std::string sha256;
  double load_ms = 0, curvature_ms = 0;
  std::optional<HighlightDocument> highlights;  // from the sidecar, when one was read
  std::filesystem::path sidecar;                // where the document is saved
  std::string sidecar_problem;                  // a sidecar existed but could not be used
};

// True for a highlight document's name (*.glint.json).
bool is_sidecar_file(const std::filesystem::path& file);

// `file` is a model (any format load_mesh reads) or a sidecar naming one; `sidecar` overrides
// where the highlight document is read from and saved to. `progress(stage, fraction)` returning
// false cancels. Throws InputError (a file that cannot be used) or Cancelled. Safe to run on any
// thread: it touches nothing shared.
// `curvature`: the whole field estimated while opening, or evaluated where it is read (a
// view's first frame reads a few hundred vertices; Studio opens a million triangles that way).
using OpenProgress = std::function<bool(const char* stage, double fraction)>;
enum class CurvatureAtOpen { Whole, OnDemand };
std::unique_ptr<LoadedModel> open_model(const std::filesystem::path& file,
                                        const std::optional<std::filesystem::path>& sidecar = {},
                                        const OpenProgress& progress = {},
                                        CurvatureAtOpen curvature = CurvatureAtOpen::Whole);

}  // namespace glint
