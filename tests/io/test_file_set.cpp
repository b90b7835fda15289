// A document set (a sidecar and its textures) appears whole or not at all: faults are real ones
// made in a child process — a full disk (a file-size limit), a folder the user may not write, a
// target that is a folder, and the process killed after each step of the save.
#include <csignal>
#include <fstream>
#include <map>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "glint/io/file_set.hpp"
#include "glint/io/sidecar.hpp"
#include "glint/mesh/error.hpp"

namespace glint {
namespace {

namespace fs = std::filesystem;
using Contents = std::map<std::string, std::string>;  // path below the folder → bytes

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// Every file below `folder`, hidden ones (temporaries, journals) included.
Contents on_disk(const fs::path& folder) {
  Contents files;
  for (const auto& e : fs::recursive_directory_iterator(folder))
    if (e.is_regular_file()) files[e.path().lexically_relative(folder).generic_string()] = slurp(e);
  return files;
}

std::vector<FileInSet> set_of(const fs::path& folder, const Contents& contents) {
  std::vector<FileInSet> files;
  for (const auto& [name, bytes] : contents)
    if (name != "doc.glint.json")
      files.push_back({folder / name, [b = bytes](std::ostream& out) { out << b; }});
  files.push_back({folder / "doc.glint.json",
                   [b = contents.at("doc.glint.json")](std::ostream& out) { out << b; }});
  return files;
}

fs::path fresh_folder(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / ("glint-file-set-" + name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

// Runs `body` in a child process; returns its exit status (-signal when killed).
int in_child(const std::function<int()>& body) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    int code = 99;
    try {
      code = body();
    } catch (...) {
      code = 98;
    }
    ::_exit(code);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

// The previous set, exactly, and no folder the failed save created; then the folder is removed.
void expect_only_the_previous_set(const fs::path& folder);

// The first set (v1) and its replacement (v2), which adds a texture in a new folder.
const Contents kOld = {{"doc.textures/a.png", "old texture a"}, {"doc.glint.json", "old sidecar"}};
const Contents kNew = {{"doc.textures/a.png", "new texture a"},
                       {"doc.textures/b.png", std::string(20000, 'b')},
                       {"more/c.png", "new texture c in a folder that did not exist"},
                       {"doc.glint.json", "new sidecar"}};

void expect_only_the_previous_set(const fs::path& folder) {
  EXPECT_EQ(on_disk(folder), kOld);
  EXPECT_FALSE(fs::exists(folder / "more"));
  fs::remove_all(folder);
}

TEST(FileSet, WritesTheWholeSetAndLeavesNothingElse) {
  const fs::path folder = fresh_folder("whole");
  write_file_set(set_of(folder, kOld));
  EXPECT_EQ(on_disk(folder), kOld);
  write_file_set(set_of(folder, kNew));
  Contents expected = kNew;
  EXPECT_EQ(on_disk(folder), expected);  // no temporaries, no journal
  fs::remove_all(folder);
}

TEST(FileSet, AFailingWriterLeavesThePreviousSetAndNoNewFolder) {
  const fs::path folder = fresh_folder("failing");
  write_file_set(set_of(folder, kOld));
  std::vector<FileInSet> files = set_of(folder, kNew);
  files[2].write = [](std::ostream& out) {
    out << "half";
    throw InputError("c.png", "", "cannot encode");
  };
  EXPECT_THROW(write_file_set(files), InputError);
  expect_only_the_previous_set(folder);
}

TEST(FileSet, AFullDiskLeavesThePreviousSet) {
  const fs::path folder = fresh_folder("full");
  write_file_set(set_of(folder, kOld));
  // A file-size limit of 10 kB makes the 20 kB texture's write fail the way a full disk does.
  const int status = in_child([&] {
    ::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{10000, 10000};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    try {
      write_file_set(set_of(folder, kNew));
    } catch (const InputError& e) {
      return e.file() == (folder / "doc.textures/b.png").string() ? 0 : 2;
    }
    return 1;
  });
  EXPECT_EQ(status, 0) << "1: the save succeeded, 2: the error names another file";
  expect_only_the_previous_set(folder);
}

TEST(FileSet, AFolderTheUserMayNotWriteLeavesThePreviousSet) {
  const fs::path folder = fresh_folder("denied");
  write_file_set(set_of(folder, kOld));
  fs::permissions(folder / "doc.textures", fs::perms::owner_read | fs::perms::owner_exec
                                               | fs::perms::group_read | fs::perms::group_exec
                                               | fs::perms::others_read | fs::perms::others_exec);
  fs::permissions(folder, fs::perms::all);
  const int status = in_child([&] {
    // Permissions do not bind the superuser: the save runs as an ordinary user.
    if (::geteuid() == 0 && ::setuid(65534) != 0) return 3;
    try {
      write_file_set(set_of(folder, kNew));
    } catch (const InputError& e) {
      return std::string(e.detail()).find("ermission") != std::string::npos ? 0 : 2;
    }
    return 1;
  });
  EXPECT_EQ(status, 0) << "1: the save succeeded, 2: the reason is not the permission";
  fs::permissions(folder / "doc.textures", fs::perms::all);
  expect_only_the_previous_set(folder);
}

TEST(FileSet, ATargetThatIsAFolderIsRefusedBeforeAnythingIsWritten) {
  const fs::path folder = fresh_folder("target-folder");
  write_file_set(set_of(folder, kOld));
  fs::create_directories(folder / "doc.textures/b.png");
  try {
    write_file_set(set_of(folder, kNew));
    ADD_FAILURE() << "a folder was replaced";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), (folder / "doc.textures/b.png").string());
    EXPECT_NE(std::string(e.detail()).find("folder"), std::string::npos);
  }
  EXPECT_EQ(on_disk(folder), kOld);
  fs::remove_all(folder);
}

// The process killed after every step: what a reader then sees (load_sidecar completes a
// committed save) is the whole old set or the whole new one, never a mixture.
TEST(FileSet, AProcessKilledAtAnyStepLeavesOneWholeSet) {
  const std::vector<std::string> steps = {"written",   "committed", "renamed 0",
                                          "renamed 1", "renamed 2", "renamed 3"};
  for (const std::string& stop : steps) {
    SCOPED_TRACE("killed after " + stop);
    const fs::path folder = fresh_folder("killed");
    write_file_set(set_of(folder, kOld));
    const int status = in_child([&] {
      write_file_set(set_of(folder, kNew), [&](const std::string& step) {
        if (step == stop) ::kill(::getpid(), SIGKILL);
      });
      return 0;
    });
    EXPECT_EQ(status, -SIGKILL);
    const bool committed = stop != "written";
    EXPECT_EQ(complete_interrupted_save(folder / "doc.glint.json"), committed);
    Contents seen = on_disk(folder);
    // Temporaries of a save killed before its commit are hidden leftovers, not part of any set.
    for (auto it = seen.begin(); it != seen.end();)
      it = it->first.find("/.") != std::string::npos || it->first[0] == '.' ? seen.erase(it)
                                                                            : std::next(it);
    EXPECT_EQ(seen, committed ? kNew : kOld);
    fs::remove_all(folder);
  }
}

TEST(FileSet, LoadingTheSidecarCompletesACommittedSave) {
  const fs::path folder = fresh_folder("load");
  HighlightDocument first, second;
  first.model_file = "first.off";
  second.model_file = "second.off";
  auto sidecar_set = [&](const HighlightDocument& d) {
    const std::string text = sidecar_to_json(d);
    return std::vector<FileInSet>{
        {folder / "doc.textures/t.png", [](std::ostream& o) { o << 1; }},
        {folder / "doc.glint.json", [text](std::ostream& o) { o << text; }}};
  };
  write_file_set(sidecar_set(first));
  const int status = in_child([&] {
    write_file_set(sidecar_set(second), [](const std::string& step) {
      if (step == "renamed 0") ::kill(::getpid(), SIGKILL);
    });
    return 0;
  });
  ASSERT_EQ(status, -SIGKILL);
  EXPECT_EQ(load_sidecar(folder / "doc.glint.json").model_file, "second.off");
  EXPECT_FALSE(fs::exists(file_set_journal(folder / "doc.glint.json")));
  fs::remove_all(folder);
}

// A journal received with someone else's files never makes Glint rename anything outside the
// document's folder, nor anything that is not a temporary beside its target.
TEST(FileSet, AJournalLeadingOutsideTheFolderIsRefusedAndLeftAlone) {
  const fs::path folder = fresh_folder("hostile");
  const fs::path outside = fresh_folder("hostile-outside");
  std::ofstream(outside / ".victim.tmp-1") << "attacker";
  std::ofstream(outside / "victim") << "precious";
  std::ofstream(folder / "notes.txt") << "precious";
  for (const std::string& entry :
       {std::string("../glint-file-set-hostile-outside/.victim.tmp-1\t"
                    "../glint-file-set-hostile-outside/victim"),
        (outside / ".victim.tmp-1").string() + "\t" + (outside / "victim").string(),
        std::string("notes.txt\tdoc.glint.json")}) {
    SCOPED_TRACE(entry);
    std::ofstream(file_set_journal(folder / "doc.glint.json")) << "glint-file-set 1\n"
                                                               << entry << "\n";
    EXPECT_THROW(complete_interrupted_save(folder / "doc.glint.json"), InputError);
    EXPECT_EQ(slurp(outside / "victim"), "precious");
    EXPECT_EQ(slurp(folder / "notes.txt"), "precious");
  }
  fs::remove_all(folder);
  fs::remove_all(outside);
}

}  // namespace
}  // namespace glint
