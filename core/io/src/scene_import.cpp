#include "scene_import.hpp"

#include <algorithm>
#include <array>
#include <assimp/DefaultIOSystem.h>
#include <assimp/IOStream.hpp>
#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <glm/vec4.hpp>

#include "glint/mesh/error.hpp"

#include "polygon_triangulation.hpp"
#include "reader_errors.hpp"

namespace glint::detail {

namespace {

// Assimp's file access, confined to one folder: the model's own files and those beside or below
// it open; anything else (a buffer URI with "..", an absolute path, a link leading out) is
// refused and remembered for the error message. Nothing is ever written.
class ConfinedFiles : public Assimp::DefaultIOSystem {
 public:
  // An empty root refuses every file (bytes already in memory).
  explicit ConfinedFiles(std::filesystem::path root) : root_(std::move(root)) {}

  bool Exists(const char* file) const override {
    if (allowed(file)) return Assimp::DefaultIOSystem::Exists(file);
    if (refused_.empty()) refused_ = file;
    return false;
  }
  Assimp::IOStream* Open(const char* file, const char* mode) override {
    if (std::strchr(mode, 'w') || std::strchr(mode, 'a') || std::strchr(mode, '+')) return nullptr;
    if (!allowed(file)) {
      if (refused_.empty()) refused_ = file;
      return nullptr;
    }
    return Assimp::DefaultIOSystem::Open(file, mode);
  }
  bool CreateDirectory(const std::string&) override { return false; }
  bool ChangeDirectory(const std::string&) override { return false; }
  bool DeleteFile(const std::string&) override { return false; }

  // The first file refused, if any.
  const std::string& refused() const { return refused_; }

 private:
  bool allowed(const char* file) const {
    if (root_.empty()) return false;
    std::error_code ec;
    const std::filesystem::path resolved = std::filesystem::weakly_canonical(file, ec);
    if (ec) return false;
    const std::filesystem::path inside = resolved.lexically_relative(root_);
    return !inside.empty() && *inside.begin() != ".." && !inside.is_absolute();
  }

  std::filesystem::path root_;
  mutable std::string refused_;
};

// The extension assimp knows the format by: Glint's name for it, but for Collada.
const char* assimp_hint(MeshFormat format) {
  return format == MeshFormat::Collada ? "dae" : to_string(format);
}

// The reader's name as users know it, for the report.
const char* reader_name(MeshFormat format) {
  switch (format) {
    case MeshFormat::Gltf:
    case MeshFormat::Glb:
      return "glTF";
    case MeshFormat::Fbx:
      return "FBX";
    case MeshFormat::Collada:
      return "Collada";
    case MeshFormat::B3d:
      return "B3D";
    default:
      return to_string(format);
  }
}

void configure(Assimp::Importer& importer) {
  // No made-up geometry: some readers build a mesh out of a bare skeleton.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_NO_SKELETON_MESHES, true);
}

constexpr unsigned kSteps =
    aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_ValidateDataStructure;

// Depth of the node tree a scene may have; deeper ones are refused (assimp's readers check for
// cycles, not for depth).
constexpr int kMaxNodeDepth = 1024;

std::string or_numbered(const aiString& name, const char* what, std::size_t index) {
  if (name.length > 0) return std::string(name.C_Str(), name.length);
  return std::string(what) + " " + std::to_string(index);
}

glm::dmat4 to_glm(const aiMatrix4x4& m) {
  // aiMatrix4x4 is row-major (a1..a4 the first row); glm is column-major.
  return glm::dmat4(m.a1, m.b1, m.c1, m.d1, m.a2, m.b2, m.c2, m.d2, m.a3, m.b3, m.c3, m.d3, m.a4,
                    m.b4, m.c4, m.d4);
}

bool binary_file(MeshFormat format, std::string_view head) {
  if (format == MeshFormat::Glb) return true;
  if (format == MeshFormat::Fbx) return head.substr(0, 18) == "Kaydara FBX Binary";
  if (format == MeshFormat::B3d) return true;
  return false;
}

class Flattener {
 public:
  Flattener(const aiScene& scene, const std::string& name) : scene_(scene), name_(name) {}

