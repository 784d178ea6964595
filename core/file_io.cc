#include "core/file_io.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace grove::core {
namespace fs = std::filesystem;

namespace {

std::string ErrnoText() {
  return std::strerror(errno);
}

}  // namespace

void WriteFileAtomic(const fs::path& path, std::string_view bytes) {
  std::error_code ec;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  const fs::path temp = path.string() + ".tmp-" + std::to_string(::getpid());
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw RuntimeError(path.string() + ": cannot create: " + ErrnoText());
  size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string why = ErrnoText();
      ::close(fd);
      ::unlink(temp.c_str());
      throw RuntimeError(path.string() + ": write failed: " + why);
    }
    written += static_cast<size_t>(n);
  }
  if (::close(fd) != 0) {
    const std::string why = ErrnoText();
    ::unlink(temp.c_str());
    throw RuntimeError(path.string() + ": close failed: " + why);
  }
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    const std::string why = ErrnoText();
    ::unlink(temp.c_str());
    throw RuntimeError(path.string() + ": rename failed: " + why);
  }
}

void WriteFileAtomic(const fs::path& path, const std::vector<std::uint8_t>& bytes) {
  WriteFileAtomic(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

std::string ReadFile(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    throw InputError(Problem{path.string(), 0, 0, "", "is a folder, expected a file"});
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(Problem{path.string(), 0, 0, "", "cannot open: " + ErrnoText()});
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

RunFolder::RunFolder(fs::path final_path) : final_(std::move(final_path)) {
  std::error_code ec;
  if (fs::exists(final_, ec)) {
    throw InputError(Problem{final_.string(), 0, 0, "", "run folder exists already; choose another --out or remove it"});
  }
  staging_ = final_.parent_path() / ("." + final_.filename().string() + ".partial-" + std::to_string(::getpid()));
  fs::remove_all(staging_, ec);
  fs::create_directories(staging_, ec);
  if (ec) throw RuntimeError(staging_.string() + ": cannot create folder: " + ec.message());
}

RunFolder::~RunFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void RunFolder::Commit() {
  std::error_code ec;
  if (fs::exists(final_, ec)) {
    throw RuntimeError(final_.string() + ": appeared while the run was being written");
  }
  fs::rename(staging_, final_, ec);
  if (ec) throw RuntimeError(final_.string() + ": cannot move run folder into place: " + ec.message());
  committed_ = true;
}

}  // namespace grove::core
