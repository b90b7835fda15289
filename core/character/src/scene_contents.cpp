#include "glint/character/scene_contents.hpp"

namespace glint {

std::vector<std::uint32_t> faces_named(const SceneContents& scene, const std::string& name) {
  std::vector<bool> matches(scene.parts.size());
  for (std::size_t p = 0; p < scene.parts.size(); ++p) {
    const ScenePart& part = scene.parts[p];
    matches[p] = part.mesh == name || part.material == name || part.node == name;
  }
  std::vector<std::uint32_t> faces;
  for (std::size_t f = 0; f < scene.face_part.size(); ++f)
    if (scene.face_part[f] < matches.size() && matches[scene.face_part[f]])
      faces.push_back(std::uint32_t(f));
  return faces;
}

}  // namespace glint