  void run(LoadedMesh& out) {
    if (scene_.mNumMeshes == 0 || !scene_.mRootNode)
      throw InputError(name_, "", "the scene holds no meshes");
    material_names_.resize(scene_.mNumMaterials);
    for (unsigned m = 0; m < scene_.mNumMaterials; ++m) {
      aiString material_name;
      if (scene_.mMaterials[m]) scene_.mMaterials[m]->Get(AI_MATKEY_NAME, material_name);
      material_names_[m] = or_numbered(material_name, "material", m);
    }
    collect_nodes(out.scene.rig);
    const std::vector<glm::dmat4> to_world = node_transforms(out.scene.rig, -1, 0);
    for (std::size_t n = 0; n < tree_.size(); ++n)
      place_node(*tree_[n], int(n), to_world[n], out);
    if (out.mesh.triangles.empty()) {
      if (skipped_meshes_ > 0)
        throw InputError(name_, "mesh '" + first_skipped_ + "'",
                         "the scene holds no triangles, only points or lines");
      if (degenerate_ > 0)
        throw InputError(name_, "",
                         "all " + std::to_string(triangles_read_)
                             + " triangles are degenerate (repeated corners or no area)");
      throw InputError(name_, "", "no node places a mesh with triangles");
    }
    summarise(out);
  }

 private:
  // The node tree in depth-first order (a parent before its children, children in the file's
  // order), as the rig's nodes.
  void collect_nodes(Rig& rig) {
    struct Pending {
      const aiNode* node;
      int parent;
      int depth;
    };
    std::vector<Pending> stack{{scene_.mRootNode, -1, 0}};
    while (!stack.empty()) {
      const Pending p = stack.back();
      stack.pop_back();
      if (p.depth > kMaxNodeDepth)
        throw InputError(
            name_, "node '" + std::string(p.node->mName.C_Str()) + "'",
            "the node tree is deeper than " + std::to_string(kMaxNodeDepth) + " levels");
      const int index = int(tree_.size());
      tree_.push_back(p.node);
      rig.nodes.push_back({or_numbered(p.node->mName, "node", std::size_t(index)), p.parent,
                           to_glm(p.node->mTransformation)});
      node_by_name_.try_emplace(std::string(p.node->mName.C_Str()), index);
      // Children in reverse onto the stack: they come off in the file's order.
      for (unsigned c = p.node->mNumChildren; c-- > 0;)
        if (p.node->mChildren[c]) stack.push_back({p.node->mChildren[c], index, p.depth + 1});
    }
  }

  // Per vertex of `mesh`: its bone weights, normalised to sum 1; the bones join the rig.
  std::vector<std::vector<BoneWeight>> bone_weights(const aiMesh& mesh,
                                                    const std::string& mesh_name, Rig& rig) {
    std::vector<std::vector<BoneWeight>> weights(mesh.mNumBones > 0 ? mesh.mNumVertices : 0);
    for (unsigned b = 0; b < mesh.mNumBones; ++b) {
      const aiBone* bone = mesh.mBones[b];
      if (!bone) continue;
      const auto node = node_by_name_.find(std::string(bone->mName.C_Str()));
      if (node == node_by_name_.end())
        throw InputError(name_, "mesh '" + mesh_name + "' bone '" + bone->mName.C_Str() + "'",
                         "the bone names no node of the scene");
      const auto index = std::uint32_t(rig.bones.size());
      rig.bones.push_back({node->second, to_glm(bone->mOffsetMatrix)});
      for (unsigned w = 0; w < bone->mNumWeights; ++w) {
        const aiVertexWeight& vw = bone->mWeights[w];
        if (vw.mVertexId >= mesh.mNumVertices)
          throw InputError(name_, "mesh '" + mesh_name + "' bone '" + bone->mName.C_Str() + "'",
                           "weights vertex " + std::to_string(vw.mVertexId) + " of "
                               + std::to_string(mesh.mNumVertices));
        if (!(vw.mWeight > 0)) continue;  // zero, negative or NaN: no influence
        weights[vw.mVertexId].push_back({index, vw.mWeight});
      }
    }
    for (std::vector<BoneWeight>& list : weights) {
      float sum = 0;
      for (const BoneWeight& w : list)
        sum += w.weight;
      for (BoneWeight& w : list)
        w.weight /= sum;
    }
    return weights;
  }

