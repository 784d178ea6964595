// Files that are either complete or absent: atomic writes and staged run folders.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace grove::core {

// Writes to a temporary file beside `path`, then renames it into place. The temporary has no name
// until the commit (O_TMPFILE), so a killed writer leaves nothing; where the file system has no
// unnamed files it is NAME.tmp-TOKEN (32 random hex digits), which nothing ever deletes by name.
// Creates missing parent folders. Throws RuntimeError on failure.
void WriteFileAtomic(const std::filesystem::path& path, std::string_view bytes);
void WriteFileAtomic(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes);

// WriteFileAtomic in pieces, for a file too large to hold in memory: Write() appends to the
// temporary, Commit() links it into place; destroyed uncommitted, the temporary is gone.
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

  std::filesystem::path path_;
  std::filesystem::path temp_;  // the named temporary, or empty while it is unnamed (O_TMPFILE)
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

// `text` with a UTF-8 byte-order mark at its start dropped and CR line breaks (classic Mac) made
// LF, so that a log saved by any editor reads as the same lines; CRLF stays for LineCursor.
std::string PlainLines(std::string text);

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

// A path given for a new output folder (--out), with trailing slashes dropped ("a/b/" is "a/b"),
// or the reason it cannot name one: empty, a control character (a newline would break the
// printed path), a name over 213 bytes (its staging name must fit the 255 a file system allows),
// or a path over 3,800 bytes (room for the files inside under PATH_MAX).
std::string OutputPathProblem(const std::string& path);
std::filesystem::path NormalizedOutputPath(const std::string& path);

// Removes the staging folders beside `dir` that this program provably made and whose maker is
// dead: `.NAME.partial-TOKEN` folders holding the marker (kStagingMarker) that names TOKEN and
// this kernel's boot id, whose lock nobody holds (and, in this PID namespace, whose process is
// gone). Anything else — a user's look-alike, a live run's folder on this machine or in another
// PID namespace, one made on another machine (whose lock may not reach us) — is left untouched.
// Returns how many it removed.
int RemoveDeadStaging(const std::filesystem::path& dir);

// The marker file inside a staging folder; removed by Commit().
inline constexpr const char* kStagingMarker = ".grove-staging";

// Why a new run folder cannot be made at `final_path`, or "": OutputPathProblem's reasons, it
// exists already (a dangling symbolic link included), or its nearest existing parent is not a
// folder we may write.
std::string RunFolderProblem(const std::filesystem::path& final_path);
// The same as an InputError naming the path (or "--out" when it is empty), for a command to
// refuse its output folder before any work.
void CheckNewRunFolder(const std::filesystem::path& final_path);

// A run folder built under a hidden staging name and renamed into place by Commit(), so a
// crashed or interrupted run never leaves a folder that looks complete. An existing folder is
// never reused or overwritten. Destroying an uncommitted RunFolder deletes the staging folder, and
// so does SIGINT or SIGTERM (the process then exits 130 or 143) once WatchInterrupts() was called.
// The staging folder is `.NAME.partial-TOKEN` and holds kStagingMarker, locked (flock) for as long
// as this object lives; parent folders it had to create are removed again if it is not committed.
class RunFolder {
 public:
  // Throws InputError, before any work, naming RunFolderProblem's reason or why the folder
  // could not be created. `final_path` is taken as NormalizedOutputPath gives it.
  // Removes the staging folders of dead runs beside it (RemoveDeadStaging).
  explicit RunFolder(const std::filesystem::path& final_path);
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
  std::vector<std::filesystem::path> created_parents_;  // deepest first
  int marker_fd_ = -1;                                  // holds the lock
  bool committed_ = false;
};

// From now on SIGINT and SIGTERM (unless ignored) remove the live RunFolder's staging folder and
// exit 130 or 143: the handler only writes to a pipe that a thread of its own waits on.
void WatchInterrupts();

}  // namespace grove::core
