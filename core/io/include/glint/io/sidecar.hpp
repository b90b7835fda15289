#pragma once
// The sidecar file `<model>.glint.json` (docs/sidecar.md, docs/sidecar.schema.json): UTF-8 JSON,
// "format": "glint-highlights", "version": 2, keys in a stable order so diffs stay readable.
// Written atomically. Reading validates every field and throws InputError naming the file, the
// JSON pointer of the bad field and the reason; a newer version is refused, not guessed at.
// Version 1 files (no timeline, layer ids or keys) are read as version 2 with the default
// timeline, layer ids 1, 2, … and no keys; saving writes version 2.

#include <cstddef>
#include <filesystem>
#include <string>

#include "glint/highlights/highlight_document.hpp"

namespace glint {

inline constexpr int kSidecarVersion = 2;
inline constexpr const char* kSidecarFormat = "glint-highlights";

// Limits a sidecar must stay within (docs/sidecar.md); beyond them it is refused.
inline constexpr std::size_t kSidecarMaxBytes = std::size_t{64} << 20;
inline constexpr std::size_t kSidecarMaxLayers = 64;
inline constexpr std::size_t kSidecarMaxRegionFaces = std::size_t{1} << 22;
inline constexpr std::size_t kSidecarMaxString = 256;   // names, ramp, hash
inline constexpr std::size_t kSidecarMaxKeys = 200000;  // over all channels
inline constexpr std::size_t kSidecarMaxPath = 4096;    // model and texture files

// `<model>.glint.json` beside the model.
std::filesystem::path sidecar_path_for(const std::filesystem::path& model);

std::string sidecar_to_json(const HighlightDocument& document);
HighlightDocument sidecar_from_json(const std::string& text, const std::string& name);

void save_sidecar(const HighlightDocument& document, const std::filesystem::path& file);
// Completes an interrupted save of this document set first (file_set.hpp).
HighlightDocument load_sidecar(const std::filesystem::path& file);

}  // namespace glint