  void place_node(const aiNode& node, int node_index, const glm::dmat4& to_world, LoadedMesh& out) {
    const std::string node_name = out.scene.rig.nodes[std::size_t(node_index)].name;
    // The meshes one node places share welded vertices: exporters split one object into a mesh
    // per material, and its seams must stay closed.
    std::size_t vertices = 0, faces = 0;
    for (unsigned k = 0; k < node.mNumMeshes; ++k)
      if (node.mMeshes[k] < scene_.mNumMeshes && scene_.mMeshes[node.mMeshes[k]]) {
        vertices += scene_.mMeshes[node.mMeshes[k]]->mNumVertices;
        faces += scene_.mMeshes[node.mMeshes[k]]->mNumFaces;
      }
    WeldMap welded(vertices);
    // Room for this node's meshes, growing geometrically across many small nodes.
    const auto make_room = [](auto& array, std::size_t more) {
      if (array.capacity() < array.size() + more)
        array.reserve(std::max(array.size() + more, 2 * array.capacity()));
    };
    make_room(out.mesh.positions, vertices);
    make_room(out.mesh.triangles, faces);
    make_room(out.scene.face_part, faces);
    // A mirroring transform (negative determinant) reverses every triangle's winding: the
    // corners are swapped back so that faces keep the side the file meant as outside.
    const bool mirrored = glm::determinant(glm::dmat3(to_world)) < 0;
    for (unsigned k = 0; k < node.mNumMeshes; ++k) {
      const unsigned mesh_index = node.mMeshes[k];
      if (mesh_index >= scene_.mNumMeshes || !scene_.mMeshes[mesh_index])
        throw InputError(name_, "node '" + node_name + "'",
                         "places mesh " + std::to_string(mesh_index) + " of "
                             + std::to_string(scene_.mNumMeshes));
      const aiMesh& mesh = *scene_.mMeshes[mesh_index];
      const std::string mesh_name = or_numbered(mesh.mName, "mesh", mesh_index);
      if (!(mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) {
        if (skipped_meshes_++ == 0) first_skipped_ = mesh_name;
        continue;
      }
      ScenePart part;
      part.mesh = mesh_name;
      part.material = mesh.mMaterialIndex < material_names_.size()
                          ? material_names_[mesh.mMaterialIndex]
                          : "material " + std::to_string(mesh.mMaterialIndex);
      part.node = node_name;
      const auto part_index = std::uint32_t(out.scene.parts.size());
      const std::vector<std::vector<BoneWeight>> weights =
          bone_weights(mesh, mesh_name, out.scene.rig);
      std::vector<Index> vertex_of(mesh.mNumVertices, kNoIndex);
      std::vector<std::pair<Index, unsigned>> new_vertices;  // flattened, the mesh's own
      for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
        const aiFace& face = mesh.mFaces[f];
        if (face.mNumIndices != 3) continue;  // points and lines of a mixed mesh
        ++triangles_read_;
        glm::uvec3 t;
        for (int c = 0; c < 3; ++c) {
          const unsigned v = face.mIndices[c];
          if (v >= mesh.mNumVertices)
            throw InputError(name_, "mesh '" + mesh_name + "' face " + std::to_string(f),
                             "corner " + std::to_string(v) + " is past the mesh's "
                                 + std::to_string(mesh.mNumVertices) + " vertices");
          if (vertex_of[v] == kNoIndex) {
            const std::size_t before = out.mesh.positions.size();
            vertex_of[v] = weld(mesh.mVertices[v], to_world, welded, out.mesh, mesh_name, v);
            if (out.mesh.positions.size() > before) {  // a new vertex: how it moves
              add_rig_vertex(out.scene.rig, node_index, mesh.mVertices[v],
                             weights.empty() ? nullptr : &weights[v]);
              new_vertices.emplace_back(vertex_of[v], v);
            }
          }
          t[c] = vertex_of[v];
        }
        if (mirrored) std::swap(t[1], t[2]);
        if (is_degenerate(out.mesh.positions, t)) {
          ++degenerate_;
          continue;
        }
        out.mesh.triangles.push_back(t);
        out.scene.face_part.push_back(part_index);
        ++part.faces;
      }
      out.scene.parts.push_back(std::move(part));
      add_morphs(mesh, mesh_name, node_name, new_vertices, out.scene.rig);
    }
  }

