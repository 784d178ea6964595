// The dissertation's interest-point manager (ch. 8, Fig 8-3): three sets of tracked points —
// CF, the interest points tracked and reconstructed; BE, the candidates whose reprojection error is
// being judged; BM, the base points that estimate the camera motion against the base frame — and
// the four events that change them: interest-point selection (new points in the empty area
// farthest from the existing ones, Fig 8-4), interest-point removal (lost, overlapping, inside the
// edge band the flow moves them toward, or a reprojection error over the threshold), base-vertex
// selection (candidates whose reprojection error has converged: small differentiation and
// standard deviation over a window) and base-vertex removal. Ids are the manager's index list.
#pragma once

#include <Eigen/Core>
#include <deque>
#include <map>
#include <set>
#include <vector>

namespace grove::algos {

struct InterestPointOptions {
  int width = 640, height = 480;  // the frame, px
  int target_points = 300;        // CF is topped up to this many
  double min_distance_px = 8.0;   // closer points overlap: the younger is removed
  double edge_band_px = 8.0;      // the dissertation's edge thickness
  // The band thickens to the fastest point's motion (video, where a point near the edge the flow
  // moves toward leaves next frame). False for matchers that search each point afresh, which
  // simply find no match for a point gone.
  bool band_follows_flow = true;
  // The removal threshold is the dissertation's 0.015 in on the CCD (4 px = 0.0124 in there). Its
  // base threshold, 0.02 in (6.45 px), exceeds that, so every kept point would pass; the default
  // here is stricter: 1 px of drift + spread.
  double max_reprojection_px = 4.84;
  double base_stability_px = 1.0;
  int stability_window = 4;  // reprojection-error samples per statistic
  int min_base_points = 8;   // fewer base points than this triggers a base selection
};

enum class PointEvent {
  kSelected,             // into CF
  kRemovedLost,          // the tracker lost it
  kRemovedOverlap,       // within min_distance of an older point
  kRemovedEdge,          // inside the edge band the flow moves it toward
  kRemovedReprojection,  // reprojection error over the threshold
  kCandidate,            // into BE: it has a reconstructed vertex being judged
  kBaseSelected,         // into BM (the base frame is captured)
  kBaseRemoved,          // out of BM: removed from CF
};

struct PointEventRecord {
  int frame = 0;
  PointEvent event = PointEvent::kSelected;
  int id = 0;
  bool operator==(const PointEventRecord&) const = default;
};

struct InterestPoint {
  Eigen::Vector2d pixel;
  Eigen::Vector2d flow = Eigen::Vector2d::Zero();  // since the previous frame
  int first_frame = 0;
  std::deque<double> reprojection_px;  // the last stability_window samples
};

class InterestPointManager {
 public:
  explicit InterestPointManager(const InterestPointOptions& options) : options_(options) {}

  // Frame `frame`'s tracked positions by id; an id of CF that is absent was lost. Applies the
  // removal rules (lost, edge band, overlap).
  void Track(int frame, const std::map<int, Eigen::Vector2d>& tracked);
  // Interest-point selection: tops CF up to target_points from `candidates`, those farthest from
  // the existing points first (none within min_distance of a kept point or in the edge band).
  // Returns the new ids.
  std::vector<int> Select(int frame, const std::vector<Eigen::Vector2d>& candidates);
  // The reprojection errors of this frame's reconstructed vertices by id: removal over the
  // threshold, the candidates' statistics, and base selection when BM runs short.
  void Reproject(int frame, const std::map<int, double>& reprojection_px);

  const std::map<int, InterestPoint>& interest_points() const { return cf_; }  // CF
  const std::set<int>& candidates() const { return be_; }                      // BE
  const std::map<int, Eigen::Vector2d>& base_points() const { return bm_; }    // BM, at the base frame
  int base_frame() const { return base_frame_; }                               // -1 before the first
  const std::vector<PointEventRecord>& events() const { return events_; }
  // The convergence statistic of a sample window: |mean differentiation| + standard deviation.
  static double Stability(const std::deque<double>& samples);

 private:
  void Remove(int frame, int id, PointEvent why);
  bool InEdgeBand(const Eigen::Vector2d& p, const Eigen::Vector2d& flow) const;

  InterestPointOptions options_;
  std::map<int, InterestPoint> cf_;
  std::set<int> be_;
  std::map<int, Eigen::Vector2d> bm_;
  int base_frame_ = -1;
  int next_id_ = 0;
  Eigen::Vector2d dominant_flow_ = Eigen::Vector2d::Zero();
  std::vector<PointEventRecord> events_;
};

}  // namespace grove::algos
