#include "core/file_io.h"

#include <fcntl.h>
#include <pthread.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <thread>
#include <utility>

#include "core/error.h"

namespace grove::core {
namespace fs = std::filesystem;

namespace {

std::string ErrnoText() {
  return std::strerror(errno);
}

std::string SizeProblem(std::uintmax_t max_bytes) {
  return "is larger than the " + std::to_string(max_bytes) + " bytes this input may have";
}

std::string OpenProblem(int error) {
  if (error == ELOOP) return "is a loop of symbolic links";
  return std::string("cannot open: ") + std::strerror(error);
}

// Why a file of this type and size is not an input we read, or "".
std::string TypeProblem(const struct stat& st, std::uintmax_t max_bytes) {
  if (S_ISDIR(st.st_mode)) return "is a folder, expected a file";
  if (S_ISFIFO(st.st_mode)) return "is a FIFO (a named pipe), expected a regular file";
  if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) return "is a device, expected a regular file";
  if (!S_ISREG(st.st_mode)) return "is not a regular file";
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes) return SizeProblem(max_bytes);
  return "";
}

}  // namespace

AtomicFile::AtomicFile(fs::path path) : path_(std::move(path)) {
  std::error_code ec;
  if (path_.has_parent_path()) fs::create_directories(path_.parent_path(), ec);
  temp_ = path_.string() + ".tmp-" + std::to_string(::getpid());
  fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw RuntimeError(path_.string() + ": cannot create: " + ErrnoText());
}

AtomicFile::~AtomicFile() {
  if (fd_ < 0) return;
  ::close(fd_);
  ::unlink(temp_.c_str());
}

void AtomicFile::Fail(const std::string& what) {
  const std::string why = ErrnoText();
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  ::unlink(temp_.c_str());
  throw RuntimeError(path_.string() + ": " + what + " failed: " + why);
}

void AtomicFile::Write(std::string_view bytes) {
  if (fd_ < 0) throw RuntimeError(path_.string() + ": written after it was committed");
  size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      Fail("write");
    }
    written += static_cast<size_t>(n);
  }
}

void AtomicFile::Commit() {
  if (fd_ < 0) throw RuntimeError(path_.string() + ": committed twice");
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) {
    const std::string why = ErrnoText();
    ::unlink(temp_.c_str());
    throw RuntimeError(path_.string() + ": close failed: " + why);
  }
  if (::rename(temp_.c_str(), path_.c_str()) != 0) {
    const std::string why = ErrnoText();
    ::unlink(temp_.c_str());
    throw RuntimeError(path_.string() + ": rename failed: " + why);
  }
}

void WriteFileAtomic(const fs::path& path, std::string_view bytes) {
  AtomicFile file(path);
  file.Write(bytes);
  file.Commit();
}

void WriteFileAtomic(const fs::path& path, const std::vector<std::uint8_t>& bytes) {
  WriteFileAtomic(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

std::string InputFileProblem(const fs::path& path, std::uintmax_t max_bytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return OpenProblem(errno);
  if (std::string type = TypeProblem(st, max_bytes); !type.empty()) return type;
  if (::access(path.c_str(), R_OK) != 0) return OpenProblem(errno);
  return "";
}

std::string ReadFile(const fs::path& path, std::uintmax_t max_bytes) {
  const auto fail = [&](const std::string& why) { return InputError(Problem{path.string(), 0, 0, "", why}); };
  // Non-blocking, so that a FIFO is refused, not waited on; the type is the opened file's own.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw fail(OpenProblem(errno));
  struct stat st {};
  std::string type = ::fstat(fd, &st) != 0 ? OpenProblem(errno) : TypeProblem(st, max_bytes);
  std::string text;
  while (type.empty()) {
    char buffer[1 << 16];
    const ssize_t n = ::read(fd, buffer, sizeof(buffer));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) type = "cannot read: " + ErrnoText();
    if (n <= 0) break;
    text.append(buffer, static_cast<size_t>(n));
    if (text.size() > max_bytes) type = SizeProblem(max_bytes);  // it grew while we read
  }
  ::close(fd);
  if (!type.empty()) throw fail(type);
  return text;
}

namespace {

// The staging folder SIGINT and SIGTERM remove (empty: none), shared with the watching thread.
std::mutex staging_mutex;
fs::path live_staging;

void SetLiveStaging(const fs::path& staging) {
  const std::lock_guard<std::mutex> lock(staging_mutex);
  live_staging = staging;
}

}  // namespace

void RemoveDeadTemporaries(const fs::path& dir) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir.empty() ? fs::path(".") : dir, ec)) {
    const std::string name = entry.path().filename().string();
    const size_t tmp = name.rfind(".tmp-"), partial = name.rfind(".partial-");
    const bool file = tmp != std::string::npos && entry.is_regular_file(ec);
    const bool folder = partial != std::string::npos && name[0] == '.' && entry.is_directory(ec) && !entry.is_symlink(ec);
    if (!file && !folder) continue;
    const char* digits = name.c_str() + (file ? tmp + 5 : partial + 9);
    if (*digits < '0' || *digits > '9') continue;
    const pid_t pid = static_cast<pid_t>(std::atol(digits));
    const bool alive = pid > 0 && (::kill(pid, 0) == 0 || errno == EPERM);
    const auto age = fs::file_time_type::clock::now() - entry.last_write_time(ec);
    if (!alive && !ec && age > std::chrono::minutes(1)) fs::remove_all(entry.path(), ec);
  }
}

