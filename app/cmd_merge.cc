// `grove merge SHARD... --out DIR`: the shards of one drive (`grove run --shard K/N`) joined into
// the run folder the whole drive makes, then every pipeline stage on it.
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "app/cli.h"
#include "app/pipeline.h"
#include "app/progress.h"
#include "app/scenario.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/memory.h"
#include "core/recording.h"

namespace grove::app {
namespace {

namespace fs = std::filesystem;

constexpr const char* kMergeHelp = R"(usage: grove merge SHARD... --out DIR [--memory-budget SIZE] [--quiet]

Joins the N run folders of one vehicle drive's shards (`grove run FILE --shard K/N`, each K once)
into the run folder the unsharded `grove run FILE` makes: the Recording of shard 0 (scenario.yaml,
gps/, truth/: every shard has the same), the LADAR's ladar/scans.csv, truth/ladar_clean.csv and
truth/ladar_poses.tum joined in scan order, then every pipeline stage on it. The files are those
of the unsharded run, byte for byte (tests/app/shard_test.cc). Refused, before any work: a folder
that is no shard, shards of different scenarios or counts, a shard missing or given twice, and a
shard whose GPS or truth is not shard 0's, file for file and byte for byte.
)";

// Whether `relative` is a file of the Recording (core/recording.h: "NNNNNN" a frame's number,
// "<name>" any name), not a stage's output (those are made again on the merged Recording) nor
// shard.yaml.
bool Recorded(const fs::path& relative) {
  if (relative == core::files::kShard.path) return false;
  for (const core::RecordingFile& f : core::RecordingFiles()) {
    if (f.side == core::FileSide::kStage) continue;
    std::string pattern;
    for (size_t i = 0; i < f.path.size(); ++i) {
      if (f.path.compare(i, 6, "NNNNNN") == 0) {
        pattern += "[0-9]{6}", i += 5;
      } else if (f.path[i] == '<') {
        pattern += "[^/]+", i = f.path.find('>', i);
      } else {
        pattern +=
            std::isalnum(static_cast<unsigned char>(f.path[i])) ? std::string(1, f.path[i]) : "\\" + std::string(1, f.path[i]);
      }
    }
    if (std::regex_match(relative.string(), std::regex(pattern))) return true;
  }
  return false;
}

// How a joined file (core::kShardJoinedFiles) opens: with lines starting '#' (a TUM file), else
// with one header line.
bool OpensWithComments(const core::RecordingFile& file) {
  return &file == &core::files::kTrueLadarPoses;
}

// Appends `from` to `out`, without its opening lines unless `whole`.
void Append(const fs::path& from, bool whole, bool comments, core::AtomicFile* out) {
  std::ifstream in(from, std::ios::binary);
  if (!in) throw core::InputError(core::Problem{from.string(), 0, 0, "", "cannot open"});
  std::string line;
  if (!whole) {
    std::streampos body = in.tellg();
    if (comments) {
      while (in.peek() == '#' && std::getline(in, line)) body = in.tellg();
    } else if (std::getline(in, line)) {
      body = in.tellg();
    }
    in.clear();
    in.seekg(body);
  }
  std::vector<char> buffer(1 << 20);
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    if (in.gcount() > 0) out->Write(std::string_view(buffer.data(), static_cast<size_t>(in.gcount())));
  }
}

// The Recording's files under `dir` that merge copies, not joins: relative paths, sorted.
std::vector<fs::path> CopiedFiles(const fs::path& dir) {
  std::set<std::string> joined;
  for (const core::RecordingFile* j : core::kShardJoinedFiles) joined.insert(std::string(j->path));
  std::vector<fs::path> files;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const fs::path relative = e.path().lexically_relative(dir);
    if (Recorded(relative) && !joined.count(relative.generic_string())) files.push_back(relative);
  }
  std::sort(files.begin(), files.end());
  return files;
}