  // The mesh's morph targets, for the vertices it added to the flattened mesh (a vertex welded
  // to an earlier one moves as that one does). assimp stores each target's positions whole.
  void add_morphs(const aiMesh& mesh, const std::string& mesh_name, const std::string& node_name,
                  const std::vector<std::pair<Index, unsigned>>& vertices, Rig& rig) const {
    if (mesh.mNumAnimMeshes == 0 || !mesh.mAnimMeshes || vertices.empty()) return;
    RigMorph morph;
    morph.node = node_name;
    morph.mesh = mesh_name;
    for (const auto& [flat, own] : vertices)
      morph.vertices.push_back(flat);
    for (unsigned t = 0; t < mesh.mNumAnimMeshes; ++t) {
      const aiAnimMesh* target = mesh.mAnimMeshes[t];
      Array<glm::vec3>& delta = morph.deltas.emplace_back(vertices.size(), glm::vec3(0.f));
      morph.default_weights.push_back(target ? target->mWeight : 0.f);
      if (!target || !target->mVertices) continue;  // a target of normals only moves nothing
      if (target->mNumVertices != mesh.mNumVertices)
        throw InputError(name_, "mesh '" + mesh_name + "' morph target " + std::to_string(t),
                         "has " + std::to_string(target->mNumVertices) + " vertices, the mesh "
                             + std::to_string(mesh.mNumVertices));
      for (std::size_t i = 0; i < vertices.size(); ++i) {
        const aiVector3D& p = target->mVertices[vertices[i].second];
        const aiVector3D& q = mesh.mVertices[vertices[i].second];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
          throw InputError(name_,
                           "mesh '" + mesh_name + "' morph target " + std::to_string(t) + " vertex "
                               + std::to_string(vertices[i].second),
                           "a coordinate is not a finite number");
        delta[i] = glm::vec3(p.x - q.x, p.y - q.y, p.z - q.z);
      }
    }
    rig.morphs.push_back(std::move(morph));
  }

  static void add_rig_vertex(Rig& rig, int node, const aiVector3D& p,
                             const std::vector<BoneWeight>* weights) {
    rig.vertex_node.push_back(node);
    rig.mesh_position.push_back(glm::vec3(p.x, p.y, p.z));
    if (weights)
      for (const BoneWeight& w : *weights)
        rig.weights.push_back(w);
    rig.weight_offsets.push_back(std::uint32_t(rig.weights.size()));
  }

  // Positions (their bits) to flattened vertices: open addressing in one array, sized for every
  // vertex of the node's meshes (a node-based map costs an allocation per vertex of a million).
  class WeldMap {
   public:
    using Key = std::array<std::uint32_t, 3>;
    explicit WeldMap(std::size_t vertices) {
      std::size_t capacity = 16;
      while (capacity < 2 * vertices)
        capacity *= 2;
      slots_.assign(capacity, Slot{{}, kNoIndex});
    }
    // The vertex at `key`, made `index` when there is none; true when it was made.
    std::pair<Index, bool> find_or_add(const Key& key, Index index) {
      const std::size_t mask = slots_.size() - 1;
      for (std::size_t i = hash(key) & mask;; i = (i + 1) & mask) {
        Slot& slot = slots_[i];
        if (slot.index == kNoIndex) {
          slot = Slot{key, index};
          return {index, true};
        }
        if (slot.key == key) return {slot.index, false};
      }
    }

   private:
    struct Slot {
      Key key;
      Index index;
    };
    static std::size_t hash(const Key& k) {
      std::uint64_t h = 0x9e3779b97f4a7c15ull;
      for (const std::uint32_t x : k) {
        h ^= x;
        h *= 0xff51afd7ed558ccdull;
        h ^= h >> 32;
      }
      return std::size_t(h);
    }
    std::vector<Slot> slots_;
  };

  Index weld(const aiVector3D& p, const glm::dmat4& to_world, WeldMap& welded, TriangleMesh& mesh,
             const std::string& mesh_name, unsigned v) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw InputError(name_, "mesh '" + mesh_name + "' vertex " + std::to_string(v),
                       "a coordinate is not a finite number");
    // Keyed on the mesh's own coordinates: one node's meshes share its transform, so equal
    // positions there are equal in the world. +0 and −0 are one position.
    std::array<std::uint32_t, 3> key;
    const float xyz[3] = {p.x == 0 ? 0.f : p.x, p.y == 0 ? 0.f : p.y, p.z == 0 ? 0.f : p.z};
    std::memcpy(key.data(), xyz, sizeof xyz);
    const auto [index, inserted] = welded.find_or_add(key, Index(mesh.positions.size()));
    if (!inserted) return index;
    const glm::dvec4 w = to_world * glm::dvec4(p.x, p.y, p.z, 1.0);
    const glm::dvec3 world = glm::dvec3(w) / (w.w != 0 ? w.w : 1.0);
    constexpr double kMax = std::numeric_limits<float>::max();
    for (int c = 0; c < 3; ++c)
      if (!(std::abs(world[c]) <= kMax))
        throw InputError(name_, "mesh '" + mesh_name + "' vertex " + std::to_string(v),
                         "the node transforms take it beyond the range of a float");
    if (mesh.positions.size() >= std::size_t(kNoIndex))
      throw InputError(name_, "", "more vertices than Glint can index");
    mesh.positions.push_back(glm::vec3(world));
    return index;
  }

