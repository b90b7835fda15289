#pragma once
// The built-in highlight textures: crisp white shapes in the alpha channel, drawn from signed
// distance functions with one pixel of anti-aliasing, so every size is sharp. The same code
// writes the PNGs in resources/textures (tools/make_highlight_textures) and serves
// `--texture builtin:NAME` at run time.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "glint/render/image.hpp"

namespace glint {

const std::vector<std::string>& builtin_texture_names();
bool is_builtin_texture(std::string_view name);
// Throws std::invalid_argument for an unknown name.
Image make_builtin_texture(std::string_view name, int size = 256);

// A highlight texture from a PNG file. Coverage is the alpha channel; a file without one (a
// grey or RGB image) takes its coverage from its luminance (Rec. 709 weights), so a white shape on
// black is that shape, not an opaque square.
Image read_highlight_texture(const std::filesystem::path& file);

}  // namespace glint
