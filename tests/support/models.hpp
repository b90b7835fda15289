#pragma once
// Paths of the third-party test models (fetched by scripts/fetch-models.sh) and the project's
// own test data.

#include <filesystem>
#include <string>
#include <vector>

namespace glint::test {

// Path of a cached model, e.g. model_path("cgal/bear.off"). Fails the test (with the command
// that fetches it) when the file is missing.
std::filesystem::path model_path(const std::string& relative);
std::filesystem::path test_data_path(const std::string& relative);

// A new empty folder in the temp folder for the running test alone: named for the test and the
// process, since CTest runs the tests of one executable in parallel processes.
std::filesystem::path scratch_folder(const std::string& tag);

// Closed real models used across tests (name relative to the model cache).
const std::vector<std::string>& real_models();

// A test name for a model path parameter: its file stem with every other character than letters
// and digits turned into '_' (for INSTANTIATE_TEST_SUITE_P).
std::string model_test_name(const std::string& relative);

}  // namespace glint::test
