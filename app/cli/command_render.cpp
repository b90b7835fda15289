#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <ostream>

#include <vtkRenderer.h>

#include "glint/highlights/builtin_id.hpp"
#include "glint/highlights/maximal_intensity.hpp"
#include "glint/io/mesh_io.hpp"
#include "glint/mesh/elapsed.hpp"
#include "glint/mesh/error.hpp"
#include "glint/render/camera_setup.hpp"
#include "glint/render/highlight_textures.hpp"
#include "glint/render/offscreen_window.hpp"
#include "glint/render/toon_renderer.hpp"

#include "arguments.hpp"
#include "commands.hpp"
#include "json_output.hpp"
#include "view_options.hpp"

namespace glint::cli {

namespace {

// "translate=a,b;rotate=deg;scale=du,dv;split=g1,g2;square=s,n", any subset, any order.
AnjyoParams parse_anjyo(const std::string& spec) {
  AnjyoParams p;
  std::size_t start = 0;
  while (start <= spec.size()) {
    const std::size_t end = std::min(spec.find(';', start), spec.size());
    const std::string item = spec.substr(start, end - start);
    start = end + 1;
    if (item.empty()) continue;
    const auto eq = item.find('=');
    const std::string key = item.substr(0, eq);
    const Tokens values = {item.substr(eq == std::string::npos ? item.size() : eq + 1)};
    const Arguments one({"--v", values[0]}, {{}, {"--v"}, 0, 0}, "render");
    auto pair = [&](const char* what) {
      const auto v = one.numbers("--v", 2);
      if (!v) throw UsageError("--anjyo", std::string(what) + " needs two numbers");
      return *v;
    };
    try {
      if (key == "translate") {
        const auto v = pair("translate");
        p.translate_u = float(v[0]);
        p.translate_v = float(v[1]);
      } else if (key == "rotate") {
        const auto v = one.number("--v");
        p.rotation = float(*v * std::numbers::pi / 180.0);
      } else if (key == "scale") {
        const auto v = pair("scale");
        p.scale_u = float(v[0]);
        p.scale_v = float(v[1]);
      } else if (key == "split") {
        const auto v = pair("split");
        p.split_u = float(v[0]);
        p.split_v = float(v[1]);
      } else if (key == "square") {
        const auto v = pair("square");
        if (v[0] < 0 || v[0] > 1 || v[1] < 1 || v[1] != std::floor(v[1]))
          throw UsageError("--anjyo", "square=s,n needs 0 ≤ s ≤ 1 and a whole n ≥ 1");
        p.square_sigma = float(v[0]);
        p.square_n = int(v[1]);
      } else {
        throw UsageError(
            "--anjyo", "unknown operator '" + key + "' (translate, rotate, scale, split, square)");
      }
    } catch (const UsageError& e) {
      if (e.subject() == "--anjyo") throw;
      throw UsageError("--anjyo", key + ": " + e.what());
    }
  }
  return p;
}

struct TextureChoice {
  Image image;
  std::string name;
};

TextureChoice load_texture(const std::string& spec) {
  if (const std::optional<std::string> builtin = builtin_name(spec)) {
    const std::string& name = *builtin;
    if (!is_builtin_texture(name)) {
      std::string all;
      for (const std::string& n : builtin_texture_names())
        all += (all.empty() ? "" : ", ") + n;
      throw UsageError("--texture",
                       "unknown built-in texture '" + name + "' (built-in: " + all + ")");
    }
    return {make_builtin_texture(name), spec};
  }
  return {read_highlight_texture(spec), spec};
}

ToonRamp load_ramp(const std::string& spec) {
  const std::string name = builtin_name(spec).value_or(spec);
  try {
    return builtin_ramp(name);
  } catch (const std::invalid_argument& e) {
    throw UsageError("--ramp", e.what());
  }
}

}  // namespace

int run_render(const Tokens& tokens, std::ostream& out) {
  for (const std::string& t : tokens)
    if (t == "--sidecar" || t.rfind("--sidecar=", 0) == 0) return run_render_shot(tokens, out);
  const Arguments args(
      tokens,
      {{"--json", "--point-light"},
       {"--light",  "--view",     "--eye",   "--target", "--method",      "--texture",    "--anjyo",
        "--offset", "--rotate",   "--scale", "--ramp",   "--silhouettes", "--background", "--size",
        "--out",    "--mask-out", "--sigma", "--radius", "--color",       "--up"},
       1,
       1},
      "render");
  ViewOptions view = view_options_from(args);
  const std::string method = args.value("--method").value_or("projective");
  if (method != "toon" && method != "projective" && method != "anjyo" && method != "compare")
    throw UsageError("--method",
                     "expected toon, projective, anjyo or compare, got '" + method + "'");
  const auto out_file = args.value("--out");
  if (!out_file) throw UsageError("--out", "is required (the PNG to write)");
  const auto [width, height] = image_size_from(args);
  const std::string silhouettes = args.value("--silhouettes").value_or("on");
  if (silhouettes != "on" && silhouettes != "off")
    throw UsageError("--silhouettes", "expected on or off");
  ProjectorOffsets offsets;
  if (const auto o = args.numbers("--offset", 2)) {
    offsets.translate_u = float((*o)[0]);
    offsets.translate_v = float((*o)[1]);
  }
  if (const auto r = args.number("--rotate"))
    offsets.rotation = float(*r * std::numbers::pi / 180.0);
  if (const auto s = args.numbers("--scale", 2)) {
    if (!((*s)[0] > 0) || !((*s)[1] > 0)) throw UsageError("--scale", "factors must be positive");
    offsets.scale_u = float((*s)[0]);
    offsets.scale_v = float((*s)[1]);
  }
  const AnjyoParams anjyo =
      args.value("--anjyo") ? parse_anjyo(*args.value("--anjyo")) : AnjyoParams{};
  const ToonRamp ramp = load_ramp(args.value("--ramp").value_or("builtin:three-band"));
  const glm::vec3 background = args.colour("--background").value_or(glm::vec3(0.94f, 0.93f, 0.90f));
  const glm::vec3 highlight_colour = args.colour("--color").value_or(glm::vec3(1.f, 0.99f, 0.94f));

  // Inputs that may be bad come first, before any window opens.
  const TextureChoice texture = load_texture(args.value("--texture").value_or("builtin:star"));
  const Surface surface(load_mesh(args.positional()[0]).mesh);
  const CurvatureField& curvature = surface.curvature(view.curvature);
  const BoundingBox box = bounding_box(surface.mesh());
  resolve_projector_radius(view, box.diagonal());
  ProjectorBuilder projectors(surface, curvature);
  OffscreenWindow window(width, height, "glint render ...");

  const bool compare = method == "compare";
  ToonRenderer left, right;
  std::vector<ToonRenderer*> scenes = {&left};
  if (compare) scenes.push_back(&right);
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    ToonRenderer& scene = *scenes[i];
    scene.set_surface(surface, curvature);
    scene.set_light(view.illumination.light);
    scene.set_ramp(ramp);
    scene.set_background(background);
    SilhouetteStyle style;
    style.enabled = silhouettes == "on";
    style.width = float(std::max(1, height / 360)) * 1.5f;
    scene.set_silhouettes(style);
    // In the window, with its viewport, before framing: framing fits the viewport's aspect (a
    // portrait image would otherwise cut the model's sides).
    if (compare) scene.renderer()->SetViewport(0.5 * double(i), 0.0, 0.5 * double(i + 1), 1.0);
    window.add_renderer(scene.renderer());
    apply_camera(scene.renderer(), view.camera, box);
  }
  if (compare) right.renderer()->SetActiveCamera(left.camera());  // linked cameras

