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
