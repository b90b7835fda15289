// A real character through a third-party FBX exporter: the Irrlicht ninja (B3D) written as ASCII
// FBX by assimp's exporter, as `assimp export ninja.b3d ninja.fbx -ffbxa` writes it, and read
// back through Glint's FBX path.
//
// - The B3D repeats the time of some keys (tick 116 twice in 15 of its 28 tracks). The exporter
//   writes them as they are, and assimp's FBX reader refuses a curve whose times do not increase:
//   it drops those curves, and the joints they key stand still. Glint has to say so.
// - With the repeated keys taken out before the export (the later of two kept, which is the one
//   Glint's sampler reads at that tick), the FBX poses as the B3D does, within 1e-4 × the
//   bounding-box diagonal, at every tick where every track of the clip has a key. Between keys
//   the two may part: the FBX interpolates Euler angles, the B3D's quaternions are slerped, and
//   where a joint turns by more than 180° from one key to the next (the sword's wrist does,
//   between ticks 54 and 56) they turn opposite ways.
// - The B3D gives no frame rate, and the exporter writes its ticks as seconds: tick k is k
//   seconds into the FBX clip.

#include <algorithm>
#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#include <memory>
#include <set>
#include <thread>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "glint/character/rig.hpp"
#include "glint/io/mesh_io.hpp"
#include "glint/mesh/bounds.hpp"

#include "models.hpp"