  // The viewer follows the framed camera, so the maxima match what is drawn.
  const Illumination illumination{view.illumination.light, left.viewer()};
  MaximaFinder finder;
  const auto start = std::chrono::steady_clock::now();
  const std::vector<IntensityMaximum>& maxima = finder.find(surface, illumination);
  const double probe_ms = ms_since(start);

  // The most prominent highlights get the layers: the broadest footprints first (a round
  // highlight on a head or a belly rather than a sliver along an arm), skipping maxima that fall
  // inside a footprint already chosen (one ridge often yields several).
  // Ranked by the estimated footprint (cheap); frames are built for the ones taken only.
  std::vector<std::pair<float, std::size_t>> ranked;
  for (std::size_t k = 0; k < maxima.size(); ++k) {
    const glm::vec2 size = projectors.estimated_size(maxima[k], view.projector);
    ranked.emplace_back(std::min(size.x, size.y), k);
  }
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<RenderLayer> projective;
  for (const auto& [estimate, k] : ranked) {
    if (projective.size() == std::size_t(kMaxRenderLayers)) break;
    const ProjectorFrame frame = projectors.build(maxima[k], view.projector);
    const bool overlaps =
        std::any_of(projective.begin(), projective.end(), [&](const RenderLayer& l) {
          return glm::length(l.projector.center - frame.center)
                 < 0.5f * std::max(frame.size.x, frame.size.y);
        });
    if (overlaps) continue;
    RenderLayer layer;
    layer.projector = fit_texture_aspect(apply_offsets(frame, offsets), texture.image.width,
                                         texture.image.height);
    layer.texture = &texture.image;
    layer.color = highlight_colour;
    projective.push_back(layer);
  }
  RenderLayer halfway;
  halfway.method = HighlightMethod::HalfwayVector;
  halfway.anjyo = anjyo;
  halfway.threshold = float(view.projector.sigma);
  halfway.color = highlight_colour;
  const std::vector<RenderLayer> anjyo_layers = {halfway};
  if (method == "projective" || compare) left.set_layers(projective);
  if (method == "anjyo") left.set_layers(anjyo_layers);
  if (compare) right.set_layers(anjyo_layers);

