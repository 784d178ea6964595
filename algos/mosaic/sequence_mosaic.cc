#include "algos/mosaic/sequence_mosaic.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <numbers>
#include <Eigen/Geometry>

#include "core/pose.h"
#include "algos/features/matching.h"
#include "algos/mosaic/crop_edge.h"

namespace grove::algos {
namespace {

constexpr double kMaxMosaicPx = 40000.0;  // a chain that grows beyond this has diverged
constexpr int kBorderPx = 4;              // a chained frame's seam band

using Clock = std::chrono::steady_clock;

double MsSince(Clock::time_point start, size_t frames) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count() / std::max<size_t>(frames, 1);
}

}  // namespace

namespace {

// Frame k's content shift from frame k − 1 (none for frame 0, or where it could not be measured).
using Shifts = std::vector<std::optional<Eigen::Vector2d>>;

Shifts MeasureShifts(const std::vector<core::Image>& frames, int features) {
  Shifts shifts(frames.size());
  for (size_t k = 1; k < frames.size(); ++k) shifts[k] = FrameShift(frames[k - 1], frames[k], features);
  return shifts;
}

// The crop-edge mosaic of frames whose shifts are measured; ms_per_frame counts the pasting only.
MosaicRun CropEdgeFromShifts(const std::vector<core::Image>& frames, const Shifts& shifts, int first, const MosaicOptions& o,
                             const std::filesystem::path& folder, double level_rad) {
  MosaicRun run;
  run.method = "crop_edge";
  run.level_deg = core::Degrees(level_rad);
  if (frames.empty()) return run;
  const auto start = Clock::now();
  if (!folder.empty()) std::filesystem::create_directories(folder);
  TiledMosaic mosaic(o.tile_width, o.tile_height, folder);
  const int w = frames[0].width, h = frames[0].height;
  const Eigen::Vector2d centre((w - 1) / 2.0, (h - 1) / 2.0);
  // Levelling: frame pixel p → centre + turn · (p − centre), and each measured shift turned alike.
  const Eigen::Matrix2d turn = Eigen::Rotation2Dd(-level_rad).toRotationMatrix();
  cv::Mat to_level(2, 3, CV_64F);
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 2; ++c) to_level.at<double>(r, c) = turn(r, c);
    to_level.at<double>(r, 2) = (centre - turn * centre)[r];
  }
  std::vector<std::uint8_t> valid;  // the turned frame's own pixels (one pixel in from its edge)
  if (level_rad != 0.0) {
    const cv::Mat ones(h, w, CV_8UC1, cv::Scalar(1));
    cv::Mat turned;
    cv::warpAffine(ones, turned, to_level, ones.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT, cv::Scalar(0));
    cv::erode(turned, turned, cv::Mat::ones(3, 3, CV_8UC1));
    valid.assign(turned.data, turned.data + static_cast<size_t>(w) * h);
  }
  std::vector<core::Image> levelled;  // the last two turned frames (for the seam discord)
  Eigen::Vector2d offset = Eigen::Vector2d::Zero(), shift = Eigen::Vector2d::Zero();
  Eigen::Vector2i placed = Eigen::Vector2i::Zero();
  double discord = 0.0;
  long discord_n = 0;
  for (size_t k = 0; k < frames.size(); ++k) {
    std::optional<Eigen::Vector2d> previous;
    if (k > 0) {
      const std::optional<Eigen::Vector2d>& measured = shifts[k];
      if (measured) shift = turn * *measured;  // else: the last motion again
      run.lost_pairs += !measured;
      offset -= shift;  // the content moved by `shift`: the camera by its negative
    }
    const Eigen::Vector2i at(static_cast<int>(std::lround(offset.x())), static_cast<int>(std::lround(offset.y())));
    if (k > 0) previous = centre + (placed - at).cast<double>();
    const core::Image* frame = &frames[k];
    if (level_rad != 0.0) {
      if (levelled.size() == 2) levelled.erase(levelled.begin());
      levelled.push_back(core::Image::Make(w, h, 3));
      const cv::Mat in(h, w, CV_8UC3, const_cast<std::uint8_t*>(frames[k].data.data()));
      cv::Mat out(h, w, CV_8UC3, levelled.back().data.data());
      cv::warpAffine(in, out, to_level, in.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
      frame = &levelled.back();
    }
    if (k > 0) {
      const core::Image& last = level_rad != 0.0 ? levelled.front() : frames[k - 1];
      Eigen::Matrix3d to_previous = Eigen::Matrix3d::Identity();
      to_previous.block<2, 1>(0, 2) = (at - placed).cast<double>();
      AddSeamDiscord(last, *frame, to_previous, CropSeamPixels(w, h, *previous, o.blend_px), &discord, &discord_n);
    }
    mosaic.Paste(*frame, at, CropAlpha(w, h, previous, o.blend_px), valid.empty() ? nullptr : &valid);
    placed = at;
    run.frames.push_back(first + static_cast<int>(k));
    run.centres.push_back(offset + centre);
  }
  mosaic.Finish();
  if (discord_n > 0) run.seam_discord = discord / static_cast<double>(discord_n);
  run.tiles = mosaic.tiles_written();
  run.ms_per_frame = MsSince(start, frames.size());
  std::tie(run.mosaic, run.origin) = mosaic.Whole();
  return run;
}

}  // namespace