// Whether the two files hold the same bytes, read a MiB at a time.
bool SameBytes(const fs::path& a, const fs::path& b) {
  if (fs::file_size(a) != fs::file_size(b)) return false;
  std::ifstream x(a, std::ios::binary), y(b, std::ios::binary);
  if (!x || !y) return false;
  std::vector<char> p(1 << 20), q(1 << 20);
  while (x && y) {
    x.read(p.data(), static_cast<std::streamsize>(p.size()));
    y.read(q.data(), static_cast<std::streamsize>(q.size()));
    if (x.gcount() != y.gcount() || !std::equal(p.begin(), p.begin() + x.gcount(), q.begin())) return false;
  }
  return x.eof() && y.eof();
}

// Each of the shard's joined files as its run measured it (shard.yaml's files): one changed, cut
// short, added or lost since is refused by name.
void CheckShardFiles(const core::ShardInfo& shard, const fs::path& dir) {
  const std::string shard_yaml = core::PathOf(dir, core::files::kShard).string();
  for (const core::RecordingFile* file : core::kShardJoinedFiles) {
    const fs::path path = core::PathOf(dir, *file);
    const auto recorded =
        std::find_if(shard.files.begin(), shard.files.end(), [&](const auto& f) { return f.path == file->path; });
    const bool there = fs::exists(path);
    if (!there && recorded == shard.files.end()) continue;
    const auto refuse = [&](const std::string& why) { return core::InputError(core::Problem{path.string(), 0, 0, "", why}); };
    if (!there) throw refuse("is missing, which " + shard_yaml + " records: the shard lost it since its run");
    if (recorded == shard.files.end())
      throw refuse("is not among " + shard_yaml + "'s files: it was not written by the shard's run");
    const core::ShardFile now = core::MeasureShardFile(dir, *file);
    if (now.bytes != recorded->bytes || now.fnv1a64 != recorded->fnv1a64) {
      char why[320];
      std::snprintf(why, sizeof(why),
                    "holds %ju bytes (FNV-1a %016llx), %s records %ju (%016llx): changed or cut short since the shard ran; run "
                    "it again",
                    now.bytes, static_cast<unsigned long long>(now.fnv1a64), shard_yaml.c_str(), recorded->bytes,
                    static_cast<unsigned long long>(recorded->fnv1a64));
      throw refuse(why);
    }
  }
}

// Every shard records GPS and truth over the whole drive, and the merge copies shard 0's: each
// other shard must hold the same files with the same bytes. Returns those files (CopiedFiles).
std::vector<fs::path> CheckSameRecording(const std::vector<std::pair<core::ShardInfo, fs::path>>& shards) {
  const fs::path& first = shards.front().second;
  const std::vector<fs::path> files = CopiedFiles(first);
  for (size_t k = 1; k < shards.size(); ++k) {
    const fs::path& dir = shards[k].second;
    const std::vector<fs::path> theirs = CopiedFiles(dir);
    for (const fs::path& f : theirs) {
      if (!std::binary_search(files.begin(), files.end(), f)) {
        throw core::InputError(
            core::Problem{(dir / f).string(), 0, 0, "", "is not in " + first.string() + ": the shards recorded different files"});
      }
    }
    for (const fs::path& f : files) {
      if (!std::binary_search(theirs.begin(), theirs.end(), f)) {
        throw core::InputError(core::Problem{(dir / f).string(), 0, 0, "", "is missing, which " + first.string() + " records"});
      }
      if (!SameBytes(first / f, dir / f)) {
        throw core::InputError(core::Problem{
            (dir / f).string(), 0, 0, "",
            "differs from " + (first / f).string() + ": every shard records the same GPS and truth of the whole drive"});
      }
    }
  }
  return files;
}

}  // namespace

