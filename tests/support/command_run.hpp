#pragma once
// Runs a command line as a user runs it, for the tests of the `glint` executable: what it wrote
// to stdout and stderr, and its exit status.

#include <filesystem>
#include <string>

namespace glint::test {

struct CommandRun {
  int status = -1;  // exit status; -1 when killed by a signal
  std::string out, err;
};

// `command` runs through the shell; stderr goes through `err_file` (one per process: CTest runs
// tests in parallel), which is removed afterwards.
CommandRun run_command(const std::string& command, const std::filesystem::path& err_file);

}  // namespace glint::test