MosaicRun CropEdgeMosaic(const std::vector<core::Image>& frames, int first, const MosaicOptions& o,
                         const std::filesystem::path& folder, double level_rad) {
  const auto start = Clock::now();
  MosaicRun run = CropEdgeFromShifts(frames, MeasureShifts(frames, o.features), first, o, folder, level_rad);
  run.ms_per_frame = MsSince(start, frames.size());
  return run;
}

namespace {

cv::Mat AsMat(const core::Image& image) {
  return cv::Mat(image.height, image.width, image.channels == 4 ? CV_8UC4 : CV_8UC3,
                 const_cast<std::uint8_t*>(image.data.data()));
}

MosaicRun HomographyChainRun(const std::vector<core::Image>& frames, int first, const MosaicOptions& o) {
  MosaicRun run;
  run.method = "homography_chain";
  const auto start = Clock::now();
  const int w = frames[0].width, h = frames[0].height;
  MatchingOptions m;
  m.max_features = o.features;
  std::vector<cv::Matx33d> to_mosaic(frames.size(), cv::Matx33d::eye());  // frame k → frame 0
  cv::Matx33d step = cv::Matx33d::eye();                                  // frame k → frame k − 1, the last one measured
  std::vector<Eigen::Vector2i> border;                                    // the pixels within kBorderPx of a frame's edge
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      if (std::min({u, v, w - 1 - u, h - 1 - v}) < kBorderPx) border.emplace_back(u, v);
    }
  }
  double discord = 0.0;
  long discord_n = 0;
  for (size_t k = 1; k < frames.size(); ++k) {
    const std::vector<Eigen::Vector2d> corners = DetectCorners(frames[k - 1], m);
    const auto tracked = TrackPoints(frames[k - 1], frames[k], corners, m);
    std::vector<cv::Point2f> from, to;
    for (size_t i = 0; i < corners.size(); ++i) {
      if (!tracked[i]) continue;
      to.emplace_back(static_cast<float>(corners[i].x()), static_cast<float>(corners[i].y()));
      from.emplace_back(static_cast<float>(tracked[i]->x()), static_cast<float>(tracked[i]->y()));
    }
    cv::Mat hk;
    if (from.size() >= 8) hk = cv::findHomography(from, to, cv::RANSAC, 3.0);
    if (hk.empty()) {
      ++run.lost_pairs;  // the last motion again
    } else {
      step = cv::Matx33d(hk);
    }
    to_mosaic[k] = to_mosaic[k - 1] * step;
    // The seam: the new frame's border band, laid over the last frame.
    Eigen::Matrix3d to_previous;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) to_previous(r, c) = step(r, c);
    }
    AddSeamDiscord(frames[k - 1], frames[k], to_previous, border, &discord, &discord_n);
  }
  if (discord_n > 0) run.seam_discord = discord / static_cast<double>(discord_n);
  // The canvas: every warped frame corner.
  double x0 = 0, y0 = 0, x1 = w, y1 = h;
  const std::array<cv::Vec3d, 4> corners = {cv::Vec3d(0, 0, 1), cv::Vec3d(w, 0, 1), cv::Vec3d(w, h, 1), cv::Vec3d(0, h, 1)};
  std::vector<std::array<double, 4>> boxes;
  for (size_t k = 0; k < frames.size(); ++k) {
    std::array<double, 4> box = {1e18, 1e18, -1e18, -1e18};
    for (const cv::Vec3d& c : corners) {
      const cv::Vec3d p = to_mosaic[k] * c;
      if (!(p[2] > 1e-9)) {
        box = {std::nan(""), 0, 0, 0};
        break;
      }
      box[0] = std::min(box[0], p[0] / p[2]), box[1] = std::min(box[1], p[1] / p[2]);
      box[2] = std::max(box[2], p[0] / p[2]), box[3] = std::max(box[3], p[1] / p[2]);
    }
    if (!std::isfinite(box[0]) || box[2] - box[0] > kMaxMosaicPx || box[3] - box[1] > kMaxMosaicPx) {
      run.status = "diverged at frame " + std::to_string(first + static_cast<int>(k));
      run.ms_per_frame = MsSince(start, frames.size());
      return run;
    }
    boxes.push_back(box);
    x0 = std::min(x0, box[0]), y0 = std::min(y0, box[1]), x1 = std::max(x1, box[2]), y1 = std::max(y1, box[3]);
  }
  if (x1 - x0 > kMaxMosaicPx || y1 - y0 > kMaxMosaicPx) {
    run.status = "diverged: the mosaic would span " + std::to_string(static_cast<long>(x1 - x0)) + " px";
    run.ms_per_frame = MsSince(start, frames.size());
    return run;
  }
  run.origin = {static_cast<int>(std::floor(x0)), static_cast<int>(std::floor(y0))};
  run.mosaic = core::Image::Make(static_cast<int>(std::ceil(x1)) - run.origin.x() + 1,
                                 static_cast<int>(std::ceil(y1)) - run.origin.y() + 1, 4);
  cv::Mat canvas = AsMat(run.mosaic);
  const cv::Mat white(h, w, CV_8UC1, cv::Scalar(255));
  for (size_t k = 0; k < frames.size(); ++k) {
    // Each frame warped into its own box of the canvas, then laid over what is there.
    const int bx = static_cast<int>(std::floor(boxes[k][0])) - run.origin.x();
    const int by = static_cast<int>(std::floor(boxes[k][1])) - run.origin.y();
    const int bw = std::min(canvas.cols - bx, static_cast<int>(std::ceil(boxes[k][2] - boxes[k][0])) + 2);
    const int bh = std::min(canvas.rows - by, static_cast<int>(std::ceil(boxes[k][3] - boxes[k][1])) + 2);
    const cv::Matx33d shift(1, 0, -(bx + run.origin.x()), 0, 1, -(by + run.origin.y()), 0, 0, 1);
    cv::Mat warped, mask;
    cv::warpPerspective(AsMat(frames[k]), warped, cv::Mat(shift * to_mosaic[k]), cv::Size(bw, bh), cv::INTER_LINEAR,
                        cv::BORDER_CONSTANT);
    cv::warpPerspective(white, mask, cv::Mat(shift * to_mosaic[k]), cv::Size(bw, bh), cv::INTER_NEAREST, cv::BORDER_CONSTANT);
    cv::Mat roi = canvas(cv::Rect(bx, by, bw, bh));
    cv::Mat rgba;
    cv::cvtColor(warped, rgba, cv::COLOR_RGB2RGBA);
    rgba.copyTo(roi, mask);
    const cv::Vec3d c = to_mosaic[k] * cv::Vec3d((w - 1) / 2.0, (h - 1) / 2.0, 1.0);
    run.frames.push_back(first + static_cast<int>(k));
    run.centres.emplace_back(c[0] / c[2], c[1] / c[2]);
  }
  run.ms_per_frame = MsSince(start, frames.size());
  return run;
}

}  // namespace

