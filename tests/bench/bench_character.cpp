// Posing a character: a clip's node keys evaluated and every vertex skinned (linear blend, four
// bones a vertex), on the demo bear (27.6k triangles) and a smooth 1.3M-triangle mesh, each given
// a synthetic rig: a chain of 16 bones up the model's height, each vertex weighted to the four
// nearest joints by distance, and a clip that bends every joint. No rigged file of those sizes is
// in the model set; the cost depends on vertex and weight counts only, not on the shape.

#include <algorithm>
#include <cmath>

#include <benchmark/benchmark.h>
#include <glm/gtc/matrix_transform.hpp>

#include "glint/character/rig.hpp"
#include "glint/highlights/highlight_solver.hpp"
#include "glint/mesh/bounds.hpp"
#include "glint/mesh/elapsed.hpp"
#include "glint/mesh/normals.hpp"
#include "glint/mesh/surface.hpp"

#include "bench_models.hpp"

namespace glint::bench {
namespace {

constexpr int kBones = 16;

Rig synthetic_rig(const TriangleMesh& mesh) {
  const BoundingBox box = bounding_box(mesh);
  const double height = double(box.max.y - box.min.y);
  const glm::dvec3 base(0.5 * (box.min.x + box.max.x), box.min.y, 0.5 * (box.min.z + box.max.z));
  Rig rig;
  rig.nodes.push_back({"root", -1, glm::translate(glm::dmat4(1), base)});
  for (int b = 0; b < kBones; ++b) {
    const double step = b == 0 ? 0.0 : height / kBones;
    rig.nodes.push_back(
        {"joint" + std::to_string(b), b, glm::translate(glm::dmat4(1), glm::dvec3(0, step, 0))});
  }
  // Offsets: the inverse of each joint's rest transform to the world.
  const std::vector<glm::dmat4> rest = node_transforms(rig, -1, 0);
  for (int b = 0; b < kBones; ++b)
    rig.bones.push_back({b + 1, glm::inverse(rest[std::size_t(b + 1)])});
  for (const glm::vec3& p : mesh.positions) {
    rig.vertex_node.push_back(0);
    rig.mesh_position.push_back(p);
    const double t = std::clamp((double(p.y) - base.y) / height * kBones, 0.0, kBones - 1.0);
    const int nearest = int(std::lround(t));
    float sum = 0;
    const std::size_t first = rig.weights.size();
    for (int b = std::max(0, nearest - 2); b <= std::min(kBones - 1, nearest + 1); ++b) {
      const float w = float(1.0 / (1.0 + std::abs(t - b)));
      rig.weights.push_back({std::uint32_t(b), w});
      sum += w;
    }
    for (std::size_t k = first; k < rig.weights.size(); ++k)
      rig.weights[k].weight /= sum;
    rig.weight_offsets.push_back(std::uint32_t(rig.weights.size()));
  }
  // One clip: every joint turns about z, back and forth over 100 ticks.
  std::vector<NodeTrack> tracks;
  for (int b = 1; b <= kBones; ++b) {
    NodeTrack t;
    t.node = b;
    for (int k = 0; k <= 4; ++k) {
      const double angle = 0.15 * std::sin(k * 1.5 + b);
      t.rotation.push_back({25.0 * k, glm::angleAxis(angle, glm::dvec3(0, 0, 1))});
    }
    tracks.push_back(std::move(t));
  }
  rig.clip_tracks.push_back(std::move(tracks));
  return rig;
}

const TriangleMesh& mesh_for(std::int64_t which) {
  return which == 0 ? real_model("cgal/bear.off") : million_triangle_mesh();
}

// Argument: 0 the bear, 1 the 1.3M-triangle mesh. Each iteration poses a new time.
void BM_PoseCharacter(benchmark::State& state) {
  const TriangleMesh& mesh = mesh_for(state.range(0));
  const Rig rig = synthetic_rig(mesh);
  double ticks = 0;
  for (auto _ : state) {
    ticks = std::fmod(ticks + 1.7, 100.0);
    benchmark::DoNotOptimize(posed_positions(rig, node_transforms(rig, 0, ticks)));
  }
  state.counters["vertices"] = double(mesh.vertex_count());
  state.counters["faces"] = double(mesh.face_count());
}

BENCHMARK(BM_PoseCharacter)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// The whole per-pose update a shot makes on each frame of a clip: skinning, face and vertex
// normals, the face clusters' cones, and one projected layer's search and projector frame on
// the curvature of the rest pose's neighbourhoods (CurvatureStencil, found once before the
// loop), evaluated where the search reads it (a new solver, as ShotSolver makes per pose).
// Then the rest of the curvature field, which a view drawing halfway-vector layers needs.
// Counters give each step in ms per pose; `update_ms` is the shot's update (all but the last).
void BM_PoseUpdate(benchmark::State& state) {
  const TriangleMesh& mesh = mesh_for(state.range(0));
  const Rig rig = synthetic_rig(mesh);
  Surface surface(mesh);
  surface.clusters();
  surface.set_positions(posed_positions(rig, node_transforms(rig, 0, 0.0)));
  surface.curvature({});  // finds the neighbourhoods on the rest pose
  HighlightDocument document;
  document.light = Light::directional({0.4f, 0.6f, 1.f});
  document.layers.resize(1);
  const BoundingBox box = bounding_box(mesh);
  const glm::vec3 centre = 0.5f * (box.min + box.max);
  const Viewer viewer = Viewer::perspective(centre + glm::vec3(0, 0, 2 * box.diagonal()));
  double ticks = 0, skin_ms = 0, normals_ms = 0, solve_ms = 0, full_ms = 0;
  std::size_t found = 0;
  for (auto _ : state) {
    ticks = std::fmod(ticks + 1.7, 100.0);
    auto t = std::chrono::steady_clock::now();
    Array<glm::vec3> positions = posed_positions(rig, node_transforms(rig, 0, ticks));
    skin_ms += ms_since(t);
    t = std::chrono::steady_clock::now();
    surface.set_positions(std::move(positions));  // face and vertex normals, cluster cones
    normals_ms += ms_since(t);
    t = std::chrono::steady_clock::now();
    HighlightSolver solver(surface, surface.curvature_on_demand({}));
    found += solver.solve(document, viewer)[0].found ? 1 : 0;
    solve_ms += ms_since(t);
    t = std::chrono::steady_clock::now();
    surface.curvature({});  // completes the field
    full_ms += ms_since(t);
  }
  const double n = double(state.iterations());
  state.counters["skin_ms"] = skin_ms / n;
  state.counters["normals_clusters_ms"] = normals_ms / n;
  state.counters["solve_ms"] = solve_ms / n;
  state.counters["update_ms"] = (skin_ms + normals_ms + solve_ms) / n;
  state.counters["rest_of_curvature_ms"] = full_ms / n;
  state.counters["found"] = double(found) / n;
  state.counters["faces"] = double(mesh.face_count());
  CurvatureStencil stencil = build_curvature_stencil(
      surface.rest_positions(), surface.topology(), {}, mean_edge_length(mesh, surface.topology()));
  state.counters["stencil_MB"] =
      double(stencil.entries.size() * sizeof(CurvatureStencil::Entry)) / (1 << 20);
}

BENCHMARK(BM_PoseUpdate)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
}  // namespace glint::bench
