// The interest-point manager's events on scripted point sets with known answers.
#include "algos/recon/interest_points.h"

#include <gtest/gtest.h>

namespace grove::algos {
namespace {

using E = PointEvent;

InterestPointOptions Small() {
  InterestPointOptions o;
  o.width = 100, o.height = 80;
  o.target_points = 4;
  o.min_base_points = 3;
  o.stability_window = 3;
  return o;
}

std::map<int, Eigen::Vector2d> Moved(const InterestPointManager& m, const Eigen::Vector2d& by) {
  std::map<int, Eigen::Vector2d> out;
  for (const auto& [id, p] : m.interest_points()) out[id] = p.pixel + by;
  return out;
}

TEST(InterestPointManagerTest, NewPointsAreTheCandidatesFarthestFromTheExistingOnes) {
  InterestPointManager m(Small());
  // Two points on the right; the camera moves left so the empty area opens on the left (Fig 8-4).
  EXPECT_EQ(m.Select(0, {{80, 40}, {80, 20}}), (std::vector<int>{0, 1}));
  const std::vector<int> added = m.Select(1, {{70, 40}, {20, 40}, {40, 40}, {22, 42}, {79, 21}});
  // Target 4: two more — the leftmost (60 px away), then the middle one (40 px); (22, 42) is
  // farther than the middle one but within min_distance of (20, 40), taken first; (79, 21) overlaps.
  ASSERT_EQ(added, (std::vector<int>{2, 3}));
  EXPECT_EQ(m.interest_points().at(2).pixel, Eigen::Vector2d(20, 40));
  EXPECT_EQ(m.interest_points().at(3).pixel, Eigen::Vector2d(40, 40));
  EXPECT_TRUE(m.Select(2, {{5, 5}}).empty());  // CF is full
  EXPECT_EQ(m.events().size(), 4u);
  EXPECT_EQ(m.events().back(), (PointEventRecord{1, E::kSelected, 3}));
}

TEST(InterestPointManagerTest, LostOverlappingAndEdgeBandPointsAreRemoved) {
  InterestPointManager m(Small());
  m.Select(0, {{12, 40}, {50, 40}, {58, 40}, {95, 40}});  // ids 0..3
  EXPECT_EQ(m.interest_points().size(), 4u);
  // Everything moves 3 px left; id 1 is lost by the tracker.
  std::map<int, Eigen::Vector2d> tracked = Moved(m, {-3, 0});
  tracked.erase(1);
  tracked[2] = {55, 41};
  m.Track(1, tracked);
  ASSERT_EQ(m.events().size(), 5u);
  EXPECT_EQ(m.events()[4], (PointEventRecord{1, E::kRemovedLost, 1}));
  // (9, 40) is outside the 8 px band; (92, 40) sits by the right edge, but the flow moves away.
  EXPECT_EQ(m.interest_points().size(), 3u);
  // A faster move widens the band to the fastest point's 12 px: id 0 at x = 7 goes; the right
  // edge is not in the flow's way.
  std::map<int, Eigen::Vector2d> fast = Moved(m, {-2, 0});
  fast[2] = {43, 41};  // this one moved 12 px
  m.Track(2, fast);
  EXPECT_EQ(m.events().back(), (PointEventRecord{2, E::kRemovedEdge, 0}));  // at x = 7 < 12
  EXPECT_TRUE(m.interest_points().count(2));
  EXPECT_TRUE(m.interest_points().count(3));
  // Two points closing in: the younger goes.
  m.Select(3, {{40, 20}});  // id 4
  std::map<int, Eigen::Vector2d> close = Moved(m, {-1, 0});
  close[4] = {38, 37};  // 5.7 px from id 2 at (42, 41)
  m.Track(3, close);
  EXPECT_EQ(m.events().back(), (PointEventRecord{3, E::kRemovedOverlap, 4}));
  EXPECT_TRUE(m.interest_points().count(2));
  // A candidate inside the band on the flow's side is not selected.
  EXPECT_TRUE(m.Select(4, {{3, 60}}).empty());
}

TEST(InterestPointManagerTest, ConvergedCandidatesBecomeBaseVerticesAndLeaveWithTheirPoint) {
  InterestPointManager m(Small());
  m.Select(0, {{20, 20}, {50, 20}, {80, 20}, {50, 60}});  // ids 0..3
  EXPECT_EQ(m.base_frame(), -1);
  // Frame 1: id 3 reprojects 9 px off: removed; the rest become candidates.
  m.Reproject(1, {{0, 1.0}, {1, 2.0}, {2, 1.5}, {3, 9.0}});
  EXPECT_FALSE(m.interest_points().count(3));
  EXPECT_EQ(m.candidates(), (std::set<int>{0, 1, 2}));
  EXPECT_TRUE(m.base_points().empty());
  // Frames 2, 3: ids 0 and 1 converge (stability 0 and 0.18 px), id 2 fluctuates (2.45 px > 1).
  m.Reproject(2, {{0, 1.0}, {1, 2.1}, {2, 4.5}});
  m.Reproject(3, {{0, 1.0}, {1, 2.2}, {2, 0.2}});
  EXPECT_TRUE(m.base_points().empty()) << "only 2 converged of the 3 needed";
  m.Select(3, {{80, 60}});  // id 4
  for (int f = 4; f <= 6; ++f) m.Reproject(f, {{0, 1.0}, {1, 2.2}, {4, 0.5}});
  EXPECT_EQ(m.base_frame(), 6);
  ASSERT_EQ(m.base_points().size(), 3u);
  EXPECT_TRUE(m.base_points().count(0) && m.base_points().count(1) && m.base_points().count(4));
  EXPECT_EQ(m.base_points().at(4), Eigen::Vector2d(80, 60));  // where it was in the base frame
  EXPECT_EQ(m.candidates(), (std::set<int>{2}));
  // A base point the tracker loses leaves BM too.
  std::map<int, Eigen::Vector2d> tracked = Moved(m, {1, 0});
  tracked.erase(1);
  m.Track(7, tracked);
  EXPECT_EQ(m.events()[m.events().size() - 2], (PointEventRecord{7, E::kRemovedLost, 1}));
  EXPECT_EQ(m.events().back(), (PointEventRecord{7, E::kBaseRemoved, 1}));
  EXPECT_EQ(m.base_points().size(), 2u);
}

TEST(InterestPointManagerTest, StabilityIsTheDriftPlusTheSpread) {
  EXPECT_EQ(InterestPointManager::Stability({2.0, 2.0, 2.0}), 0.0);
  EXPECT_NEAR(InterestPointManager::Stability({1.0, 2.0, 3.0}), 1.0 + std::sqrt(2.0 / 3.0), 1e-12);
  EXPECT_TRUE(std::isinf(InterestPointManager::Stability({1.0})));
}

}  // namespace
}  // namespace grove::algos