MosaicRun HomographyChainMosaic(const std::vector<core::Image>& frames, int first, const MosaicOptions& o) {
  return HomographyChainRun(frames, first, o);
}

namespace {

MosaicRun OpenCvScansRun(const std::vector<core::Image>& frames, int first, const MosaicOptions& o) {
  MosaicRun run;
  run.method = "opencv_scans";
  const auto start = Clock::now();
  std::vector<core::Image> subset;
  for (size_t k = 0; k < frames.size(); k += static_cast<size_t>(o.stitch_every)) {
    subset.push_back(frames[k]);
    run.frames.push_back(first + static_cast<int>(k));
  }
  run.mosaic = StitchScans(subset, &run.status);
  run.ms_per_frame = MsSince(start, frames.size());
  return run;
}

}  // namespace

void MosaicOptions::Visit(core::FieldVisitor& v) {
  v.Boolean("enabled", enabled);
  v.Choice("methods", methods);
  v.Integer("features", features, 8, 100000);
  v.Real("blend_px", blend_px, 0.0, 200.0);
  v.Integer("tile_width", tile_width, 16, 16384);
  v.Integer("tile_height", tile_height, 16, 16384);
  v.Integer("first_frame", first_frame, 0, 1000000);
  v.Integer("max_frames", max_frames, 0, 1000000);
  v.Integer("stitch_every", stitch_every, 1, 1000);
}

