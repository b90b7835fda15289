// Numbered mesh sequences (walk_0001.obj, walk_0002.obj, …): a baked cache opened as a
// character with one clip, each file a frame. The frames here are a unit icosphere moved
// 0.5 along x per frame, and squashed along y on the last frame, so every frame's positions are
// known; the quad tests write a strip of quads by hand.

#include <fstream>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "glint/character/clip_poses.hpp"
#include "glint/io/mesh_io.hpp"
#include "glint/io/open_model.hpp"
#include "glint/shot/shot_solver.hpp"

#include "models.hpp"
#include "shapes.hpp"

namespace glint {
namespace {

namespace fs = std::filesystem;

fs::path fresh_folder(const std::string& name) {
  return test::scratch_folder("sequence-" + name);
}

TriangleMesh frame_mesh(int frame, int frames) {
  TriangleMesh m = test::make_icosphere(2, 1.0);
  for (glm::vec3& p : m.positions) {
    p.x += 0.5f * float(frame - 1);
    if (frame == frames) p.y *= 0.5f;
  }
  return m;
}

std::string numbered(const std::string& stem, int n, const std::string& ext) {
  char digits[16];
  std::snprintf(digits, sizeof digits, "%04d", n);
  return stem + digits + ext;
}

// Frames 1 to `frames` as walk_0001.obj …
void write_walk(const fs::path& dir, int frames) {
  for (int f = 1; f <= frames; ++f)
    save_mesh(frame_mesh(f, frames), dir / numbered("walk_", f, ".obj"));
}

TEST(MeshSequences, NumberedFilesPlayAsOneClip) {
  const fs::path dir = fresh_folder("walk");
  write_walk(dir, 5);
  const LoadedMesh opened = load_mesh(dir / "walk_0003.obj");
  ASSERT_EQ(opened.scene.clips.size(), 1u);
  const AnimationClip& clip = opened.scene.clips[0];
  EXPECT_EQ(clip.name, "walk");
  EXPECT_EQ(clip.duration_ticks, 4.0);
  EXPECT_EQ(clip.ticks_per_second, kSequenceFramesPerSecond);
  EXPECT_NEAR(clip.duration_seconds(), 4.0 / 24, 1e-12);
  // The opened file is the rest pose; tick k is file k + 1, to the bit, and between ticks the
  // frames blend linearly.
  EXPECT_EQ(opened.mesh.positions, frame_mesh(3, 5).positions);
  for (int f = 1; f <= 5; ++f)
    EXPECT_EQ(posed_positions(opened.scene.rig, 0, f - 1.0), frame_mesh(f, 5).positions) << f;
  const Array<glm::vec3> between = posed_positions(opened.scene.rig, 0, 1.25);
  const Array<glm::vec3> two = frame_mesh(2, 5).positions, three = frame_mesh(3, 5).positions;
  for (std::size_t v = 0; v < between.size(); ++v)
    ASSERT_LT(glm::distance(between[v], two[v] + 0.25f * (three[v] - two[v])), 1e-6f) << v;
  // Past the end the last frame holds.
  EXPECT_EQ(posed_positions(opened.scene.rig, 0, 99.0), frame_mesh(5, 5).positions);
  bool said = false;
  for (const std::string& w : opened.report.warnings)
    said = said
           || w.find("plays as clip 'walk', 5 frames at 24 frames per second") != std::string::npos;
  EXPECT_TRUE(said) << "the report says the files are played as a clip";
}

TEST(MeshSequences, AFileAloneOrWithAGapIsStill) {
  const fs::path dir = fresh_folder("gap");
  save_mesh(frame_mesh(1, 3), dir / "scan_07.off");
  EXPECT_TRUE(load_mesh(dir / "scan_07.off").scene.clips.empty());
  // 1, 2 and 4: the run around 4 is 4 alone; the run around 1 is 1 and 2.
  write_walk(dir, 2);
  save_mesh(frame_mesh(1, 3), dir / numbered("walk_", 4, ".obj"));
  EXPECT_TRUE(load_mesh(dir / numbered("walk_", 4, ".obj")).scene.clips.empty());
  EXPECT_EQ(load_mesh(dir / numbered("walk_", 1, ".obj")).scene.clips.at(0).duration_ticks, 1.0);
  // Another width or extension is another sequence.
  save_mesh(frame_mesh(1, 3), dir / "walk_003.obj");
  save_mesh(frame_mesh(1, 3), dir / numbered("walk_", 3, ".ply"));
  EXPECT_EQ(load_mesh(dir / numbered("walk_", 1, ".obj")).scene.clips.at(0).duration_ticks, 1.0);
}

TEST(MeshSequences, AFrameOfAnotherMeshOrABadFrameLeavesTheMeshStillAndSaysWhy) {
  const fs::path dir = fresh_folder("mismatch");
  write_walk(dir, 3);
  TriangleMesh other = frame_mesh(2, 3);
  std::swap(other.triangles[0].y, other.triangles[0].z);  // same counts, joined otherwise
  save_mesh(other, dir / numbered("walk_", 2, ".obj"));
  LoadedMesh opened = load_mesh(dir / numbered("walk_", 1, ".obj"));
  EXPECT_TRUE(opened.scene.clips.empty());
  ASSERT_FALSE(opened.report.warnings.empty());
  const std::string& why = opened.report.warnings.back();
  EXPECT_NE(why.find("walk_0002.obj"), std::string::npos) << why;
  EXPECT_NE(why.find("joined otherwise"), std::string::npos) << why;

  std::ofstream(dir / numbered("walk_", 2, ".obj")) << "v 0 0 0\nv 1 0 0\nf 1 2 7\n";
  opened = load_mesh(dir / numbered("walk_", 1, ".obj"));
  EXPECT_TRUE(opened.scene.clips.empty());
  EXPECT_EQ(opened.mesh.positions, frame_mesh(1, 3).positions) << "the opened file still loads";
  const std::string& bad = opened.report.warnings.back();
  EXPECT_NE(bad.find("walk_0002.obj"), std::string::npos) << bad;
  EXPECT_NE(bad.find("not played as the mesh sequence walk"), std::string::npos) << bad;
}

// A strip of four quads, their far edge lifted by `lift`: the quads' triangles come from the
// opened file, whatever each frame's positions would make of them.
void write_quads(const fs::path& file, float lift) {
  std::ofstream out(file);
  for (int i = 0; i <= 4; ++i)
    out << "v " << i << " 0 0\nv " << i << " 1 " << lift * float(i % 2) << "\n";
  for (int i = 0; i < 4; ++i)
    out << "f " << 2 * i + 1 << ' ' << 2 * i + 3 << ' ' << 2 * i + 4 << ' ' << 2 * i + 2 << "\n";
}

TEST(MeshSequences, QuadFramesKeepTheOpenedFramesTriangles) {
  const fs::path dir = fresh_folder("quads");
  for (int f = 1; f <= 3; ++f)
    write_quads(dir / ("flag." + std::to_string(f) + ".obj"), 0.4f * float(f - 2));
  const LoadedMesh opened = load_mesh(dir / "flag.2.obj");
  ASSERT_EQ(opened.scene.clips.size(), 1u);
  EXPECT_EQ(opened.scene.clips[0].name, "flag");
  EXPECT_EQ(opened.mesh.face_count(), 8u);
  const Array<glm::vec3> last = posed_positions(opened.scene.rig, 0, 2.0);
  EXPECT_NEAR(last[3].z, 0.4f, 1e-6f);  // vertex (1, 1) lifted on the third frame
}

TEST(MeshSequences, AShotOnASequenceFollowsTheMovingSphere) {
  const fs::path dir = fresh_folder("shot");
  write_walk(dir, 4);
  const std::unique_ptr<LoadedModel> model = open_model(dir / numbered("walk_", 1, ".obj"));
  HighlightDocument d;
  d.light = Light::directional({0, 0, 1});
  d.camera.position = {0, 0, 20};
  d.timeline = timeline_for_clip(model->scene.clips.at(0), Timeline{});
  d.timeline.fps = kSequenceFramesPerSecond;
  HighlightLayer l;
  l.id = 1;
  d.layers = {l};
  ASSERT_EQ(d.timeline.last, 4);  // one frame a file
  ShotSolver shot(*model->surface, model->scene);
  for (int f = 1; f <= 3; ++f) {  // the last frame is squashed: its pole is elsewhere
    const TrackedLayer& t = shot.solve(d, f).layers.at(0);
    ASSERT_TRUE(t.solved.found) << f;
    EXPECT_LT(glm::length(t.solved.maximum.position - glm::dvec3(0.5 * (f - 1), 0, 1)), 1e-3) << f;
  }
}

}  // namespace
}  // namespace glint
