#include <ostream>

#include <glm/geometric.hpp>

#include "glint/highlights/maximal_intensity.hpp"
#include "glint/highlights/projector.hpp"
#include "glint/io/mesh_io.hpp"
#include "glint/io/mesh_report.hpp"

#include "arguments.hpp"
#include "commands.hpp"
#include "json_output.hpp"
#include "view_options.hpp"

namespace glint::cli {

namespace {

Json stats_json(const MaximaStats& s) {
  return Json{{"faces", s.faces},
              {"after_facing_test", s.after_facing_test},
              {"after_direction_test", s.after_direction_test},
              {"solved", s.solved},
              {"accepted", s.accepted},
              {"ms",
               {{"halfway", s.halfway_ms},
                {"cull", s.cull_ms},
                {"solve", s.solve_ms},
                {"total", s.total_ms}}}};
}

Json projector_json(const ProjectorFrame& p) {
  return Json{{"center", to_json(p.center)}, {"right", to_json(p.right)},
              {"up", to_json(p.up)},         {"look", to_json(p.look)},
              {"size", to_json(p.size)},     {"kappa", to_json(p.kappa)}};
}

}  // namespace

int run_probe(const Tokens& tokens, std::ostream& out) {
  const Arguments args(tokens,
                       {{"--json", "--point-light", "--exact", "--brute-force", "--signed"},
                        {"--light", "--view", "--eye", "--target", "--sigma", "--radius"},
                        1,
                        1},
                       "probe");
  ViewOptions view = view_options_from(args);
  view.curvature.signed_angles = args.flag("--signed");
  const Illumination& illumination = view.illumination;

  const CurvatureOptions& curvature = view.curvature;
  const auto& target = view.target;

  const Surface surface(load_mesh(args.positional()[0]).mesh);
  resolve_projector_radius(view, bounding_box(surface.mesh()).diagonal());
  const ProjectorOptions& projector = view.projector;
  const CurvatureField& field = surface.curvature(curvature);
  ProjectorBuilder projectors(surface, field);
  MaximaFinder finder;
  MaximaOptions options;
  options.cull = !args.flag("--brute-force");
  options.exact = args.flag("--exact");
  const std::vector<IntensityMaximum>& maxima = finder.find(surface, illumination, options);

  Json list = Json::array();
  for (const IntensityMaximum& m : maxima) {
    // With a camera target, points behind the camera cannot be seen.
    if (target
        && glm::dot(glm::vec3(m.position) - illumination.viewer.vector,
                    *target - illumination.viewer.vector)
               <= 0.f)
      continue;
    const ProjectorFrame frame = projectors.build(m, projector);
    list.push_back(Json{{"face", m.face},
                        {"bary", {m.alpha, m.beta}},
                        {"position", to_json(m.position)},
                        {"normal", to_json(m.normal)},
                        {"residual", m.residual},
                        {"projector", projector_json(frame)}});
  }
  Json j;
  j["stats"] = stats_json(finder.stats());
  j["projector_radius"] = projector.radius;
  j["maxima"] = std::move(list);
  print(out, j, args.flag("--json"));
  return 0;
}

}  // namespace glint::cli
