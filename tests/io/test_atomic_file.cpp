#include <fstream>

#include <gtest/gtest.h>

#include "glint/io/atomic_file.hpp"
#include "glint/mesh/error.hpp"

namespace glint {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(AtomicFile, ReplacesTheFileWhole) {
  const auto file = std::filesystem::temp_directory_path() / "glint-atomic.txt";
  write_file_atomically(file, [](std::ostream& out) { out << "first"; });
  write_file_atomically(file, [](std::ostream& out) { out << "second"; });
  EXPECT_EQ(slurp(file), "second");
  std::filesystem::remove(file);
}

TEST(AtomicFile, AFailingWriterLeavesTheOldFileAndNoTemporary) {
  const auto folder = std::filesystem::temp_directory_path() / "glint-atomic-folder";
  std::filesystem::create_directories(folder);
  const auto file = folder / "keys.json";
  write_file_atomically(file, [](std::ostream& out) { out << "good"; });
  EXPECT_THROW(write_file_atomically(file,
                                     [](std::ostream& out) {
                                       out << "half";
                                       throw std::runtime_error("crash while writing");
                                     }),
               std::runtime_error);
  EXPECT_EQ(slurp(file), "good");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(folder), {}), 1);
  std::filesystem::remove_all(folder);
}

TEST(AtomicFile, UnwritableFolderIsAnInputError) {
  EXPECT_THROW(
      write_file_atomically("/nonexistent-folder/x.txt", [](std::ostream& out) { out << 1; }),
      InputError);
}

}  // namespace
}  // namespace glint
