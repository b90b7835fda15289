#include "models.hpp"

#include <cctype>
#include <unistd.h>

#include <gtest/gtest.h>

namespace glint::test {

std::filesystem::path model_path(const std::string& relative) {
  const std::filesystem::path path = std::filesystem::path(GLINT_MODELS_DIR) / relative;
  if (!std::filesystem::exists(path))
    ADD_FAILURE() << "test model " << path << " is missing: run scripts/fetch-models.sh";
  return path;
}

std::filesystem::path test_data_path(const std::string& relative) {
  return std::filesystem::path(GLINT_TEST_DATA_DIR) / relative;
}

const std::vector<std::string>& real_models() {
  static const std::vector<std::string> models = {
      "cgal/bear.off",    "cgal/cow.off",      "cgal/armadillo.off",       "cgal/bunny00.off",
      "cgal/man.off",     "cgal/elephant.off", "cgal/mannequin-devil.off", "cgal/pig.stl",
      "glmark2/bunny.obj"};
  return models;
}

std::string model_test_name(const std::string& relative) {
  std::string name = std::filesystem::path(relative).stem().string();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

std::filesystem::path scratch_folder(const std::string& tag) {
  const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = "glint-" + tag;
  if (test) name += std::string("-") + test->test_suite_name() + "." + test->name();
  name += "-" + std::to_string(::getpid());
  for (char& c : name)
    if (c == '/') c = '_';  // parameterised tests' names
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace glint::test
