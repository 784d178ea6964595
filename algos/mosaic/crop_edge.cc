#include "algos/mosaic/crop_edge.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "algos/features/matching.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/statistics.h"

namespace grove::algos {
namespace {

int FloorDiv(int a, int b) {
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}

std::string TileName(int row, int col) {
  char name[48];
  std::snprintf(name, sizeof(name), "r%d_c%d.png", row, col);
  return name;
}

Eigen::Vector2d Centre(int width, int height) {
  return {(width - 1) / 2.0, (height - 1) / 2.0};
}

}  // namespace

std::optional<Eigen::Vector2d> FrameShift(const core::Image& from, const core::Image& to, int features, int min_tracks) {
  MatchingOptions o;
  o.max_features = features;
  o.mask_sky = true;  // a leaf against the sky is a corner with nothing behind it
  const std::vector<Eigen::Vector2d> corners = DetectCorners(from, o);
  const auto tracked = TrackPoints(from, to, corners, o);
  std::vector<Match> matches;
  for (size_t i = 0; i < corners.size(); ++i) {
    if (tracked[i]) matches.push_back({corners[i], *tracked[i]});
  }
  if (static_cast<int>(matches.size()) < min_tracks) return std::nullopt;
  const std::vector<char> inliers = DominantFlowInliers(matches);
  std::vector<double> dx, dy;
  for (size_t i = 0; i < matches.size(); ++i) {
    if (!inliers[i]) continue;
    dx.push_back(matches[i].p2.x() - matches[i].p1.x());
    dy.push_back(matches[i].p2.y() - matches[i].p1.y());
  }
  if (static_cast<int>(dx.size()) < min_tracks) return std::nullopt;
  return Eigen::Vector2d(core::Median(dx), core::Median(dy));
}

std::optional<std::pair<Eigen::Vector2d, Eigen::Vector2d>> CropEdge(int width, int height,
                                                                    const Eigen::Vector2d& previous_centre) {
  const Eigen::Vector2d c = Centre(width, height);
  const Eigen::Vector2d n = c - previous_centre;  // the edge's normal
  if (n.norm() < 1e-9) return std::nullopt;
  const Eigen::Vector2d mid = 0.5 * (c + previous_centre);
  // Points p on the border with n · (p − mid) = 0, walking the four sides.
  std::vector<Eigen::Vector2d> hits;
  const double x1 = width - 1.0, y1 = height - 1.0;
  const auto add = [&](const Eigen::Vector2d& p) {
    for (const auto& h : hits) {
      if ((h - p).norm() < 1e-9) return;
    }
    hits.push_back(p);
  };
  for (double y : {0.0, y1}) {  // top and bottom: solve for x
    if (std::abs(n.x()) < 1e-12) continue;
    const double x = mid.x() - n.y() * (y - mid.y()) / n.x();
    if (x >= -1e-9 && x <= x1 + 1e-9) add({std::clamp(x, 0.0, x1), y});
  }
  for (double x : {0.0, x1}) {  // left and right: solve for y
    if (std::abs(n.y()) < 1e-12) continue;
    const double y = mid.y() - n.x() * (x - mid.x()) / n.y();
    if (y >= -1e-9 && y <= y1 + 1e-9) add({x, std::clamp(y, 0.0, y1)});
  }
  if (hits.size() < 2) return std::nullopt;
  return std::make_pair(hits[0], hits[1]);
}

std::vector<float> CropAlpha(int width, int height, const std::optional<Eigen::Vector2d>& previous_centre, double blend_px) {
  std::vector<float> alpha(static_cast<size_t>(width) * height, 1.0f);
  if (!previous_centre) return alpha;
  const Eigen::Vector2d c = Centre(width, height);
  const Eigen::Vector2d d = c - *previous_centre;
  if (d.norm() < 1e-9) return alpha;
  const Eigen::Vector2d n = d.normalized(), mid = 0.5 * (c + *previous_centre);
  const double half = 0.5 * std::max(blend_px, 0.0);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const double s = n.dot(Eigen::Vector2d(u, v) - mid);  // signed distance, + on this frame's side
      const double a = half > 0.0 ? (s + half) / (2.0 * half) : (s >= 0.0 ? 1.0 : 0.0);
      alpha[static_cast<size_t>(v) * width + u] = static_cast<float>(std::clamp(a, 0.0, 1.0));
    }
  }
  return alpha;
}

