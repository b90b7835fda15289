#include "glint/io/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <random>
#include <string>
#include <unistd.h>

#include "glint/mesh/error.hpp"

#include "file_steps.hpp"

namespace glint {

namespace detail {

namespace {

bool sync_path(const std::filesystem::path& path, int flags) {
  const int fd = ::open(path.c_str(), flags);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  ::close(fd);
  return ok;
}

constexpr const char* kTemporaryMark = ".tmp-";

}  // namespace

std::filesystem::path temporary_beside(const std::filesystem::path& file) {
  std::random_device device;
  const auto tag = std::to_string(::getpid()) + "-" + std::to_string(device() & 0xffffff);
  return file.parent_path() / ("." + file.filename().string() + kTemporaryMark + tag);
}

bool is_temporary_for(const std::string& name, const std::string& target_name) {
  const std::string prefix = "." + target_name + kTemporaryMark;
  return name.size() > prefix.size() && name.compare(0, prefix.size(), prefix) == 0
         && name.find('/') == std::string::npos;
}

std::filesystem::path write_temporary(const std::filesystem::path& file,
                                      const std::function<void(std::ostream&)>& write) {
  const std::string name = file.string();
  const std::filesystem::path temp = temporary_beside(file);
  auto fail = [&](const std::string& reason) {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    throw InputError(name, "", reason);
  };
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) fail(std::string("cannot be written: ") + std::strerror(errno));
    try {
      write(out);
    } catch (...) {
      out.close();
      std::error_code ignored;
      std::filesystem::remove(temp, ignored);
      throw;
    }
    out.flush();
    if (!out) fail("writing failed (disk full?)");
    out.close();
    if (out.fail()) fail("writing failed (disk full?)");
  }
  if (!sync_path(temp, O_RDONLY)) fail(std::string("cannot be flushed: ") + std::strerror(errno));
  return temp;
}

void sync_folder(const std::filesystem::path& folder) {
  sync_path(folder.empty() ? std::filesystem::path(".") : folder, O_RDONLY | O_DIRECTORY);
}

}  // namespace detail

void write_file_atomically(const std::filesystem::path& file,
                           const std::function<void(std::ostream&)>& write) {
  const std::filesystem::path temp = detail::write_temporary(file, write);
  std::error_code ec;
  std::filesystem::rename(temp, file, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    throw InputError(file.string(), "", "cannot replace the file: " + ec.message());
  }
  detail::sync_folder(file.parent_path());  // best effort: the rename itself is already atomic
}

}  // namespace glint
