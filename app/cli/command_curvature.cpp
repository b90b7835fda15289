#include <algorithm>
#include <charconv>
#include <chrono>
#include <ostream>

#include "glint/io/atomic_file.hpp"
#include "glint/io/mesh_io.hpp"
#include "glint/mesh/surface.hpp"

#include "arguments.hpp"
#include "commands.hpp"
#include "json_output.hpp"

namespace glint::cli {

namespace {

Json summary(std::vector<float> values) {
  if (values.empty()) return Json{{"min", 0}, {"median", 0}, {"max", 0}};
  const auto middle = values.begin() + std::ptrdiff_t(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  const float median = *middle;
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  return Json{{"min", tidy(*lo)}, {"median", tidy(median)}, {"max", tidy(*hi)}};
}

void append(std::string& line, float x) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, x);
  line.append(buffer, ec == std::errc() ? end : buffer);
}

void write_csv(const std::string& file, const TriangleMesh& mesh, const CurvatureField& field) {
  write_file_atomically(file, [&](std::ostream& out) {
    out << "vertex,x,y,z,kmin,kmax,emin_x,emin_y,emin_z,emax_x,emax_y,emax_z\n";
    std::string line;
    for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
      const PrincipalCurvature& p = field.principal[v];
      line = std::to_string(v);
      for (float x : {mesh.positions[v].x, mesh.positions[v].y, mesh.positions[v].z, p.kmin, p.kmax,
                      p.emin.x, p.emin.y, p.emin.z, p.emax.x, p.emax.y, p.emax.z}) {
        line += ',';
        append(line, x);
      }
      line += '\n';
      out << line;
    }
  });
}

}  // namespace

int run_curvature(const Tokens& tokens, std::ostream& out) {
  const Arguments args(
      tokens, {{"--json", "--signed", "--eq12"}, {"--radius", "--estimator", "--out"}, 1, 1},
      "curvature");
  CurvatureOptions options;
  if (const auto r = args.number("--radius")) {
    if (!(*r > 0)) throw UsageError("--radius", "must be positive");
    options.radius = *r;
  }
  options.signed_angles = args.flag("--signed");
  std::string estimator =
      args.flag("--eq12") ? "eq12" : args.value("--estimator").value_or("smooth");
  if (estimator == "eq11")
    options.estimator = CurvatureEstimator::ClippedEdges;
  else if (estimator == "eq12")
    options.estimator = CurvatureEstimator::WholeEdges;
  else if (estimator == "smooth")
    options.estimator = CurvatureEstimator::SmoothBall;
  else
    throw UsageError("--estimator", "expected smooth, eq11 or eq12, not '" + estimator + "'");

  const Surface surface(load_mesh(args.positional()[0]).mesh);
  surface.vertex_normals();  // per-pose inputs, not part of the curvature timing
  surface.mean_edge_length();
  const auto start = std::chrono::steady_clock::now();
  const CurvatureField& field = surface.curvature(options);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

  std::vector<float> kmin, kmax;
  kmin.reserve(field.principal.size());
  kmax.reserve(field.principal.size());
  for (const PrincipalCurvature& p : field.principal) {
    kmin.push_back(p.kmin);
    kmax.push_back(p.kmax);
  }
  if (const auto file = args.value("--out")) write_csv(*file, surface.mesh(), field);

  Json j;
  j["vertices"] = surface.mesh().vertex_count();
  j["radius"] = field.radius;
  j["estimator"] = estimator;
  j["signed"] = options.signed_angles;
  j["ms"] = ms;
  j["kmin"] = summary(std::move(kmin));
  j["kmax"] = summary(std::move(kmax));
  if (const auto file = args.value("--out")) j["csv"] = *file;
  print(out, j, args.flag("--json"));
  return 0;
}

}  // namespace glint::cli
