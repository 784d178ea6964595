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

// Reads a whole file. Throws InputError (naming the file) when it cannot be read.
std::string ReadFile(const std::filesystem::path& path);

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

// A run folder built under a hidden staging name and renamed into place by Commit(), so a
// crashed or interrupted run never leaves a folder that looks complete. An existing folder is
// never reused or overwritten. Destroying an uncommitted RunFolder deletes the staging folder.
class RunFolder {
 public:
  // Throws InputError when `final_path` exists already.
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

}  // namespace grove::core
