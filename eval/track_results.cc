#include "eval/track_results.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <optional>

#include "core/config.h"
#include "core/csv.h"
#include "core/error.h"

namespace grove::eval {
namespace {

[[noreturn]] void Refuse(const std::string& file, int line, const std::string& key, const std::string& why) {
  throw core::InputError(core::Problem{file, line, 0, key, why});
}

constexpr double kMaxPixel = 1e6;  // a tracker may lose a point off the image, not a million pixels off

struct Position {
  int frame = 0, line = 0;
  Eigen::Vector2d pixel;
};

}  // namespace

std::vector<TrackToScore> ParseTracks(const std::string& text, const std::string& file, int frames) {
  core::CsvTable table = core::ParseCsv(text, file);
  for (std::string& name : table.header) name = core::CsvName(name);
  const auto column = [&](const char* name, const char* other) {
    std::optional<size_t> c = table.Column(name);
    if (!c && other) c = table.Column(other);
    if (!c) {
      Refuse(file, 1, "",
             std::string("the header names no ") + name + (other ? std::string(" (or ") + other + ")" : "") +
                 " column: a tracks file has track, frame, u, v");
    }
    return *c;
  };
  core::RefuseRepeatedColumns(table, file);  // after matching them ignoring case
  const size_t track = column("track", nullptr), frame = column("frame", nullptr), u = column("u", "x"), v = column("v", "y");
  if (table.rows.empty()) Refuse(file, 0, "", "holds no tracked position: a row after the header");
  std::map<std::string, std::vector<Position>> by_track;
  std::vector<std::string> order;  // tracks in the order first met
  for (size_t r = 0; r < table.rows.size(); ++r) {
    const int line = table.lines[r];
    const std::string id = core::CsvTrimmed(table.rows[r][track]);
    if (id.empty()) Refuse(file, line, "track", "needs a track label");
    const double f = core::CsvNumber(table, r, frame, file);
    if (f != std::floor(f) || f < 0 || f > frames - 1) {
      Refuse(file, line, "frame",
             "needs a frame of the run from 0 to " + std::to_string(frames - 1) + ", got '" + table.rows[r][frame] + "'");
    }
    const Eigen::Vector2d pixel(core::CsvNumber(table, r, u, file), core::CsvNumber(table, r, v, file));
    for (int c = 0; c < 2; ++c) {
      if (std::abs(pixel[c]) > kMaxPixel) {
        Refuse(file, line, c == 0 ? table.header[u] : table.header[v],
               "a position is within 1e6 px of the image, got " + core::FormatReal(pixel[c]));
      }
    }
    auto [it, added] = by_track.try_emplace(id);
    if (added) order.push_back(id);
    it->second.push_back({static_cast<int>(f), line, pixel});
  }
  std::vector<TrackToScore> out;
  for (const std::string& id : order) {
    std::vector<Position>& p = by_track[id];
    std::stable_sort(p.begin(), p.end(), [](const Position& a, const Position& b) { return a.frame < b.frame; });
    TrackToScore t;
    t.first_frame = p.front().frame;
    for (size_t k = 0; k < p.size(); ++k) {
      if (k > 0 && p[k].frame == p[k - 1].frame) {
        Refuse(file, std::max(p[k].line, p[k - 1].line), "frame",
               "track '" + id + "' has frame " + std::to_string(p[k].frame) + " twice (lines " +
                   std::to_string(std::min(p[k].line, p[k - 1].line)) + " and " +
                   std::to_string(std::max(p[k].line, p[k - 1].line)) + ")");
      }
      if (k > 0 && p[k].frame != p[k - 1].frame + 1) {
        Refuse(file, p[k].line, "frame",
               "track '" + id + "' jumps from frame " + std::to_string(p[k - 1].frame) + " to " + std::to_string(p[k].frame) +
                   ": a track's frames are consecutive (start a new track after a gap)");
      }
      t.positions.push_back(p[k].pixel);
    }
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace grove::eval
