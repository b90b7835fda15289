// Loops shared with a lent thread (ThreadLoan, for_each_chunk), and the face clusters' copies of
// a pose in their own vertex order, which the search reads instead of the mesh's.

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "glint/mesh/face_clusters.hpp"
#include "glint/mesh/parallel_chunks.hpp"
#include "glint/mesh/surface.hpp"

#include "shapes.hpp"

namespace glint {
namespace {

// How often each chunk ran and on which worker.
struct ChunkLog {
  explicit ChunkLog(std::size_t count) : runs(count), worker(count, -1) {}
  std::vector<std::atomic<int>> runs;
  std::vector<int> worker;
  std::atomic<int> on_worker[2] = {0, 0};
  void record(std::size_t chunk, int w) {
    ++runs[chunk];
    worker[chunk] = w;
    ++on_worker[w];
  }
  // The lender's first chunk waits (up to seconds) until the helper has run one, so that a busy
  // machine cannot leave every chunk to the lender.
  std::atomic<bool> lender_waited{false};
  void wait_for_helper(int w) {
    if (w != 0 || lender_waited.exchange(true)) return;
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (on_worker[1].load() == 0 && std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  void expect_each_once() const {
    for (std::size_t c = 0; c < runs.size(); ++c)
      ASSERT_EQ(runs[c].load(), 1) << "chunk " << c;
  }
};

TEST(ThreadLoan, WithoutAHelperTheLenderRunsEveryChunkOnce) {
  ThreadLoan loan;
  ChunkLog log(100);
  auto body = [&](std::size_t chunk, int worker) { log.record(chunk, worker); };
  loan.run(100, body);
  log.expect_each_once();
  EXPECT_EQ(log.on_worker[0].load(), 100);
  EXPECT_EQ(loan.chunks_helped(), 0u);
  loan.release();
}

TEST(ThreadLoan, AHelperTakesChunksOfLoopsPostedWhileItHelps) {
  ThreadLoan loan;
  std::thread helper([&] { loan.help(); });
  std::size_t helped = 0;
  // Several loops one after the other, as the cull and the solves of one search are.
  for (int loop = 0; loop < 3; ++loop) {
    ChunkLog log(60);
    auto body = [&](std::size_t chunk, int worker) {
      log.wait_for_helper(worker);
      std::this_thread::sleep_for(std::chrono::microseconds(500));
      log.record(chunk, worker);
    };
    loan.run(60, body);
    log.expect_each_once();
    EXPECT_EQ(log.on_worker[0] + log.on_worker[1], 60);
    EXPECT_GT(log.on_worker[1].load(), 0) << "loop " << loop << ": the helper took no chunk";
    EXPECT_GT(log.on_worker[0].load(), 0) << "loop " << loop << ": the lender took no chunk";
    helped += std::size_t(log.on_worker[1].load());
    EXPECT_EQ(loan.chunks_helped(), helped);
  }
  loan.release();
  helper.join();  // returns once released
  EXPECT_EQ(loan.chunks_helped(), helped);
}

TEST(ThreadLoan, ReleasedBeforeItHelpsTheHelperReturnsAtOnce) {
  ThreadLoan loan;
  loan.release();
  const auto start = std::chrono::steady_clock::now();
  std::thread helper([&] { loan.help(); });
  helper.join();
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
  // A loop after the release runs on the lender alone.
  ChunkLog log(10);
  auto body = [&](std::size_t chunk, int worker) { log.record(chunk, worker); };
  loan.run(10, body);
  log.expect_each_once();
  EXPECT_EQ(log.on_worker[0].load(), 10);
}

TEST(ThreadLoan, AUseSharesForEachChunkAndReleasesAtItsEnd) {
  EXPECT_EQ(ThreadLoan::on_this_thread(), nullptr);
  {
    const ThreadLoan::Use nothing(nullptr);  // nothing lent: loops as before
    EXPECT_EQ(ThreadLoan::on_this_thread(), nullptr);
    EXPECT_EQ(chunk_workers(3), 3);
  }
  ThreadLoan loan;
  std::thread helper([&] { loan.help(); });
  ChunkLog log(40);
  {
    const ThreadLoan::Use use(&loan);
    EXPECT_EQ(ThreadLoan::on_this_thread(), &loan);
    EXPECT_EQ(omp_get_max_threads(), 1) << "other loops stay on this thread";
    EXPECT_EQ(chunk_workers(1), 2);
    for_each_chunk(40, 1, [&](std::size_t chunk, int worker) {
      log.wait_for_helper(worker);
      log.record(chunk, worker);
    });
  }
  EXPECT_EQ(ThreadLoan::on_this_thread(), nullptr);
  helper.join();  // the Use's end released it
  log.expect_each_once();
  EXPECT_GT(log.on_worker[1].load(), 0);
  // Outside a Use, OpenMP's threads take the chunks, numbered below the team's size.
  ChunkLog team(64);
  for_each_chunk(64, 2, [&](std::size_t chunk, int worker) {
    ASSERT_LT(worker, 2);
    team.record(chunk, worker);
  });
  team.expect_each_once();
}

// The clusters' vertex order and their copies of the pose: every face's corners name its own
// vertices, and a new pose refreshes positions and normals.
TEST(FaceClusters, CopiesOfThePoseInClusterVertexOrderMatchTheMesh) {
  const TriangleMesh torus = test::make_torus(1.0, 0.3, 96, 32);
  Surface s(torus);
  auto expect_copies = [&](const char* what) {
    const FaceClusters& fc = s.clusters();
    ASSERT_EQ(fc.vertices.size(), s.mesh().vertex_count()) << what;
    ASSERT_EQ(fc.corners.size(), s.mesh().face_count()) << what;
    std::vector<int> seen(s.mesh().vertex_count(), 0);
    for (const Index v : fc.vertices)
      ++seen[v];
    for (std::size_t v = 0; v < seen.size(); ++v)
      ASSERT_EQ(seen[v], 1) << what << ": vertex " << v;
    for (std::size_t i = 0; i < fc.faces.size(); ++i)
      for (int k = 0; k < 3; ++k) {
        const Index local = fc.corners[i][k];
        ASSERT_EQ(fc.vertices[local], s.mesh().triangles[fc.faces[i]][k]) << what << " " << i;
        ASSERT_EQ(fc.positions[local], s.mesh().positions[fc.vertices[local]]) << what;
        ASSERT_EQ(fc.vertex_normals[local], s.vertex_normals()[fc.vertices[local]]) << what;
      }
    // Numbered by first use: the first face's corners are 0, 1, 2.
    EXPECT_EQ(fc.corners[0], glm::uvec3(0, 1, 2)) << what;
  };
  expect_copies("rest pose");
  Array<glm::vec3> bent = torus.positions;
  for (glm::vec3& p : bent)
    p.z += 0.2f * std::sin(3.f * p.x);
  s.set_positions(std::move(bent));
  expect_copies("bent pose");
}

}  // namespace
}  // namespace glint