void MosaicOptions::Validate() const {
  core::ValidateOptions(*this, "pipeline.mosaic");
}

std::optional<double> GpsLevelAngle(const std::vector<Eigen::Vector2d>& centres, const std::vector<double>& times,
                                    const std::vector<TrackPoint>& track) {
  if (centres.size() < 2 || times.size() != centres.size() || track.size() < 2) return std::nullopt;
  if (times.front() < track.front().t_s || times.back() > track.back().t_s) return std::nullopt;
  // The flow path's slope: y − y0 against x − x0, least squares through the first centre.
  double sxx = 0.0, sxy = 0.0;
  for (const Eigen::Vector2d& c : centres) {
    const Eigen::Vector2d d = c - centres.front();
    sxx += d.x() * d.x(), sxy += d.x() * d.y();
  }
  if (std::abs(centres.back().x() - centres.front().x()) < 50.0 || sxx <= 0.0) return std::nullopt;
  const double flow_angle = std::atan(sxy / sxx);
  // The track at the frames' times (linear between points), its climb against the travel.
  std::vector<Eigen::Vector3d> at;
  size_t j = 0;
  for (double t : times) {
    while (j + 2 < track.size() && track[j + 1].t_s < t) ++j;
    const double span = track[j + 1].t_s - track[j].t_s;
    const double f = span > 0.0 ? std::clamp((t - track[j].t_s) / span, 0.0, 1.0) : 0.0;
    at.push_back(track[j].enu + f * (track[j + 1].enu - track[j].enu));
  }
  Eigen::Vector2d heading = (at.back() - at.front()).head<2>();
  if (heading.norm() < 0.5) return std::nullopt;
  heading.normalize();
  double sss = 0.0, ssh = 0.0;
  for (const Eigen::Vector3d& p : at) {
    const double s = heading.dot((p - at.front()).head<2>()), h = p.z() - at.front().z();
    sss += s * s, ssh += s * h;
  }
  const double climb = std::atan(ssh / sss);
  // Image x along the travel or against it: the climb turns the path by ∓climb.
  const double travel_sign = centres.back().x() > centres.front().x() ? 1.0 : -1.0;
  return flow_angle - (-travel_sign * climb);
}

std::vector<MosaicRun> MosaicSequence(const core::CameraRecording& rec, const MosaicOptions& o,
                                      const std::filesystem::path& tile_folder, const std::vector<TrackPoint>& track) {
  o.Validate();
  const std::vector<core::Image> frames = core::LoadFrames(rec, o.first_frame, o.max_frames);
  std::vector<MosaicRun> runs;
  if (frames.size() < 2) return runs;
  const bool all = o.methods == MosaicMethods::kAll, gps_only = o.methods == MosaicMethods::kCropEdgeGps;
  if (all || o.methods == MosaicMethods::kCropEdge || gps_only) {
    // One measurement of the flow for both: the levelled mosaic turns the same shifts.
    const auto start = Clock::now();
    const Shifts shifts = MeasureShifts(frames, o.features);
    const double measure_ms = MsSince(start, frames.size());
    MosaicRun plain = CropEdgeFromShifts(frames, shifts, o.first_frame, o, gps_only ? "" : tile_folder, 0.0);
    plain.ms_per_frame += measure_ms;
    if (all || gps_only) {
      std::vector<double> times;
      for (int f : plain.frames) times.push_back(rec.reported_poses.at(static_cast<size_t>(f)).t_s);
      if (const auto level = GpsLevelAngle(plain.centres, times, track)) {
        runs.push_back(CropEdgeFromShifts(frames, shifts, o.first_frame, o, {}, *level));
        runs.back().method = "crop_edge_gps";
        runs.back().ms_per_frame += measure_ms;
      }
    }
    if (!gps_only) runs.insert(runs.begin(), std::move(plain));
  }
  if (all || o.methods == MosaicMethods::kHomographyChain) runs.push_back(HomographyChainRun(frames, o.first_frame, o));
  if (all || o.methods == MosaicMethods::kOpencvScans) runs.push_back(OpenCvScansRun(frames, o.first_frame, o));
  return runs;
}

}  // namespace grove::algos