  window.render();  // the first frame compiles the shaders
  const auto frame_start = std::chrono::steady_clock::now();
  const Image image = window.render();
  const double frame_ms = ms_since(frame_start);
  write_png(image, *out_file);
  const std::size_t silhouette_edges = left.silhouette_edge_count();
  if (const auto mask_file = args.value("--mask-out")) {
    for (ToonRenderer* scene : scenes)
      scene->set_mask_mode(true);
    write_png(window.render(), *mask_file);
    for (ToonRenderer* scene : scenes)
      scene->set_mask_mode(false);
  }

  Json j;
  j["file"] = args.positional()[0];
  j["out"] = *out_file;
  if (const auto mask_file = args.value("--mask-out")) j["mask_out"] = *mask_file;
  j["size"] = {width, height};
  j["method"] = method;
  j["frame_ms"] = frame_ms;
  j["probe_ms"] = probe_ms;
  j["maxima"] = maxima.size();
  Json layers = Json::array();
  auto describe = [&](const std::vector<RenderLayer>& list, const char* side) {
    for (const RenderLayer& l : list) {
      Json d;
      if (compare) d["side"] = side;
      if (l.method == HighlightMethod::ProjectedTexture) {
        d["method"] = "projective";
        d["texture"] = texture.name;
        d["center"] = to_json(l.projector.center);
        d["size"] = to_json(l.projector.size);
      } else {
        d["method"] = "anjyo";
        d["threshold"] = l.threshold;
      }
      layers.push_back(d);
    }
  };
  if (method == "projective" || compare) describe(projective, "left");
  if (method == "anjyo") describe(anjyo_layers, "left");
  if (compare) describe(anjyo_layers, "right");
  j["layers"] = layers;
  j["silhouette_edges"] = silhouette_edges;
  print(out, j, args.flag("--json"));
  return 0;
}

}  // namespace glint::cli
