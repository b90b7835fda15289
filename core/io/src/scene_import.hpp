#pragma once
// Scene files — glTF 2.0 (.gltf with its buffers, .glb), FBX (binary and ASCII), Collada (.dae)
// and B3D — read through assimp and flattened into one triangle mesh in world space: every node's
// transform applied, every instance of a mesh placed, vertices that one node's meshes share by
// position welded (exporters split them wherever the UVs or the material change), and for every
// face the part it came from. Points and lines are left out (and counted).
//
// Assimp opens the files a scene refers to (a glTF's buffers) through a file system confined to
// the model's folder: a reference outside it is refused, named in the error, and never read.

#include <filesystem>
#include <string>
#include <string_view>

#include "glint/io/mesh_io.hpp"

namespace glint::detail {

bool is_scene_format(MeshFormat format);

LoadedMesh import_scene(const std::filesystem::path& file, MeshFormat format);
// From bytes already in memory: nothing else is opened (a glTF whose buffers are separate files
// cannot be read this way).
LoadedMesh import_scene_from_bytes(std::string_view bytes, MeshFormat format,
                                   const std::string& name);

}  // namespace glint::detail