namespace {

double Luma(const core::Image& image, int u, int v) {
  const std::uint8_t* p = &image.data[(static_cast<size_t>(v) * image.width + u) * image.channels];
  return image.channels >= 3 ? 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2] : p[0];
}

}  // namespace

void AddSeamDiscord(const core::Image& previous, const core::Image& current, const Eigen::Matrix3d& current_to_previous,
                    const std::vector<Eigen::Vector2i>& seam, double* sum, long* count) {
  for (const Eigen::Vector2i& p : seam) {
    const Eigen::Vector3d q = current_to_previous * Eigen::Vector3d(p.x(), p.y(), 1.0);
    if (!(q.z() > 1e-12)) continue;
    const double x = q.x() / q.z(), y = q.y() / q.z();
    if (!(x >= 0.0 && y >= 0.0 && x <= previous.width - 1.0 && y <= previous.height - 1.0)) continue;
    const int x0 = std::min(static_cast<int>(x), previous.width - 2), y0 = std::min(static_cast<int>(y), previous.height - 2);
    const double fx = x - x0, fy = y - y0;
    const double there = (Luma(previous, x0, y0) * (1 - fx) + Luma(previous, x0 + 1, y0) * fx) * (1 - fy) +
                         (Luma(previous, x0, y0 + 1) * (1 - fx) + Luma(previous, x0 + 1, y0 + 1) * fx) * fy;
    *sum += std::abs(Luma(current, p.x(), p.y()) - there);
    ++*count;
  }
}

std::vector<Eigen::Vector2i> CropSeamPixels(int width, int height, const Eigen::Vector2d& previous_centre, double blend_px) {
  std::vector<Eigen::Vector2i> seam;
  const Eigen::Vector2d c = Centre(width, height), d = c - previous_centre;
  if (d.norm() < 1e-9) return seam;
  const Eigen::Vector2d n = d.normalized(), mid = 0.5 * (c + previous_centre);
  const double half = std::max(0.5 * blend_px, 1.0);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      if (std::abs(n.dot(Eigen::Vector2d(u, v) - mid)) <= half) seam.emplace_back(u, v);
    }
  }
  return seam;
}

TiledMosaic::TiledMosaic(int tile_width, int tile_height, std::filesystem::path folder)
    : tile_w_(tile_width), tile_h_(tile_height), folder_(std::move(folder)) {
  if (tile_w_ <= 0 || tile_h_ <= 0) throw core::RuntimeError("TiledMosaic: tiles must have a positive size");
}

TiledMosaic::Tile& TiledMosaic::TileAt(int row, int col) {
  const auto key = std::make_pair(row, col);
  auto it = live_.find(key);
  if (it != live_.end()) return it->second;
  Tile t;
  if (on_disk_.count(key)) {
    t.rgba = core::ReadPng(folder_ / TileName(row, col));
  } else {
    t.rgba = core::Image::Make(tile_w_, tile_h_, 4);
  }
  return live_.emplace(key, std::move(t)).first->second;
}

void TiledMosaic::Paste(const core::Image& frame, const Eigen::Vector2i& origin, const std::vector<float>& alpha,
                        const std::vector<std::uint8_t>* valid) {
  const int c0 = FloorDiv(origin.x(), tile_w_), c1 = FloorDiv(origin.x() + frame.width - 1, tile_w_);
  const int r0 = FloorDiv(origin.y(), tile_h_), r1 = FloorDiv(origin.y() + frame.height - 1, tile_h_);
  for (int row = r0; row <= r1; ++row) {
    for (int col = c0; col <= c1; ++col) {
      core::Image& tile = TileAt(row, col).rgba;
      const int tx = col * tile_w_, ty = row * tile_h_;
      const int u0 = std::max(0, tx - origin.x()), u1 = std::min(frame.width, tx + tile_w_ - origin.x());
      const int v0 = std::max(0, ty - origin.y()), v1 = std::min(frame.height, ty + tile_h_ - origin.y());
      for (int v = v0; v < v1; ++v) {
        for (int u = u0; u < u1; ++u) {
          if (valid && !(*valid)[static_cast<size_t>(v) * frame.width + u]) continue;
          std::uint8_t* out = tile.Pixel8(origin.x() + u - tx, origin.y() + v - ty);
          const std::uint8_t* in = &frame.data[(static_cast<size_t>(v) * frame.width + u) * frame.channels];
          const float a = out[3] == 0 ? 1.0f : alpha[static_cast<size_t>(v) * frame.width + u];
          for (int c = 0; c < 3; ++c) {
            out[c] = static_cast<std::uint8_t>(std::lround(a * in[c] + (1.0f - a) * out[c]));
          }
          out[3] = 255;
        }
      }
    }
  }
  // Lengthy mosaics: keep at most the columns this frame touches once the live span passes
  // twice the tile width.
  if (!folder_.empty() && !live_.empty()) {
    int lo = c0, hi = c1;
    for (const auto& [key, tile] : live_) lo = std::min(lo, key.second), hi = std::max(hi, key.second);
    if ((hi - lo + 1) * tile_w_ > 2 * tile_w_) Flush(c0, c1);
  }
}

