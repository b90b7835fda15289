#pragma once
// The highlight textures a document uses, by the id its layers name: "builtin:NAME" (drawn on
// demand) or a PNG path relative to the sidecar's folder. Painted and edited textures stay in
// memory, marked unsaved, until the document is saved with the sidecar as one set (file_set.hpp).
// Images live at stable addresses (the renderer keeps pointers) and carry a version that is
// bumped on every edit, so the renderer re-uploads exactly when something changed.

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "glint/io/file_set.hpp"
#include "glint/render/image.hpp"

namespace glint::ui {

class TextureStore {
 public:
  void set_base_dir(const std::filesystem::path& dir) { base_dir_ = dir; }
  const std::filesystem::path& base_dir() const { return base_dir_; }
  void clear();

  // The image for an id, loading it on first use; null when it cannot be loaded (error() then
  // says why, naming the file).
  const Image* find(const std::string& id);
  std::string error(const std::string& id) const;
  std::uint64_t version(const std::string& id) const;
  std::filesystem::path file_for(const std::string& id) const { return base_dir_ / id; }
  static bool is_builtin(const std::string& id);
  // An id that names a file outside the document's folder (imported from elsewhere): absolute,
  // or leading up out of the folder.
  static bool outside_folder(const std::string& id);

  // Adds or replaces an image held in memory (painted, imported); `unsaved` marks it for the next
  // save.
  void put(const std::string& id, Image image, bool unsaved);
  // For painting in place: the image, or null. Call touched() after each change.
  Image* editable(const std::string& id);
  void touched(const std::string& id);
  bool unsaved(const std::string& id) const;
  bool any_unsaved() const;
  // What a save writes so that every texture of `named` is on disk with its current pixels:
  // each unsaved image, and each named texture whose file has vanished while Studio holds its
  // pixels (its folder deleted under a running session). A named file that is missing and was
  // never held (missing when the document was opened) cannot be written: it is listed in
  // `missing`. Nothing is written here; the images stay unsaved until mark_saved().
  std::vector<FileInSet> files_to_save(const std::vector<std::string>& named,
                                       std::vector<std::string>& missing);
  // After a successful save: every image held is the one on disk.
  void mark_saved();
  // A fresh id for a painted texture of the document `stem` (`<stem>.textures/<name>-N.png`).
  std::string new_painted_id(const std::string& stem, const std::string& name) const;
  // The id a PNG file gets (its path relative to the base folder, '/'-separated).
  std::string id_for_file(const std::filesystem::path& file) const;

 private:
  struct Entry {
    std::unique_ptr<Image> image;
    std::uint64_t version = 1;
    bool unsaved = false;
    std::string error;
  };
  Entry& entry(const std::string& id);

  std::filesystem::path base_dir_;
  std::map<std::string, Entry> entries_;
  std::uint64_t next_version_ = 1;
};

}  // namespace glint::ui
