#include "document/texture_store.hpp"

#include <stdexcept>

#include "glint/geometry/error.hpp"
#include "glint/render/highlight_textures.hpp"

namespace glint::ui {

namespace {
constexpr const char* kBuiltinPrefix = "builtin:";
}

bool TextureStore::is_builtin(const std::string& id) {
  return id.rfind(kBuiltinPrefix, 0) == 0;
}

void TextureStore::clear() {
  entries_.clear();
}

TextureStore::Entry& TextureStore::entry(const std::string& id) {
  Entry& e = entries_[id];
  if (!e.image && e.error.empty()) {
    try {
      if (is_builtin(id))
        e.image = std::make_unique<Image>(
            make_builtin_texture(id.substr(std::string(kBuiltinPrefix).size())));
      else
        e.image = std::make_unique<Image>(read_png(file_for(id)));
      e.version = ++next_version_;
    } catch (const InputError& error) {
      e.error = error.file() + ": " + error.detail();
    } catch (const std::invalid_argument&) {
      e.error = id + ": no built-in texture of that name";
    }
  }
  return e;
}

const Image* TextureStore::find(const std::string& id) {
  if (id.empty()) return nullptr;
  return entry(id).image.get();
}

std::string TextureStore::error(const std::string& id) const {
  const auto it = entries_.find(id);
  return it == entries_.end() ? std::string() : it->second.error;
}

std::uint64_t TextureStore::version(const std::string& id) const {
  const auto it = entries_.find(id);
  return it == entries_.end() ? 0 : it->second.version;
}

void TextureStore::put(const std::string& id, Image image, bool unsaved) {
  Entry& e = entries_[id];
  if (e.image)
    *e.image = std::move(image);  // keeps the address the renderer holds
  else
    e.image = std::make_unique<Image>(std::move(image));
  e.error.clear();
  e.unsaved = unsaved;
  e.version = ++next_version_;
}

Image* TextureStore::editable(const std::string& id) {
  if (id.empty() || is_builtin(id)) return nullptr;
  return entry(id).image.get();
}

void TextureStore::touched(const std::string& id) {
  Entry& e = entries_[id];
  e.unsaved = true;
  e.version = ++next_version_;
}

bool TextureStore::unsaved(const std::string& id) const {
  const auto it = entries_.find(id);
  return it != entries_.end() && it->second.unsaved;
}

bool TextureStore::any_unsaved() const {
  for (const auto& [id, e] : entries_)
    if (e.unsaved && e.image) return true;
  return false;
}

void TextureStore::save_unsaved() {
  for (auto& [id, e] : entries_) {
    if (!e.unsaved || !e.image || is_builtin(id)) continue;
    const std::filesystem::path file = file_for(id);
    std::error_code ec;
    std::filesystem::create_directories(file.parent_path(), ec);
    if (ec)
      throw InputError(file.parent_path().string(), "",
                       "cannot create the folder: " + ec.message());
    write_png(*e.image, file);
    e.unsaved = false;
  }
}

std::string TextureStore::new_painted_id(const std::string& stem, const std::string& name) const {
  for (int n = 1;; ++n) {
    const std::string id = stem + ".textures/" + name + "-" + std::to_string(n) + ".png";
    if (!entries_.count(id) && !std::filesystem::exists(file_for(id))) return id;
  }
}

std::string TextureStore::id_for_file(const std::filesystem::path& file) const {
  std::error_code ec;
  const std::filesystem::path absolute = std::filesystem::absolute(file, ec);
  std::filesystem::path relative =
      absolute.lexically_relative(std::filesystem::absolute(base_dir_, ec));
  if (relative.empty()) relative = absolute;
  return relative.generic_string();
}

}  // namespace glint::ui
