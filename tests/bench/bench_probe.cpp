// Per-frame maximal-intensity search: culled (cluster cones, then the per-face tests) against
// brute force (every face solved) and against the paper's per-face tests on every face.

#include <cmath>

#include <benchmark/benchmark.h>
#include <glm/geometric.hpp>

#include "glint/highlights/maximal_intensity.hpp"

#include "bench_models.hpp"

namespace glint::bench {
namespace {

struct Framing {
  glm::vec3 centre;
  float size;
};

Framing framing_of(const TriangleMesh& m) {
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (const glm::vec3& p : m.positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  return {0.5f * (lo + hi), glm::length(hi - lo)};
}

// A key light circling the model and a viewer in front: a new frame each iteration.
Illumination frame_illumination(std::int64_t frame, bool perspective, const Framing& f) {
  const double a = 0.37 * double(frame);
  const glm::vec3 light = glm::normalize(glm::vec3(std::cos(a), 0.6f, std::sin(a)));
  if (!perspective) return {Light::directional(light), Viewer::orthographic({0.2f, 0.1f, 1.f})};
  return {Light::point(f.centre + 3.f * f.size * light),
          Viewer::perspective(f.centre + glm::vec3(0.3f, 0.2f, 2.f) * f.size)};
}

// 0: the bear; 1: the bunny subdivided to 1.2M triangles (smooth); 2: the same with scanner
// noise (a raw scan: normals that turn from face to face, see bench_models.hpp).
const TriangleMesh& mesh_for(std::int64_t which) {
  if (which == 0) return real_model("cgal/bear.off");
  return which == 1 ? million_triangle_mesh() : million_triangle_raw_scan();
}

void probe(benchmark::State& state, bool cull, bool perspective) {
  const Surface surface(mesh_for(state.range(0)));
  surface.clusters();
  const Framing framing = framing_of(surface.mesh());
  MaximaFinder finder;
  MaximaOptions options;
  options.cull = cull;
  std::int64_t frame = 0;
  double solved = 0, halfway_ms = 0, cull_ms = 0, solve_ms = 0;
  for (auto _ : state) {
    const auto& maxima =
        finder.find(surface, frame_illumination(frame++, perspective, framing), options);
    benchmark::DoNotOptimize(maxima.data());
    solved += double(finder.stats().solved);
    halfway_ms += finder.stats().halfway_ms;
    cull_ms += finder.stats().cull_ms;
    solve_ms += finder.stats().solve_ms;
  }
  const double n = double(state.iterations());
  state.counters["halfway_ms"] = halfway_ms / n;
  state.counters["cull_ms"] = cull_ms / n;
  state.counters["solve_ms"] = solve_ms / n;
  state.counters["faces"] = double(surface.mesh().face_count());
  state.counters["solved_fraction"] = solved / n / double(surface.mesh().face_count());
}

void BM_ProbeCulled(benchmark::State& s) {
  probe(s, true, false);
}
void BM_ProbeBruteForce(benchmark::State& s) {
  probe(s, false, false);
}
void BM_ProbeCulledPerspective(benchmark::State& s) {
  probe(s, true, true);
}
void BM_ProbeBruteForcePerspective(benchmark::State& s) {
  probe(s, false, true);
}

// The paper's culling without clusters: both per-face tests on every face, then the solve.
void BM_ProbePerFaceTests(benchmark::State& state) {
  const Surface surface(mesh_for(state.range(0)));
  const TriangleMesh& m = surface.mesh();
  const auto& normals = surface.vertex_normals();
  const auto& face_normals = surface.face_normals();
  const Framing framing = framing_of(m);
  std::int64_t frame = 0;
  Array<Index> survivors;
  survivors.reserve(m.face_count());
  for (auto _ : state) {
    const Illumination il = frame_illumination(frame++, false, framing);
    const glm::dvec3 h = glm::dvec3(halfway_vector(il, {0, 0, 0}));
    survivors.clear();
    for (Index f = 0; f < m.face_count(); ++f) {
      FaceSample s;
      for (int k = 0; k < 3; ++k) {
        s.n[k] = normals[m.triangles[f][k]];
        s.h[k] = h;
        s.p[k] = m.positions[m.triangles[f][k]];
      }
      s.face_normal = face_normals[f];
      if (!facing_test_culls(s) && !direction_test_culls(s)) survivors.push_back(f);
    }
    std::size_t found = 0;
    for (Index f : survivors) {
      FaceSample s;
      for (int k = 0; k < 3; ++k) {
        s.n[k] = normals[m.triangles[f][k]];
        s.h[k] = h;
        s.p[k] = m.positions[m.triangles[f][k]];
      }
      s.face_normal = face_normals[f];
      found += solve_face(s, f, false).has_value();
    }
    benchmark::DoNotOptimize(found);
  }
  state.counters["faces"] = double(m.face_count());
}

BENCHMARK(BM_ProbeCulled)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ProbeBruteForce)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ProbePerFaceTests)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ProbeCulledPerspective)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ProbeBruteForcePerspective)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace glint::bench
