// `grove report`: one Markdown and one HTML page of the headline numbers and figures of run and
// sweep folders, made from the folders alone (metrics.json, summary.csv, scenario.yaml,
// figures/*.png), the same bytes each time: a paper's results section, regenerated.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace grove::app {

// The run folders (metrics.json or scenario.yaml) and sweep folders (summary.csv) at or under each of `dirs`, in
// the order given and by name below each; a sweep's point folders are its own, not listed again.
// Throws InputError naming an argument under which there is neither.
std::vector<std::filesystem::path> FindResultFolders(const std::vector<std::filesystem::path>& dirs);

struct ReportFiles {
  std::filesystem::path markdown, html;
  int runs = 0, sweeps = 0, claims = 0;
};

// Writes out_dir/report.md and out_dir/report.html of `folders` (from FindResultFolders) into the
// new folder out_dir, staged and renamed into place like a run folder (core::RunFolder: an
// existing one is refused, a failure leaves nothing); the figures are linked relative to out_dir,
// not copied. With `claims` (a claims.yaml, claims.h),
// the report opens with the dissertation's claims and out_dir/claims.{md,html} hold each in full.
ReportFiles WriteReport(const std::vector<std::filesystem::path>& folders, const std::filesystem::path& out_dir,
                        const std::optional<std::filesystem::path>& claims = std::nullopt);

}  // namespace grove::app
