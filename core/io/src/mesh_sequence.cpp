#include "mesh_sequence.hpp"

#include <algorithm>
#include <map>
#include <system_error>

namespace glint::detail {

namespace {

struct Numbered {
  std::string prefix;  // everything before the number
  std::size_t digits = 0;
  long long number = -1;
};

// A stem that ends in digits: "walk_0007" → ("walk_", 4, 7).
Numbered split_number(const std::string& stem) {
  std::size_t first = stem.size();
  while (first > 0 && stem[first - 1] >= '0' && stem[first - 1] <= '9')
    --first;
  const std::size_t digits = stem.size() - first;
  if (digits == 0 || digits > 9) return {};
  return {stem.substr(0, first), digits, std::stoll(stem.substr(first))};
}

std::string clip_name(std::string prefix) {
  while (!prefix.empty()
         && (prefix.back() == '_' || prefix.back() == '.' || prefix.back() == '-'
             || prefix.back() == ' '))
    prefix.pop_back();
  return prefix.empty() ? "sequence" : prefix;
}

}  // namespace

MeshSequence find_mesh_sequence(const std::filesystem::path& file) {
  MeshSequence sequence;
  sequence.files = {file};
  const Numbered self = split_number(file.stem().string());
  if (self.number < 0) return sequence;
  const std::filesystem::path folder = file.has_parent_path() ? file.parent_path() : ".";
  std::map<long long, std::filesystem::path> siblings;
  std::error_code ec;
  for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end;
       it.increment(ec)) {
    const std::filesystem::path& p = it->path();
    if (p.extension() != file.extension()) continue;
    const Numbered n = split_number(p.stem().string());
    if (n.number < 0 || n.prefix != self.prefix || n.digits != self.digits) continue;
    std::error_code type_error;
    if (!it->is_regular_file(type_error)) continue;  // a link or a folder is not a frame
    siblings.emplace(n.number, folder / p.filename());
  }
  // The run of consecutive numbers around the opened one.
  long long first = self.number, last = self.number;
  while (siblings.count(first - 1))
    --first;
  while (siblings.count(last + 1))
    ++last;
  if (last == first || !siblings.count(self.number)) return sequence;
  sequence.files.clear();
  for (long long n = first; n <= last; ++n)
    sequence.files.push_back(siblings.at(n));
  sequence.opened = std::size_t(self.number - first);
  sequence.files[sequence.opened] = file;  // as the caller named it
  sequence.clip = clip_name(self.prefix);
  return sequence;
}

}  // namespace glint::detail
