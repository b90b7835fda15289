#include "glint/io/file_set.hpp"

#include <fstream>
#include <set>
#include <sstream>

#include "glint/io/atomic_file.hpp"
#include "glint/mesh/error.hpp"

#include "file_steps.hpp"

namespace glint {

namespace {

namespace fs = std::filesystem;

constexpr const char* kJournalHeader = "glint-file-set 1";

bool escapes(const fs::path& relative) {
  return relative.empty() || relative.is_absolute() || *relative.begin() == "..";
}

// Creates the missing folders above `file`, recording each one it created (outermost first).
void create_folders_for(const fs::path& file, std::vector<fs::path>& created) {
  std::vector<fs::path> missing;
  std::error_code ec;
  for (fs::path p = file.parent_path(); !p.empty() && !fs::exists(p, ec); p = p.parent_path())
    missing.push_back(p);
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    if (!fs::create_directory(*it, ec) && ec)
      throw InputError(it->string(), "", "cannot create the folder: " + ec.message());
    created.push_back(*it);
  }
}

struct Rename {
  fs::path temp;
  fs::path target;
};

void rename_all(const std::vector<Rename>& renames, const FileSetObserver& observe) {
  std::set<fs::path> folders;
  for (std::size_t i = 0; i < renames.size(); ++i) {
    std::error_code ec;
    fs::rename(renames[i].temp, renames[i].target, ec);
    if (ec)
      throw InputError(renames[i].target.string(), "",
                       "cannot replace the file: " + ec.message()
                           + " (the save is completed when the document is opened again)");
    folders.insert(renames[i].target.parent_path());
    if (observe) observe("renamed " + std::to_string(i));
  }
  for (const fs::path& folder : folders)
    detail::sync_folder(folder);
}

}  // namespace

fs::path file_set_journal(const fs::path& last_file) {
  return last_file.parent_path() / ("." + last_file.filename().string() + ".saving");
}

void write_file_set(const std::vector<FileInSet>& files, const FileSetObserver& observe) {
  if (files.empty()) return;
  const fs::path folder = files.back().file.parent_path();
  std::error_code ec;
  for (const FileInSet& f : files) {
    if (escapes(f.file.lexically_relative(folder)))
      throw InputError(f.file.string(), "",
                       "a file of the set lies outside " + folder.string() + ", the set's folder");
    if (fs::is_directory(f.file, ec))
      throw InputError(f.file.string(), "", "is a folder; a file cannot be saved there");
  }

  std::vector<fs::path> created;
  std::vector<Rename> renames;
  auto undo = [&] {
    std::error_code ignored;
    for (const Rename& r : renames)
      fs::remove(r.temp, ignored);
    for (auto it = created.rbegin(); it != created.rend(); ++it)
      fs::remove(*it, ignored);
  };
  const fs::path journal = file_set_journal(files.back().file);
  try {
    for (const FileInSet& f : files) {
      create_folders_for(f.file, created);
      renames.push_back({detail::write_temporary(f.file, f.write), f.file});
    }
    if (observe) observe("written");
    write_file_atomically(journal, [&](std::ostream& out) {
      out << kJournalHeader << '\n';
      for (const Rename& r : renames)
        out << r.temp.lexically_relative(folder).generic_string() << '\t'
            << r.target.lexically_relative(folder).generic_string() << '\n';
    });
  } catch (...) {
    undo();
    throw;
  }
  if (observe) observe("committed");
  rename_all(renames, observe);
  fs::remove(journal, ec);
  detail::sync_folder(folder);
}

bool complete_interrupted_save(const fs::path& last_file) {
  const fs::path journal = file_set_journal(last_file);
  std::error_code ec;
  if (!fs::is_regular_file(fs::symlink_status(journal, ec))) return false;
  const std::string name = journal.string();
  std::ifstream in(journal, std::ios::binary);
  std::string line;
  if (!std::getline(in, line) || line != kJournalHeader)
    throw InputError(name, "line 1", "not a Glint save journal");
  const fs::path folder = last_file.parent_path();
  const fs::path root = fs::weakly_canonical(fs::absolute(folder, ec), ec);
  std::vector<Rename> renames;
  for (int number = 2; std::getline(in, line); ++number) {
    const std::string where = "line " + std::to_string(number);
    const auto tab = line.find('\t');
    if (tab == std::string::npos)
      throw InputError(name, where, "expected a temporary and a target");
    const fs::path temp = fs::path(line.substr(0, tab)).lexically_normal();
    const fs::path target = fs::path(line.substr(tab + 1)).lexically_normal();
    if (escapes(temp) || escapes(target) || temp.parent_path() != target.parent_path()
        || !detail::is_temporary_for(temp.filename().string(), target.filename().string()))
      throw InputError(name, where,
                       "names a file outside the document's folder or not a temporary beside "
                       "its target");
    const fs::path real_parent = fs::weakly_canonical(folder / target.parent_path(), ec);
    if (escapes(real_parent.lexically_relative(root)))
      throw InputError(name, where, "leads outside the document's folder");
    renames.push_back({folder / temp, folder / target});
  }
  if (renames.empty() || renames.back().target.filename() != last_file.filename())
    throw InputError(name, "", "incomplete journal: the document file is not its last entry");
  std::vector<Rename> pending;
  for (const Rename& r : renames)
    if (fs::is_regular_file(fs::symlink_status(r.temp, ec))) pending.push_back(r);
  rename_all(pending, {});
  fs::remove(journal, ec);
  detail::sync_folder(folder);
  return true;
}

}  // namespace glint