namespace glint {
namespace {

namespace fs = std::filesystem;

// Keys whose time equals the next key's; the later of each such pair is kept.
template <typename Key>
unsigned drop_repeated_times(Key* keys, unsigned count) {
  unsigned kept = 0;
  for (unsigned k = 0; k < count; ++k)
    if (k + 1 == count || keys[k + 1].mTime != keys[k].mTime) keys[kept++] = keys[k];
  return kept;
}

template <typename Key>
bool repeats_a_time(const Key* keys, unsigned count) {
  for (unsigned k = 1; k < count; ++k)
    if (keys[k].mTime == keys[k - 1].mTime) return true;
  return false;
}

struct Conversion {
  fs::path fbx;
  unsigned channels = 0;               // the B3D clip's node tracks
  unsigned channels_with_repeats = 0;  // of which repeat a key's time
  unsigned curves_with_repeats = 0;    // FBX curves written with a repeated time (x, y, z)
};

// The ninja written as ASCII FBX by assimp's exporter, with or without its repeated keys.
Conversion convert_ninja(const fs::path& folder, bool drop_repeats) {
  Assimp::Importer importer;
  const fs::path b3d = test::model_path("irrlicht/ninja.b3d");
  EXPECT_NE(importer.ReadFile(b3d.string(), 0), nullptr) << importer.GetErrorString();
  std::unique_ptr<aiScene> scene(importer.GetOrphanedScene());
  Conversion c;
  if (!scene || scene->mNumAnimations != 1) {
    ADD_FAILURE() << "the ninja has no clip";
    return c;
  }
  const aiAnimation& clip = *scene->mAnimations[0];
  c.channels = clip.mNumChannels;
  for (unsigned i = 0; i < clip.mNumChannels; ++i) {
    aiNodeAnim& track = *clip.mChannels[i];
    const bool positions = repeats_a_time(track.mPositionKeys, track.mNumPositionKeys);
    const bool rotations = repeats_a_time(track.mRotationKeys, track.mNumRotationKeys);
    const bool scales = repeats_a_time(track.mScalingKeys, track.mNumScalingKeys);
    c.channels_with_repeats += positions || rotations || scales;
    c.curves_with_repeats += 3 * (unsigned(positions) + unsigned(rotations) + unsigned(scales));
    if (drop_repeats) {
      track.mNumPositionKeys = drop_repeated_times(track.mPositionKeys, track.mNumPositionKeys);
      track.mNumRotationKeys = drop_repeated_times(track.mRotationKeys, track.mNumRotationKeys);
      track.mNumScalingKeys = drop_repeated_times(track.mScalingKeys, track.mNumScalingKeys);
    }
  }
  c.fbx = folder / (drop_repeats ? "ninja-once.fbx" : "ninja.fbx");
  Assimp::Exporter exporter;
  EXPECT_EQ(exporter.Export(scene.get(), "fbxa", c.fbx.string()), aiReturn_SUCCESS)
      << exporter.GetErrorString();
  return c;
}

// For every vertex of `a`, the vertex of `b` at its place (within `tolerance`), or −1.
std::vector<int> same_places(const TriangleMesh& a, const TriangleMesh& b, double tolerance) {
  std::vector<int> match(a.positions.size(), -1);
  for (std::size_t i = 0; i < a.positions.size(); ++i)
    for (std::size_t j = 0; j < b.positions.size(); ++j)
      if (glm::distance(glm::dvec3(a.positions[i]), glm::dvec3(b.positions[j])) <= tolerance) {
        match[i] = int(j);
        break;
      }
  return match;
}

// Ticks at which every track of clip 0 has a position or rotation key.
std::vector<double> ticks_keyed_by_every_track(const Rig& rig) {
  std::vector<double> common;
  bool first = true;
  for (const NodeTrack& track : rig.clip_tracks.at(0)) {
    std::set<double> keyed;
    for (const auto& k : track.position)
      keyed.insert(k.ticks);
    for (const auto& k : track.rotation)
      keyed.insert(k.ticks);
    if (first) {
      common.assign(keyed.begin(), keyed.end());
      first = false;
    } else {
      std::erase_if(common, [&](double t) { return !keyed.count(t); });
    }
  }
  return common;
}

TEST(FbxConversion, CurvesTheFbxReaderDropsAreReported) {
  const fs::path folder = test::scratch_folder("fbx-ninja-raw");
  const Conversion c = convert_ninja(folder, false);
  ASSERT_GT(c.channels_with_repeats, 0u) << "the ninja's clip repeats no key time any more";
  const LoadedMesh fbx = load_mesh(c.fbx);
  EXPECT_EQ(fbx.report.format, MeshFormat::Fbx);
  EXPECT_FALSE(fbx.report.binary);
  EXPECT_EQ(fbx.mesh.face_count(), 1007u);
  EXPECT_EQ(fbx.scene.bones.size(), 21u);
  // The reader kept the clip, less the tracks whose curves it refused.
  ASSERT_EQ(fbx.scene.clips.size(), 1u);
  EXPECT_EQ(fbx.scene.rig.clip_tracks[0].size(), c.channels - c.channels_with_repeats);
  // And the report says what was left out, how often and where first.
  const auto said = std::find_if(
      fbx.report.warnings.begin(), fbx.report.warnings.end(), [](const std::string& w) {
        return w.find("FBX reader left out") != std::string::npos
               && w.find("keyframes are not in ascending order") != std::string::npos;
      });
  ASSERT_NE(said, fbx.report.warnings.end()) << "no warning of the dropped curves";
  EXPECT_NE(said->find(std::to_string(c.curves_with_repeats) + " times"), std::string::npos)
      << *said;
  EXPECT_NE(said->find("the first at line "), std::string::npos) << *said;

  // Reading on two threads at once, each import reports its own findings, all of them.
  std::vector<std::string> found[2];
  {
    std::jthread a([&] { found[0] = load_mesh(c.fbx).report.warnings; });
    std::jthread b([&] { found[1] = load_mesh(c.fbx).report.warnings; });
  }
  EXPECT_EQ(found[0], fbx.report.warnings);
  EXPECT_EQ(found[1], fbx.report.warnings);
}

TEST(FbxConversion, TheConvertedNinjaPosesAsTheB3dAtEveryCommonKey) {
  const fs::path folder = test::scratch_folder("fbx-ninja-once");
  const Conversion c = convert_ninja(folder, true);
  const LoadedMesh b3d = load_mesh(test::model_path("irrlicht/ninja.b3d"));
  const LoadedMesh fbx = load_mesh(c.fbx);
  // The reader also refuses the normals and colours the exporter writes, which Glint does not
  // read: nothing to report.
  for (const std::string& w : fbx.report.warnings)
    EXPECT_EQ(w.find("left out"), std::string::npos) << w;
  ASSERT_EQ(fbx.mesh.face_count(), b3d.mesh.face_count());
  ASSERT_EQ(fbx.mesh.positions.size(), b3d.mesh.positions.size());
  EXPECT_EQ(fbx.scene.bones.size(), 21u);
  ASSERT_EQ(fbx.scene.clips.size(), 1u);
  ASSERT_EQ(fbx.scene.rig.clip_tracks[0].size(), c.channels);
  // Tick k of the B3D is k seconds into the FBX clip.
  EXPECT_NEAR(fbx.scene.clips[0].duration_seconds(), b3d.scene.clips[0].duration_ticks, 1e-6);

  const double tolerance = 1e-4 * bounding_box(b3d.mesh).diagonal();
  const std::vector<int> match = same_places(b3d.mesh, fbx.mesh, tolerance);
  ASSERT_EQ(std::count(match.begin(), match.end(), -1), 0) << "rest poses differ";
  ASSERT_EQ(std::set<int>(match.begin(), match.end()).size(), match.size());

  std::vector<double> ticks = ticks_keyed_by_every_track(b3d.scene.rig);
  ASSERT_GE(ticks.size(), 10u);
  ticks.push_back(0.0);    // before the first key: the first key holds
  ticks.push_back(400.0);  // after the last: the last holds
  const double fbx_rate = fbx.scene.clips[0].ticks_per_second;
  for (double tick : ticks) {
    const Array<glm::vec3> ours = posed_positions(b3d.scene.rig, 0, tick);
    const Array<glm::vec3> theirs = posed_positions(fbx.scene.rig, 0, tick * fbx_rate);
    double worst = 0;
    for (std::size_t v = 0; v < ours.size(); ++v)
      worst = std::max(worst, double(glm::distance(ours[v], theirs[std::size_t(match[v])])));
    EXPECT_LT(worst, tolerance) << "at tick " << tick;
  }
  // The clip moves the ninja: the comparison is not between two rest poses.
  const Array<glm::vec3> mid = posed_positions(b3d.scene.rig, 0, ticks[ticks.size() / 2]);
  double moved = 0;
  for (std::size_t v = 0; v < mid.size(); ++v)
    moved = std::max(moved, double(glm::distance(mid[v], b3d.mesh.positions[v])));
  EXPECT_GT(moved, 100 * tolerance);
}

}  // namespace
}  // namespace glint
