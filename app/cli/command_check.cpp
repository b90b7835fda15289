// glint check FILE... [--json]: validates meshes and sidecars (with the model and the textures a
// sidecar names) without rendering, every file in turn, so that a pipeline learns every problem
// in one run. Exit status 0 when every file is usable (warnings allowed), 1 when any is not.
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>

#include "glint/highlights/builtin_id.hpp"
#include "glint/io/document_check.hpp"
#include "glint/io/mesh_report.hpp"
#include "glint/io/sha256.hpp"
#include "glint/io/sidecar.hpp"
#include "glint/mesh/error.hpp"
#include "glint/mesh/surface.hpp"
#ifdef GLINT_WITH_RENDER
#include "glint/render/highlight_textures.hpp"
#include "glint/render/image.hpp"
#endif

#include "arguments.hpp"
#include "commands.hpp"
#include "json_output.hpp"

namespace glint::cli {

namespace {

std::string message(const InputError& e) {
  return e.file() + ": " + e.detail();
}

bool is_sidecar_name(const std::filesystem::path& file) {
  return file.extension() == ".json";
}

// Loads a mesh and its surface; fills the counts and warnings of `entry`.
void check_mesh(const std::filesystem::path& file, Json& entry) {
  LoadedMesh loaded = load_mesh(file);
  const LoadReport load = loaded.report;
  const Surface surface(std::move(loaded.mesh));
  const MeshReport r =
      describe_mesh(surface.mesh(), surface.topology(), load, surface.orientation());
  entry["vertices"] = r.vertices;
  entry["faces"] = r.faces;
  entry["components"] = r.components;
  for (const std::string& w : r.warnings)
    entry["warnings"].push_back(file.string() + ": " + w);
}

void check_texture(const std::filesystem::path& folder, const HighlightLayer& layer,
                   const std::string& pointer, Json& entry) {
  const std::string& id = layer.texture;
  if (const std::optional<std::string> name = builtin_name(id)) {
#ifdef GLINT_WITH_RENDER
    if (!is_builtin_texture(*name))
      entry["errors"].push_back(pointer + ": no built-in texture '" + *name + "'");
#endif
    return;
  }
  const std::filesystem::path file = folder / id;
#ifdef GLINT_WITH_RENDER
  try {
    read_highlight_texture(file);
  } catch (const InputError& e) {
    entry["errors"].push_back(pointer + ": " + message(e));
  }
#else
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    entry["errors"].push_back(pointer + ": " + file.string() + ": no such file");
#endif
}

void check_sidecar(const std::filesystem::path& file, Json& entry) {
  const HighlightDocument document = load_sidecar(file);
  entry["layers"] = document.layers.size();
  const std::filesystem::path folder = file.parent_path();
  for (std::size_t i = 0; i < document.layers.size(); ++i)
    if (document.layers[i].method == HighlightMethod::ProjectedTexture)
      check_texture(folder, document.layers[i], "/layers/" + std::to_string(i) + "/texture", entry);
  if (document.model_file.empty()) {
    entry["errors"].push_back("/model/file: the document names no model");
    return;
  }
  const std::filesystem::path model = (folder / document.model_file).lexically_normal();
  entry["model"] = model.string();
  try {
    LoadedMesh loaded = load_mesh(model);
    const Surface surface(std::move(loaded.mesh));
    if (!document.model_sha256.empty() && document.model_sha256 != sha256_of_file(model))
      entry["warnings"].push_back(
          "/model/sha256: saved for a different version of the model; regions may not match");
    for (const DocumentWarning& w :
         check_document_fits_model(document, surface.mesh().face_count(),
                                   surface.topology().component_count, loaded.scene))
      entry["warnings"].push_back(w.pointer + ": " + w.reason);
  } catch (const InputError& e) {
    entry["errors"].push_back("/model/file: " + message(e));
  }
}

}  // namespace

int run_check(const Tokens& tokens, std::ostream& out) {
  const Arguments args(tokens, {{"--json"}, {}, 1, std::size_t(-1)}, "check");
  Json files = Json::array();
  bool all_ok = true;
  for (const std::string& name : args.positional()) {
    const std::filesystem::path file = name;
    Json entry;
    entry["file"] = name;
    entry["kind"] = is_sidecar_name(file) ? "sidecar" : "mesh";
    entry["errors"] = Json::array();
    entry["warnings"] = Json::array();
    try {
      if (is_sidecar_name(file))
        check_sidecar(file, entry);
      else
        check_mesh(file, entry);
    } catch (const InputError& e) {
      entry["errors"].push_back(message(e));
    }
    entry["ok"] = entry["errors"].empty();
    all_ok = all_ok && entry["ok"].get<bool>();
    files.push_back(std::move(entry));
  }
  if (args.flag("--json")) {
    Json result;
    result["ok"] = all_ok;
    result["files"] = std::move(files);
    print(out, result, true);
  } else {
    for (const Json& f : files) {
      out << f["file"].get<std::string>() << ": " << (f["ok"].get<bool>() ? "ok" : "NOT USABLE")
          << " (" << f["kind"].get<std::string>();
      if (f.contains("faces")) out << ", " << f["faces"].get<std::size_t>() << " faces";
      if (f.contains("layers")) out << ", " << f["layers"].get<std::size_t>() << " layers";
      out << ")\n";
      for (const Json& e : f["errors"])
        out << "  error: " << e.get<std::string>() << '\n';
      for (const Json& w : f["warnings"])
        out << "  warning: " << w.get<std::string>() << '\n';
    }
  }
  return all_ok ? 0 : 1;
}

}  // namespace glint::cli