  void summarise(LoadedMesh& out) {
    SceneContents& s = out.scene;
    std::unordered_map<std::string, bool> known_bone;
    for (unsigned m = 0; m < scene_.mNumMeshes; ++m) {
      const aiMesh* mesh = scene_.mMeshes[m];
      if (!mesh) continue;
      s.morph_targets += mesh->mNumAnimMeshes;
      for (unsigned b = 0; b < mesh->mNumBones; ++b) {
        if (!mesh->mBones[b]) continue;
        std::string bone(mesh->mBones[b]->mName.C_Str());
        if (known_bone.emplace(bone, true).second) s.bones.push_back(std::move(bone));
      }
    }
    for (unsigned a = 0; a < scene_.mNumAnimations; ++a) {
      const aiAnimation* animation = scene_.mAnimations[a];
      if (!animation) continue;
      AnimationClip clip;
      clip.name = or_numbered(animation->mName, "clip", a);
      clip.duration_ticks = animation->mDuration;
      clip.rate_from_file = animation->mTicksPerSecond > 0;
      clip.ticks_per_second =
          clip.rate_from_file ? animation->mTicksPerSecond : kDefaultTicksPerSecond;
      clip.bone_channels = animation->mNumChannels;
      clip.morph_channels = animation->mNumMorphMeshChannels;
      s.clips.push_back(std::move(clip));
      s.rig.clip_tracks.push_back(tracks_of(*animation));
      s.rig.clip_morph_tracks.push_back(morph_tracks_of(*animation, s.rig));
    }
    LoadReport& r = out.report;
    r.polygons_read = triangles_read_;
    r.degenerate_faces_removed = degenerate_;
    if (degenerate_ > 0)
      r.warnings.push_back(std::to_string(degenerate_)
                           + " degenerate triangles removed (repeated corners or no area)");
    if (skipped_meshes_ > 0)
      r.warnings.push_back(std::to_string(skipped_meshes_)
                           + " meshes of points or lines left out (the first: '" + first_skipped_
                           + "')");
    for (const AnimationClip& clip : s.clips)
      if (!clip.rate_from_file)
        r.warnings.push_back("clip '" + clip.name + "' gives no frame rate; "
                             + std::to_string(int(kDefaultTicksPerSecond))
                             + " frames per second assumed");
  }

  // The morph weights a clip keys, each channel naming the node (or the mesh) of a morph; a
  // channel naming none is left out.
  static std::vector<MorphTrack> morph_tracks_of(const aiAnimation& animation, const Rig& rig) {
    std::vector<MorphTrack> tracks;
    for (unsigned c = 0; c < animation.mNumMorphMeshChannels; ++c) {
      const aiMeshMorphAnim* channel = animation.mMorphMeshChannels[c];
      if (!channel) continue;
      const std::string name(channel->mName.C_Str());
      for (std::size_t m = 0; m < rig.morphs.size(); ++m) {
        if (rig.morphs[m].node != name && rig.morphs[m].mesh != name) continue;
        MorphTrack t;
        t.morph = int(m);
        const std::size_t targets = rig.morphs[m].deltas.size();
        for (unsigned k = 0; k < channel->mNumKeys; ++k) {
          const aiMeshMorphKey& key = channel->mKeys[k];
          std::vector<float> weights(targets, 0.f);
          for (unsigned i = 0; i < key.mNumValuesAndWeights; ++i)
            if (key.mValues[i] < targets && std::isfinite(key.mWeights[i]))
              weights[key.mValues[i]] = float(key.mWeights[i]);
          t.weights.push_back({key.mTime, std::move(weights)});
        }
        tracks.push_back(std::move(t));
      }
    }
    return tracks;
  }