std::string RunFolderProblem(const fs::path& final_path) {
  if (final_path.empty()) return "an empty path names no run folder";
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(final_path, ec);
  if (fs::is_symlink(status) && !fs::exists(final_path, ec)) return "is a symbolic link to nothing; choose another --out";
  if (fs::exists(status)) return "run folder exists already; choose another --out or remove it";
  if (final_path.filename() == "." || final_path.filename() == "..") return "names a folder that exists; choose another --out";
  // The nearest parent that is there must be a folder we may write into.
  fs::path parent = fs::absolute(final_path, ec).parent_path();
  while (!parent.empty() && !fs::exists(fs::symlink_status(parent, ec)) && parent != parent.root_path())
    parent = parent.parent_path();
  if (!fs::is_directory(parent, ec)) return parent.string() + " is not a folder: no run folder can be made under it";
  if (::access(parent.c_str(), W_OK | X_OK) != 0)
    return "cannot create the run folder under " + parent.string() + ": " + ErrnoText();
  return "";
}

RunFolder::RunFolder(fs::path final_path) : final_(std::move(final_path)) {
  const auto refuse = [&](const std::string& why) {
    return InputError(Problem{final_.empty() ? "--out" : final_.string(), 0, 0, "", why});
  };
  if (const std::string problem = RunFolderProblem(final_); !problem.empty()) throw refuse(problem);
  std::error_code ec;
  const fs::path parent = final_.parent_path();
  staging_ = parent / ("." + final_.filename().string() + ".partial-" + std::to_string(::getpid()));
  fs::remove_all(staging_, ec);
  ec.clear();
  fs::create_directories(staging_, ec);
  if (ec) throw refuse("cannot create the run folder there: " + ec.message());
  RemoveDeadTemporaries(parent);
  SetLiveStaging(staging_);
}

RunFolder::~RunFolder() {
  if (committed_) return;
  SetLiveStaging({});
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void RunFolder::Commit() {
  std::error_code ec;
  if (fs::exists(fs::symlink_status(final_, ec))) {
    throw RuntimeError(final_.string() + ": appeared while the run was being written");
  }
  fs::rename(staging_, final_, ec);
  if (ec) throw RuntimeError(final_.string() + ": cannot move run folder into place: " + ec.message());
  SetLiveStaging({});
  committed_ = true;
}

namespace {

int interrupt_pipe[2] = {-1, -1};

// Whichever thread the signal lands on: only write(), which is async-signal-safe.
void OnInterrupt(int signal) {
  const unsigned char byte = static_cast<unsigned char>(signal);
  (void)!::write(interrupt_pipe[1], &byte, 1);
}

}  // namespace

void WatchInterrupts() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (::pipe(interrupt_pipe) != 0) return;  // no watcher: the signals keep their default
    std::thread([] {
      unsigned char byte = 0;
      while (::read(interrupt_pipe[0], &byte, 1) != 1) {
      }
      const int signal = byte;
      fs::path staging;
      {
        const std::lock_guard<std::mutex> lock(staging_mutex);
        staging = live_staging;
      }
      // Other threads may still be writing into it: remove until it is gone, then leave at once.
      std::error_code ec;
      for (int attempt = 0; !staging.empty() && attempt < 10 && fs::exists(staging, ec); ++attempt) fs::remove_all(staging, ec);
      const char* what = signal == SIGINT ? "grove: interrupted; the unfinished run folder was removed\n"
                                          : "grove: terminated; the unfinished run folder was removed\n";
      if (!staging.empty()) (void)!::write(STDERR_FILENO, what, std::strlen(what));
      ::_exit(128 + signal);
    }).detach();
    struct sigaction action {};
    action.sa_handler = OnInterrupt;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    for (const int signal : {SIGINT, SIGTERM}) {
      struct sigaction old {};
      ::sigaction(signal, nullptr, &old);
      if (old.sa_handler != SIG_IGN) ::sigaction(signal, &action, nullptr);  // nohup's choice stands
    }
  });
}

}  // namespace grove::core
