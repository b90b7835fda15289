#include <ostream>

#include "glint/io/mesh_report.hpp"
#include "glint/mesh/surface.hpp"

#include "arguments.hpp"
#include "commands.hpp"
#include "json_output.hpp"

namespace glint::cli {

int run_info(const Tokens& tokens, std::ostream& out) {
  const Arguments args(tokens, {{"--json"}, {}, 1, 1}, "info");
  LoadedMesh loaded = load_mesh(args.positional()[0]);
  const LoadReport load = loaded.report;
  const Surface surface(std::move(loaded.mesh));
  const MeshReport r =
      describe_mesh(surface.mesh(), surface.topology(), load, surface.orientation());
  Json j;
  j["file"] = args.positional()[0];
  j["format"] = to_string(load.format);
  j["binary"] = load.binary;
  j["vertices"] = r.vertices;
  j["faces"] = r.faces;
  j["edges"] = r.edges;
  j["boundary_edges"] = r.boundary_edges;
  j["components"] = r.components;
  j["non_manifold_edges"] = r.non_manifold_edges;
  j["degenerate_faces_removed"] = r.degenerate_faces_removed;
  j["isolated_vertices"] = r.isolated_vertices;
  j["bbox"] = {{"min", to_json(r.bbox.min)}, {"max", to_json(r.bbox.max)}};
  j["mean_edge_length"] = r.mean_edge_length;
  j["warnings"] = r.warnings;
  if (!loaded.scene.empty()) {
    Json parts = Json::array();
    for (const ScenePart& part : loaded.scene.parts)
      parts.push_back({{"mesh", part.mesh},
                       {"material", part.material},
                       {"node", part.node},
                       {"faces", part.faces}});
    j["parts"] = parts;
    j["bones"] = loaded.scene.bones.size();
    j["morph_targets"] = loaded.scene.morph_targets;
    Json clips = Json::array();
    for (const AnimationClip& clip : loaded.scene.clips)
      clips.push_back({{"name", clip.name},
                       {"duration_s", clip.duration_seconds()},
                       {"ticks", clip.duration_ticks},
                       {"ticks_per_second", clip.ticks_per_second},
                       {"rate_from_file", clip.rate_from_file}});
    j["clips"] = clips;
  }
  print(out, j, args.flag("--json"));
  return 0;
}

}  // namespace glint::cli