void TiledMosaic::Flush(int keep_col_min, int keep_col_max) {
  for (auto it = live_.begin(); it != live_.end();) {
    const auto [row, col] = it->first;
    if (col >= keep_col_min && col <= keep_col_max) {
      ++it;
      continue;
    }
    const auto png = core::EncodePng(it->second.rgba);
    core::WriteFileAtomic(folder_ / TileName(row, col), std::string(png.begin(), png.end()));
    on_disk_.insert(it->first);
    ++tiles_written_;
    it = live_.erase(it);
  }
}

std::vector<std::string> TiledMosaic::Finish() {
  if (!folder_.empty()) Flush(1, 0);  // keeps nothing
  std::vector<std::string> names;
  for (const auto& [row, col] : on_disk_) names.push_back(TileName(row, col));
  std::sort(names.begin(), names.end());
  return names;
}

namespace {

std::pair<core::Image, Eigen::Vector2i> Assemble(const std::map<std::pair<int, int>, core::Image>& tiles, int tw, int th) {
  if (tiles.empty()) return {core::Image::Make(1, 1, 4), Eigen::Vector2i::Zero()};
  int r0 = tiles.begin()->first.first, r1 = r0, c0 = tiles.begin()->first.second, c1 = c0;
  for (const auto& [key, image] : tiles) {
    r0 = std::min(r0, key.first), r1 = std::max(r1, key.first);
    c0 = std::min(c0, key.second), c1 = std::max(c1, key.second);
  }
  core::Image whole = core::Image::Make((c1 - c0 + 1) * tw, (r1 - r0 + 1) * th, 4);
  for (const auto& [key, image] : tiles) {
    for (int y = 0; y < th; ++y) {
      const std::uint8_t* src = &image.data[static_cast<size_t>(y) * tw * 4];
      std::copy(src, src + tw * 4, whole.Pixel8((key.second - c0) * tw, (key.first - r0) * th + y));
    }
  }
  return {std::move(whole), Eigen::Vector2i(c0 * tw, r0 * th)};
}

}  // namespace

std::pair<core::Image, Eigen::Vector2i> TiledMosaic::Whole() {
  std::map<std::pair<int, int>, core::Image> tiles;
  for (const auto& [key, tile] : live_) tiles[key] = tile.rgba;
  for (const auto& key : on_disk_) {
    if (!tiles.count(key)) tiles[key] = core::ReadPng(folder_ / TileName(key.first, key.second));
  }
  return Assemble(tiles, tile_w_, tile_h_);
}

std::pair<core::Image, Eigen::Vector2i> JoinTiles(const std::filesystem::path& folder, int tile_width, int tile_height) {
  std::map<std::pair<int, int>, core::Image> tiles;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    int row = 0, col = 0, used = 0;
    if (std::sscanf(name.c_str(), "r%d_c%d.png%n", &row, &col, &used) != 2 || used != static_cast<int>(name.size())) {
      continue;  // not a tile
    }
    core::Image image = core::ReadPng(entry.path());
    if (image.width != tile_width || image.height != tile_height || image.channels != 4) {
      throw core::InputError(
          core::Problem{entry.path().string(), 0, 0, "",
                        "a tile must be " + std::to_string(tile_width) + "×" + std::to_string(tile_height) + " RGBA"});
    }
    tiles[{row, col}] = std::move(image);
  }
  return Assemble(tiles, tile_width, tile_height);
}

}  // namespace grove::algos
