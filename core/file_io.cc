#include "core/file_io.h"

#include <fcntl.h>
#include <pthread.h>
#include <sys/file.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <random>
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

// 32 hex digits from the kernel's random source: a name nobody else will pick.
std::string RandomToken() {
  unsigned char bytes[16];
  if (::getrandom(bytes, sizeof(bytes), 0) != static_cast<ssize_t>(sizeof(bytes))) {
    std::random_device device;
    for (unsigned char& b : bytes) b = static_cast<unsigned char>(device());
  }
  static const char kHex[] = "0123456789abcdef";
  std::string token;
  for (const unsigned char b : bytes) token += kHex[b >> 4], token += kHex[b & 15];
  return token;
}

}  // namespace

AtomicFile::AtomicFile(fs::path path) : path_(std::move(path)) {
  std::error_code ec;
  if (path_.has_parent_path()) fs::create_directories(path_.parent_path(), ec);
  const fs::path parent = path_.has_parent_path() ? path_.parent_path() : fs::path(".");
  fd_ = ::open(parent.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0644);
  if (fd_ < 0) {  // no unnamed files on this file system (NFS, some FUSE): a named one
    temp_ = path_.string() + ".tmp-" + RandomToken();
    fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  }
  if (fd_ < 0) throw RuntimeError(path_.string() + ": cannot create: " + ErrnoText());
}

AtomicFile::~AtomicFile() {
  if (fd_ < 0) return;
  ::close(fd_);
  if (!temp_.empty()) ::unlink(temp_.c_str());
}

void AtomicFile::Fail(const std::string& what) {
  const std::string why = ErrnoText();
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!temp_.empty()) ::unlink(temp_.c_str());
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
  if (temp_.empty()) {  // the unnamed file takes a name of its own, then replaces the file at once
    const std::string name = path_.string() + ".tmp-" + RandomToken();
    const std::string self = "/proc/self/fd/" + std::to_string(fd_);
    if (::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, name.c_str(), AT_SYMLINK_FOLLOW) != 0 &&
        ::linkat(fd_, "", AT_FDCWD, name.c_str(), AT_EMPTY_PATH) != 0) {
      Fail("link");
    }
    temp_ = name;
  }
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

std::string PlainLines(std::string text) {
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\r' && (i + 1 == text.size() || text[i + 1] != '\n')) text[i] = '\n';
  }
  return text;
}

namespace {

// What SIGINT and SIGTERM remove (empty: nothing), shared with the watching thread: the staging
// folder, then the parent folders made for it, deepest first.
std::mutex staging_mutex;
std::vector<fs::path> live_staging;

void SetLiveStaging(std::vector<fs::path> paths) {
  const std::lock_guard<std::mutex> lock(staging_mutex);
  live_staging = std::move(paths);
}

constexpr const char* kMarkerMagic = "virtual-grove staging folder";
constexpr size_t kTokenDigits = 32;
constexpr size_t kStagingExtra = 1 + 9 + kTokenDigits;  // "." NAME ".partial-" TOKEN
constexpr size_t kMaxName = 255, kMaxOutputPath = 3800;

// The first line of a small file of the system's, or "".
std::string FirstLine(const char* path) {
  std::string text;
  try {
    text = ReadFile(path, 4096);
  } catch (const std::exception&) {
    return "";
  }
  return text.substr(0, text.find('\n'));
}

const std::string& BootId() {
  static const std::string id = FirstLine("/proc/sys/kernel/random/boot_id");
  return id;
}

std::string PidNamespace() {
  std::error_code ec;
  return fs::read_symlink("/proc/self/ns/pid", ec).string();
}

std::string HostName() {
  char name[256] = {};
  if (::gethostname(name, sizeof(name) - 1) != 0) return "";
  return Printable(name);
}

// The token of a staging folder's name `.NAME.partial-TOKEN`, or "" when the name is not one.
std::string StagingToken(const std::string& name) {
  const size_t at = name.rfind(".partial-");
  if (name.size() < 2 || name[0] != '.' || at == std::string::npos || at == 0) return "";
  const std::string token = name.substr(at + 9);
  if (token.size() != kTokenDigits || token.find_first_not_of("0123456789abcdef") != std::string::npos) return "";
  return token;
}

using MarkerFields = std::vector<std::pair<std::string, std::string>>;

// The marker's "key value" lines, or none when it is not a whole marker.
MarkerFields ParseMarker(const std::string& text) {
  MarkerFields fields;
  LineCursor lines(text);
  std::string_view line;
  if (!lines.Next(&line) || line != kMarkerMagic) return {};
  while (lines.Next(&line)) {
    if (line == "end") return fields;
    const size_t space = line.find(' ');
    if (space == std::string_view::npos) return {};
    fields.emplace_back(std::string(line.substr(0, space)), std::string(line.substr(space + 1)));
  }
  return {};  // cut short: its maker died writing it, or it is not ours
}

std::string Field(const MarkerFields& fields, const std::string& key) {
  for (const auto& [k, v] : fields) {
    if (k == key) return v;
  }
  return "";
}

// Whether the staging folder `dir` (named with `token`) is provably ours and its maker dead; when
// it is, `*lock_fd` holds its lock until the caller has removed it.
bool DeadAndOurs(const fs::path& dir, const std::string& token, int* lock_fd) {
  const fs::path marker = dir / kStagingMarker;
  const int fd = ::open(marker.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return false;
  struct stat st {};
  bool dead = ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size < 4096 && ::flock(fd, LOCK_EX | LOCK_NB) == 0;
  if (dead) {
    char buffer[4096];
    const ssize_t n = ::pread(fd, buffer, sizeof(buffer), 0);
    const MarkerFields fields = ParseMarker(n > 0 ? std::string(buffer, static_cast<size_t>(n)) : std::string());
    // A lock reaches every process of this kernel, in any PID namespace; another kernel's may not.
    dead = !fields.empty() && Field(fields, "token") == token && Field(fields, "locked") == "yes" && !BootId().empty() &&
           Field(fields, "boot_id") == BootId();
    if (dead && Field(fields, "pid_namespace") == PidNamespace()) {
      const long pid = std::atol(Field(fields, "pid").c_str());
      dead = pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
    }
  }
  if (!dead) {
    ::close(fd);
    return false;
  }
  *lock_fd = fd;
  return true;
}

}  // namespace

int RemoveDeadStaging(const fs::path& dir) {
  int removed = 0;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir.empty() ? fs::path(".") : dir, ec)) {
    const std::string token = StagingToken(entry.path().filename().string());
    std::error_code type_ec;
    if (token.empty() || entry.is_symlink(type_ec) || !entry.is_directory(type_ec)) continue;
    int lock = -1;
    if (!DeadAndOurs(entry.path(), token, &lock)) continue;
    std::error_code remove_ec;
    fs::remove_all(entry.path(), remove_ec);
    ::close(lock);
    removed += remove_ec ? 0 : 1;
  }
  return removed;
}