  // The keys of the nodes a clip moves; a channel naming no node is left out.
  std::vector<NodeTrack> tracks_of(const aiAnimation& animation) const {
    std::vector<NodeTrack> tracks;
    for (unsigned c = 0; c < animation.mNumChannels; ++c) {
      const aiNodeAnim* channel = animation.mChannels[c];
      if (!channel) continue;
      const auto node = node_by_name_.find(std::string(channel->mNodeName.C_Str()));
      if (node == node_by_name_.end()) continue;
      NodeTrack t;
      t.node = node->second;
      for (unsigned k = 0; k < channel->mNumPositionKeys; ++k) {
        const aiVectorKey& key = channel->mPositionKeys[k];
        t.position.push_back({key.mTime, glm::dvec3(key.mValue.x, key.mValue.y, key.mValue.z)});
      }
      for (unsigned k = 0; k < channel->mNumScalingKeys; ++k) {
        const aiVectorKey& key = channel->mScalingKeys[k];
        t.scale.push_back({key.mTime, glm::dvec3(key.mValue.x, key.mValue.y, key.mValue.z)});
      }
      for (unsigned k = 0; k < channel->mNumRotationKeys; ++k) {
        const aiQuatKey& key = channel->mRotationKeys[k];
        t.rotation.push_back(
            {key.mTime, glm::dquat(key.mValue.w, key.mValue.x, key.mValue.y, key.mValue.z)});
      }
      tracks.push_back(std::move(t));
    }
    return tracks;
  }

  const aiScene& scene_;
  const std::string& name_;
  std::vector<const aiNode*> tree_;
  std::unordered_map<std::string, int> node_by_name_;
  std::vector<std::string> material_names_;
  std::size_t skipped_meshes_ = 0;
  std::string first_skipped_;
  std::size_t triangles_read_ = 0;
  std::size_t degenerate_ = 0;
};

LoadedMesh flatten(const aiScene* scene, const Assimp::Importer& importer,
                   const ConfinedFiles& files, MeshFormat format, const std::string& name,
                   std::string_view head, const ReaderErrors& errors) {
  if (!scene) {
    std::string reason = std::string("cannot be read as ") + to_string(format) + ": ";
    if (!files.refused().empty())
      reason += "it refers to '" + files.refused()
                + "', outside the model's folder; Glint reads only files in the model's folder";
    else
      reason += importer.GetErrorString();
    throw InputError(name, "", reason);
  }
  if (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)
    throw InputError(name, "", "the scene is incomplete (it holds no meshes)");
  LoadedMesh out;
  out.report.format = format;
  out.report.binary = binary_file(format, head);
  Flattener(*scene, name).run(out);
  for (std::string& w : errors.warnings(reader_name(format)))
    out.report.warnings.push_back(std::move(w));
  return out;
}

}  // namespace

bool is_scene_format(MeshFormat format) {
  return format == MeshFormat::Gltf || format == MeshFormat::Glb || format == MeshFormat::Fbx
         || format == MeshFormat::Collada || format == MeshFormat::B3d;
}

LoadedMesh import_scene(const std::filesystem::path& file, MeshFormat format) {
  const std::string name = file.string();
  std::error_code ec;
  const std::filesystem::path absolute = std::filesystem::weakly_canonical(file, ec);
  if (ec) throw InputError(name, "", "cannot resolve the path: " + ec.message());
  Assimp::Importer importer;
  configure(importer);
  auto* files = new ConfinedFiles(absolute.parent_path());
  importer.SetIOHandler(files);  // the importer owns and deletes it
  char head[32] = {};
  const ReaderErrors errors;
  if (Assimp::IOStream* in = files->Open(absolute.string().c_str(), "rb")) {
    in->Read(head, 1, sizeof head);
    files->Close(in);
  }
  const aiScene* scene = importer.ReadFile(absolute.string(), kSteps);
  return flatten(scene, importer, *files, format, name, std::string_view(head, sizeof head),
                 errors);
}

LoadedMesh import_scene_from_bytes(std::string_view bytes, MeshFormat format,
                                   const std::string& name) {
  if (bytes.empty()) throw InputError(name, "", "file is empty");
  Assimp::Importer importer;
  configure(importer);
  auto* files = new ConfinedFiles({});
  importer.SetIOHandler(files);
  const ReaderErrors errors;
  const aiScene* scene =
      importer.ReadFileFromMemory(bytes.data(), bytes.size(), kSteps, assimp_hint(format));
  return flatten(scene, importer, *files, format, name, bytes.substr(0, 32), errors);
}

}  // namespace glint::detail
