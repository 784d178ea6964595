// Helpers shared by the test suites: scratch folders, running the grove binary, the validator.
#pragma once

#include <filesystem>
#include <string>

namespace grove::testing {

// A fresh empty folder under the system temp dir, removed when the object dies.
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

struct CommandResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

// Runs the built `grove` binary with `args` (a shell-quoted string) in folder `cwd`.
CommandResult RunGrove(const std::string& args, const std::filesystem::path& cwd);
// Runs a shell command line in folder `cwd`, its output captured.
CommandResult RunCommand(const std::string& command, const std::filesystem::path& cwd);

// Writes `text` to `file`, making its folders.
void WriteText(const std::filesystem::path& file, const std::string& text);

// A shell block of the documentation (`doc`: README.md or docs/…, under the source tree), the
// first ```sh block after the line `<!-- example: NAME`, run exactly as it is written in `dir`
// laid out as the repository is (build/app/grove, examples/, scenarios/, scripts/,
// results/reference/), with Debian's python3 first on PATH (as on the fresh Debian the README is
// for). `text` gets the document, `end` where the block ends in it. Fails the test when the block
// is not found.
CommandResult RunDocBlock(const std::string& doc, const std::string& name, const std::filesystem::path& dir, std::string* text,
                          size_t* end);

// Runs the Khronos glTF validator on a file; returns its JSON report line. Fails the test
// (ADD_FAILURE) when Node.js or the validator is not installed.
std::string ValidateGltf(const std::filesystem::path& file);

}  // namespace grove::testing