std::string OutputPathProblem(const std::string& path) {
  if (path.empty()) return "an empty path names no output folder";
  for (const char c : path) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof(hex), "\\x%02x", u);
      return std::string("holds a control character (") + hex + "), which an output folder's path may not";
    }
  }
  const fs::path normal = NormalizedOutputPath(path);
  const std::string name = normal.filename().string();
  if (name.size() > kMaxName - kStagingExtra) {
    return "its last name is " + std::to_string(name.size()) + " bytes; at most " + std::to_string(kMaxName - kStagingExtra) +
           " (its staging name adds " + std::to_string(kStagingExtra) + " to the " + std::to_string(kMaxName) +
           " a file system allows)";
  }
  for (const fs::path& part : normal) {
    if (part.string().size() > kMaxName) {
      return "a folder name in it is " + std::to_string(part.string().size()) + " bytes; a file system allows " +
             std::to_string(kMaxName);
    }
  }
  std::error_code ec;
  const size_t length = fs::absolute(normal, ec).string().size();
  if (length > kMaxOutputPath) {
    return "is " + std::to_string(length) + " bytes long as an absolute path; at most " + std::to_string(kMaxOutputPath) +
           " (room for the files inside under PATH_MAX, 4096)";
  }
  return "";
}

fs::path NormalizedOutputPath(const std::string& path) {
  size_t end = path.size();
  while (end > 1 && path[end - 1] == '/') --end;
  return fs::path(path.substr(0, end));
}

std::string RunFolderProblem(const fs::path& given) {
  if (const std::string problem = OutputPathProblem(given.string()); !problem.empty()) return problem;
  const fs::path final_path = NormalizedOutputPath(given.string());
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(final_path, ec);
  if (fs::is_symlink(status) && !fs::exists(final_path, ec)) return "is a symbolic link to nothing; choose another --out";
  if (fs::exists(status)) return "run folder exists already; choose another --out or remove it";
  if (final_path.filename() == "." || final_path.filename() == ".." || final_path == final_path.root_path())
    return "names a folder that exists; choose another --out";
  // The nearest parent that is there must be a folder we may write into.
  fs::path parent = fs::absolute(final_path, ec).parent_path();
  while (!parent.empty() && !fs::exists(fs::symlink_status(parent, ec)) && parent != parent.root_path())
    parent = parent.parent_path();
  if (!fs::is_directory(parent, ec)) return parent.string() + " is not a folder: no run folder can be made under it";
  if (::access(parent.c_str(), W_OK | X_OK) != 0)
    return "cannot create the run folder under " + parent.string() + ": " + ErrnoText();
  return "";
}

