// Files that are either complete or absent: atomic writes and staged run folders.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace grove::core {

// Writes to a temporary name beside `path`, then renames it into place.
// Creates missing parent folders. Throws RuntimeError on failure.
void WriteFileAtomic(const std::filesystem::path& path, std::string_view bytes);
void WriteFileAtomic(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes);

// WriteFileAtomic in pieces, for a file too large to hold in memory: Write() appends to the
// temporary, Commit() renames it into place; destroyed uncommitted, it removes the temporary.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path path);  // throws RuntimeError when it cannot create
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void Write(std::string_view bytes);
  void Commit();

 private:
  void Fail(const std::string& what);  // closes, removes the temporary, throws

  std::filesystem::path path_, temp_;
  int fd_ = -1;
};

inline constexpr std::uintmax_t kNoSizeLimit = ~std::uintmax_t{0};
inline constexpr std::uintmax_t kMaxYamlBytes = 1 << 20;     // a scenario or claims file: written by hand
inline constexpr std::uintmax_t kMaxLogBytes = 16ull << 30;  // a real log, which the importers read whole

// Why `path` is not a regular file of at most `max_bytes` that we can read (missing, a folder, a
// FIFO, a device or socket, a loop of symbolic links, too large, unreadable), or "" when it is.
std::string InputFileProblem(const std::filesystem::path& path, std::uintmax_t max_bytes = kNoSizeLimit);

// Reads a whole regular file of at most `max_bytes`; never blocks on a FIFO nor reads a device.
// Throws InputError naming the file (with InputFileProblem's reason) when it cannot.
std::string ReadFile(const std::filesystem::path& path, std::uintmax_t max_bytes = kNoSizeLimit);

// The lines of a text one at a time, numbered from 1, without their "\n" or "\r\n".
class LineCursor {
 public:
  explicit LineCursor(std::string_view text) : text_(text) {}
  explicit LineCursor(std::string&&) = delete;  // the text must outlive the cursor
  bool Next(std::string_view* line) {
    if (start_ >= text_.size()) return false;
    size_t end = text_.find('\n', start_);
    if (end == std::string_view::npos) end = text_.size();
    *line = text_.substr(start_, end - start_);
    if (!line->empty() && line->back() == '\r') line->remove_suffix(1);
    start_ = end + 1;
    ++number_;
    return true;
  }
  int number() const { return number_; }

 private:
  std::string_view text_;
  size_t start_ = 0;
  int number_ = 0;
};

// Removes what killed processes left in `dir`: files NAME.tmp-PID (WriteFileAtomic's) and folders
// .NAME.partial-PID (RunFolder's) whose process is gone from this machine and that nobody touched
// for a minute (a live process on another node of a shared file system touches its own sooner).
void RemoveDeadTemporaries(const std::filesystem::path& dir);

// Why a new run folder cannot be made at `final_path`, or "": it is empty, exists already (a
// dangling symbolic link included), or its nearest existing parent is not a folder we may write.
std::string RunFolderProblem(const std::filesystem::path& final_path);

// A run folder built under a hidden staging name and renamed into place by Commit(), so a
// crashed or interrupted run never leaves a folder that looks complete. An existing folder is
// never reused or overwritten. Destroying an uncommitted RunFolder deletes the staging folder, and
// so does SIGINT or SIGTERM (the process then exits 130 or 143) once WatchInterrupts() was called.
class RunFolder {
 public:
  // Throws InputError, before any work, naming RunFolderProblem's reason or why the folder
  // could not be created.
  // Removes the staging folders of dead runs beside it (RemoveDeadTemporaries).
  explicit RunFolder(std::filesystem::path final_path);
  ~RunFolder();
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

  // Where to write files now (the staging folder until committed).
  const std::filesystem::path& dir() const { return staging_; }
  const std::filesystem::path& final_path() const { return final_; }
  void Commit();

 private:
  std::filesystem::path final_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

// From now on SIGINT and SIGTERM (unless ignored) remove the live RunFolder's staging folder and
// exit 130 or 143: the handler only writes to a pipe that a thread of its own waits on.
void WatchInterrupts();

}  // namespace grove::core
