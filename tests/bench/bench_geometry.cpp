// Loading, topology, normals and curvature on real models and the 1M-triangle mesh.

#include <benchmark/benchmark.h>

#include "glint/io/mesh_io.hpp"
#include "glint/mesh/normals.hpp"
#include "glint/mesh/surface.hpp"

#include "bench_models.hpp"

namespace glint::bench {
namespace {

void BM_LoadOff(benchmark::State& state) {
  const std::string file = state.range(0) == 0 ? std::string(GLINT_MODELS_DIR) + "/cgal/bear.off"
                                               : million_triangle_file();
  std::size_t faces = 0;
  for (auto _ : state)
    faces = load_mesh(file).mesh.face_count();
  state.counters["faces"] = double(faces);
}

const TriangleMesh& mesh_for(std::int64_t which) {
  return which == 0 ? real_model("cgal/bear.off") : million_triangle_mesh();
}

void BM_Topology(benchmark::State& state) {
  const TriangleMesh& mesh = mesh_for(state.range(0));
  for (auto _ : state)
    benchmark::DoNotOptimize(build_topology(mesh).edges.data());
  state.counters["faces"] = double(mesh.face_count());
}

void BM_Normals(benchmark::State& state) {
  const Surface surface(mesh_for(state.range(0)));
  surface.topology();
  Array<glm::vec3> face_normals, vertex_normals;
  for (auto _ : state) {
    compute_face_normals(surface.mesh(), face_normals);
    compute_vertex_normals(surface.mesh(), surface.topology(), face_normals, vertex_normals);
  }
  state.counters["faces"] = double(surface.mesh().face_count());
}

void curvature(benchmark::State& state, CurvatureEstimator estimator) {
  const Surface surface(mesh_for(state.range(0)));
  surface.vertex_normals();
  const double mean_edge = surface.mean_edge_length();
  CurvatureOptions options;
  options.estimator = estimator;
  // As Surface::curvature() does it: topology, normals and the visiting order exist already.
  for (auto _ : state)
    benchmark::DoNotOptimize(compute_curvature(surface.mesh(), surface.topology(),
                                               surface.face_normals(), surface.vertex_normals(),
                                               options, mean_edge, {}, &surface.vertex_order())
                                 .principal.data());
  state.counters["faces"] = double(surface.mesh().face_count());
}

void BM_CurvatureEq11(benchmark::State& s) {
  curvature(s, CurvatureEstimator::ClippedEdges);
}
void BM_CurvatureEq12(benchmark::State& s) {
  curvature(s, CurvatureEstimator::WholeEdges);
}

BENCHMARK(BM_LoadOff)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Topology)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Normals)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CurvatureEq11)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CurvatureEq12)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace glint::bench
