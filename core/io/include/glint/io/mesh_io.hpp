#pragma once
// Loading OBJ, OFF, PLY (ASCII and binary) and STL (ASCII and binary) meshes, and scenes:
// glTF 2.0 (.gltf, .glb), FBX, Collada (.dae) and B3D, flattened into one mesh with its parts.
//
// One parser per format reads the bytes once and checks everything as it goes (header claims
// against the file size, numbers within float range, index ranges, truncation); it produces a
// polygon soup, whose polygons are triangulated and degenerate triangles removed. Any problem
// throws glint::InputError naming the file, the place and the reason. Scenes are read by assimp,
// which may open only the files beside the model (a glTF's buffers), never one outside its folder.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "glint/character/scene_contents.hpp"
#include "glint/mesh/triangle_mesh.hpp"

namespace glint {

enum class MeshFormat { Obj, Off, Ply, Stl, Gltf, Glb, Fbx, Collada, B3d };

const char* to_string(MeshFormat format);
// The extensions Glint reads meshes from, lower case with the dot (matched in any case).
const std::vector<std::string>& mesh_file_extensions();
// The format for a file name's extension (case-insensitive); throws InputError when unknown.
MeshFormat mesh_format_for(const std::filesystem::path& file);

struct LoadReport {
  MeshFormat format = MeshFormat::Off;
  bool binary = false;
  std::size_t polygons_read = 0;          // faces as the file stores them (scenes: triangles)
  std::size_t polygons_triangulated = 0;  // of those, faces with more than three corners
  std::size_t degenerate_faces_removed = 0;
  std::vector<std::string> warnings;
};

struct LoadedMesh {
  TriangleMesh mesh;
  LoadReport report;
  SceneContents scene;  // parts, bones, clips: empty for the mesh formats
};

// Largest file the loader accepts; bigger files are refused before anything is read.
inline constexpr std::uintmax_t kMaxMeshFileBytes = std::uintmax_t{4} << 30;

// A mesh file of a numbered sequence (walk_0001.obj, walk_0002.obj, …) with one mesh in every
// file comes with its frames as one baked clip named for the sequence, one file a frame at
// kSequenceFramesPerSecond.
LoadedMesh load_mesh(const std::filesystem::path& file);
inline constexpr double kSequenceFramesPerSecond = 24.0;
// The same for bytes already in memory; `name` is used in error messages.
LoadedMesh load_mesh_from_bytes(std::string_view bytes, MeshFormat format, const std::string& name);

// Writes an ASCII OFF file atomically (temporary file, then rename).
void save_mesh_off(const TriangleMesh& mesh, const std::filesystem::path& file);
// Writes ASCII OFF, OBJ or PLY by the file's extension, atomically, with 9 significant digits
// (a float reads back exactly); throws InputError for another extension.
void save_mesh(const TriangleMesh& mesh, const std::filesystem::path& file);

}  // namespace glint