int MergeCommand(const std::vector<std::string>& args) {
  const ParsedArgs a("merge", args, {{"--out", "a folder"}, {"--memory-budget", "a size"}});
  if (a.help()) {
    std::cout << kMergeHelp;
    return 0;
  }
  if (a.positional().empty()) throw UsageError("merge takes the shards' run folders");
  const std::optional<fs::path> out = a.OutPath("--out");
  if (!out) throw UsageError("merge needs --out DIR");
  core::CheckNewRunFolder(*out);  // before reading a shard
  const auto start = std::chrono::steady_clock::now();
  core::WatchInterrupts();

  // The shards, in order, each once, of one scenario.
  std::vector<std::pair<core::ShardInfo, fs::path>> shards;
  for (const std::string& dir : a.positional()) {
    const std::optional<core::ShardInfo> s = core::ReadShard(dir);
    if (!s) throw core::InputError(core::Problem{dir, 0, 0, "", "holds no shard.yaml: not a shard (grove run --shard K/N)"});
    shards.emplace_back(*s, dir);
  }
  std::sort(shards.begin(), shards.end(), [](const auto& x, const auto& y) { return x.first.index < y.first.index; });
  const int count = shards.front().first.count;
  const std::string scenario_text = core::ReadFile(core::PathOf(shards.front().second, core::files::kScenario));
  for (size_t k = 0; k < shards.size(); ++k) {
    const auto& [s, dir] = shards[k];
    if (s.count != count)
      throw core::InputError(core::Problem{dir.string(), 0, 0, "",
                                           "a shard of " + std::to_string(s.count) + ", the others of " + std::to_string(count)});
    if (s.index != static_cast<int>(k)) {
      const std::string what = s.index < static_cast<int>(k) ? "given twice" : "missing: shard " + std::to_string(k);
      throw core::InputError(
          core::Problem{dir.string(), 0, 0, "", what + " (each of the " + std::to_string(count) + " shards once)"});
    }
    if (core::ReadFile(core::PathOf(dir, core::files::kScenario)) != scenario_text) {
      throw core::InputError(
          core::Problem{dir.string(), 0, 0, "", "a shard of another scenario than " + shards.front().second.string()});
    }
    const int expected_first = k == 0 ? 0 : shards[k - 1].first.end_scan;
    if (s.first_scan != expected_first) {
      throw core::InputError(core::Problem{dir.string(), 0, 0, "",
                                           "its scans start at " + std::to_string(s.first_scan) + ", not at " +
                                               std::to_string(expected_first) + ", where the previous shard ends"});
    }
  }
  if (static_cast<int>(shards.size()) != count) {
    throw core::InputError(core::Problem{
        shards.back().second.string(), 0, 0, "",
        "missing: shard " + std::to_string(shards.size()) + " (each of the " + std::to_string(count) + " shards once)"});
  }
  for (const auto& [s, dir] : shards) CheckShardFiles(s, dir);
  const std::vector<fs::path> copied = CheckSameRecording(shards);
  const Scenario scenario = ParseScenario(scenario_text, core::PathOf(shards.front().second, core::files::kScenario).string());
  CheckMemoryBudget(EstimateMemory(scenario), MemoryBudget::Given(a.Value("--memory-budget")));

  core::RunFolder run(*out);
  Progress progress("grove merge: " + scenario.name);
  progress.Step("joining " + std::to_string(count) + " shards' Recordings");
  const fs::path first = shards.front().second;
  for (const fs::path& relative : copied) {
    fs::create_directories((run.dir() / relative).parent_path());
    fs::copy_file(first / relative, run.dir() / relative);
  }
  long scans = 0;
  for (const core::RecordingFile* j : core::kShardJoinedFiles) {
    if (!fs::exists(core::PathOf(first, *j))) continue;
    core::AtomicFile file(core::PathOf(run.dir(), *j));
    for (size_t k = 0; k < shards.size(); ++k) Append(core::PathOf(shards[k].second, *j), k == 0, OpensWithComments(*j), &file);
    file.Commit();
  }
  for (const auto& [s, dir] : shards) scans += s.end_scan - s.first_scan;
  const std::string sensed = RunPipeline(scenario, run.dir(), &progress);
  progress.Step("moving the run folder into place");
  run.Commit();
  progress.Done();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(stderr, "grove merge: %s: %d shards, %ld scans%s; %.2f s, peak memory %s\n", scenario.name.c_str(), count, scans,
               sensed.c_str(), seconds, core::FormatBytes(static_cast<double>(core::PeakRssBytes())).c_str());
  std::cout << run.final_path().string() << std::endl;
  return 0;
}

}  // namespace grove::app
