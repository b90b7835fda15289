#include "document/texture_store.hpp"

#include <set>
#include <stdexcept>

#include "glint/highlights/builtin_id.hpp"
#include "glint/mesh/error.hpp"
#include "glint/render/highlight_textures.hpp"

namespace glint::ui {

bool TextureStore::outside_folder(const std::string& id) {
  const std::filesystem::path relative = std::filesystem::path(id).lexically_normal();
  return relative.empty() || relative.is_absolute() || *relative.begin() == "..";
}

bool TextureStore::is_builtin(const std::string& id) {
  return builtin_name(id).has_value();
}

void TextureStore::clear() {
  entries_.clear();
}

TextureStore::Entry& TextureStore::entry(const std::string& id) {
  Entry& e = entries_[id];
  if (!e.image && e.error.empty()) {
    try {
      if (is_builtin(id))
        e.image = std::make_unique<Image>(make_builtin_texture(*builtin_name(id)));
      else
        e.image = std::make_unique<Image>(read_highlight_texture(file_for(id)));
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

std::vector<FileInSet> TextureStore::files_to_save(const std::vector<std::string>& named,
                                                   std::vector<std::string>& missing) {
  std::vector<FileInSet> files;
  std::set<std::string> listed;
  auto add = [&](const std::string& id, const Image* image) {
    if (!listed.insert(id).second) return;
    const std::filesystem::path file = file_for(id);
    files.push_back({file, [image, name = file.string()](std::ostream& out) {
                       const std::string bytes = encode_png(*image, name);
                       out.write(bytes.data(), std::streamsize(bytes.size()));
                     }});
  };
  for (auto& [id, e] : entries_)
    if (e.unsaved && e.image && !is_builtin(id)) add(id, e.image.get());
  for (const std::string& id : named) {
    if (id.empty() || is_builtin(id) || listed.count(id)) continue;
    std::error_code ec;
    if (std::filesystem::is_regular_file(file_for(id), ec)) continue;
    const auto it = entries_.find(id);
    if (it != entries_.end() && it->second.image)
      add(id, it->second.image.get());
    else
      missing.push_back(file_for(id).string());
  }
  return files;
}

void TextureStore::mark_saved() {
  for (auto& [id, e] : entries_)
    e.unsaved = false;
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