void CheckNewRunFolder(const fs::path& final_path) {
  if (const std::string problem = RunFolderProblem(final_path); !problem.empty()) {
    throw InputError(Problem{final_path.empty() ? "--out" : final_path.string(), 0, 0, "", problem});
  }
}

RunFolder::RunFolder(const fs::path& final_path) : final_(NormalizedOutputPath(final_path.string())) {
  const auto refuse = [&](const std::string& why) {
    return InputError(Problem{final_.empty() ? "--out" : final_.string(), 0, 0, "", why});
  };
  CheckNewRunFolder(final_);
  const fs::path parent = final_.parent_path();
  std::error_code ec;
  std::vector<fs::path> missing;  // deepest first
  for (fs::path p = parent; !p.empty() && !fs::exists(fs::symlink_status(p, ec)); p = p.parent_path()) {
    missing.push_back(p);
    if (p == p.parent_path()) break;
  }
  const auto fail = [&](const std::string& why) {
    for (const fs::path& p : created_parents_) fs::remove(p, ec);
    return refuse(why);
  };
  for (auto p = missing.rbegin(); p != missing.rend(); ++p) {
    if (!fs::create_directory(*p, ec) && ec) throw fail("cannot create the folder " + p->string() + ": " + ec.message());
    created_parents_.insert(created_parents_.begin(), *p);
  }
  const std::string token = RandomToken();
  staging_ = parent / ("." + final_.filename().string() + ".partial-" + token);
  if (!fs::create_directory(staging_, ec)) throw fail("cannot create the run folder there: " + ec.message());
  // The marker: who made the folder, locked while its maker lives (RemoveDeadStaging).
  const fs::path marker = staging_ / kStagingMarker;
  marker_fd_ = ::open(marker.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  const bool locked = marker_fd_ >= 0 && ::flock(marker_fd_, LOCK_EX) == 0;
  const std::string text = std::string(kMarkerMagic) + "\ntoken " + token + "\nhost " + HostName() + "\nboot_id " + BootId() +
                           "\npid_namespace " + PidNamespace() + "\npid " + std::to_string(::getpid()) + "\nlocked " +
                           (locked ? "yes" : "no") + "\nend\n";
  if (marker_fd_ < 0 || ::write(marker_fd_, text.data(), text.size()) != static_cast<ssize_t>(text.size())) {
    const std::string why = ErrnoText();
    if (marker_fd_ >= 0) ::close(marker_fd_);
    marker_fd_ = -1;
    fs::remove_all(staging_, ec);
    throw fail("cannot create the run folder there: " + why);
  }
  RemoveDeadStaging(parent);
  std::vector<fs::path> live = {staging_};
  live.insert(live.end(), created_parents_.begin(), created_parents_.end());
  SetLiveStaging(std::move(live));
}

RunFolder::~RunFolder() {
  if (marker_fd_ >= 0) ::close(marker_fd_);
  if (committed_) return;
  SetLiveStaging({});
  std::error_code ec;
  fs::remove_all(staging_, ec);
  for (const fs::path& p : created_parents_) fs::remove(p, ec);  // only while still empty
}

void RunFolder::Commit() {
  std::error_code ec;
  if (fs::exists(fs::symlink_status(final_, ec))) {
    throw RuntimeError(final_.string() + ": appeared while the run was being written");
  }
  // The marker goes first, so that a run folder never holds one; its lock stays ours meanwhile.
  fs::remove(staging_ / kStagingMarker, ec);
  fs::rename(staging_, final_, ec);
  if (ec) throw RuntimeError(final_.string() + ": cannot move run folder into place: " + ec.message());
  SetLiveStaging({});
  committed_ = true;
  ::close(marker_fd_);
  marker_fd_ = -1;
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
      std::vector<fs::path> paths;
      {
        const std::lock_guard<std::mutex> lock(staging_mutex);
        paths = live_staging;
      }
      // Other threads may still be writing into it: remove until it is gone, then leave at once.
      std::error_code ec;
      for (int attempt = 0; !paths.empty() && attempt < 10 && fs::exists(paths[0], ec); ++attempt) fs::remove_all(paths[0], ec);
      for (size_t i = 1; i < paths.size(); ++i) fs::remove(paths[i], ec);  // the parents made for it, while empty
      const char* what = signal == SIGINT ? "grove: interrupted; the unfinished run folder was removed\n"
                                          : "grove: terminated; the unfinished run folder was removed\n";
      if (!paths.empty()) (void)!::write(STDERR_FILENO, what, std::strlen(what));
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
