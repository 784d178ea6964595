// The active mesh on synthetic point sets with known motion (the dissertation's Fig 6-3 set-up).
#include "algos/tracking/active_mesh.h"
#include "algos/tracking/active_tree.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/rng.h"

namespace grove::algos {
namespace {

using Eigen::Vector2d;

std::vector<Vector2d> Scatter(int n, std::uint64_t seed) {
  core::Rng rng(seed);
  std::vector<Vector2d> p;
  for (int i = 0; i < n; ++i) p.emplace_back(rng.Uniform(0, 640), rng.Uniform(0, 480));
  return p;
}

// The sinusoidal camera motion of Fig 6-3: the whole image shifts along a 2D sinusoid.
Vector2d Shift(int k) { return Vector2d(3.0 * k, 40.0 * std::sin(2 * std::numbers::pi * k / 20.0)); }

TEST(ActiveMeshTest, FollowsATranslationAndASinusoidExactly) {
  const std::vector<Vector2d> start = Scatter(200, 1);
  ActiveMesh mesh(start);
  ASSERT_EQ(mesh.neighbours().size(), 200u);
  for (const auto& n : mesh.neighbours()) EXPECT_GE(n.size(), 2u);
  for (int k = 1; k <= 40; ++k) {
    std::vector<std::optional<Vector2d>> measured;
    for (const Vector2d& p : start) measured.emplace_back(p + Shift(k));
    mesh.Step(measured);
    for (size_t i = 0; i < start.size(); ++i) {
      ASSERT_LT((mesh.positions()[i] - (start[i] + Shift(k))).norm(), 1e-9) << k << " " << i;
      EXPECT_EQ(mesh.states()[i], TrackState::kTracked);
    }
  }
}

TEST(ActiveMeshTest, OccludedNodesKeepOnTheTruePathWithTheMesh) {
  const std::vector<Vector2d> start = Scatter(300, 2);
  ActiveMesh mesh(start);
  core::Rng rng(3);
  int held = 0;
  for (int k = 1; k <= 40; ++k) {
    std::vector<std::optional<Vector2d>> measured;
    for (size_t i = 0; i < start.size(); ++i) {
      // 10 % of the features vanish for frames 10 … 25; the rest are measured exactly.
      const bool occluded = k >= 10 && k <= 25 && i % 10 == 0;
      measured.emplace_back(occluded ? std::nullopt : std::optional<Vector2d>(start[i] + Shift(k)));
    }
    mesh.Step(measured);
    for (size_t i = 0; i < start.size(); ++i) {
      held += mesh.states()[i] == TrackState::kHeld;
      EXPECT_LT((mesh.positions()[i] - (start[i] + Shift(k))).norm(), 1e-9) << k << " " << i;
    }
  }
  EXPECT_EQ(held, 30 * 16);
}

// Noisy flow, measured as Lucas–Kanade measures it: the displacement from where the tracker
// stood. A lone feature's chained flow drifts as a random walk (σ √k); a mesh node takes its
// neighbours' flows, so it drifts too (the dissertation's Fig 6-14 A: errors accumulate) but
// less.
TEST(ActiveMeshTest, NoisyFlowDriftsLessThanAChainedFeatureAndIsolatedNodesAreLost) {
  const std::vector<Vector2d> start = Scatter(300, 4);
  ActiveMesh mesh(start);
  std::vector<Vector2d> chained = start;
  core::Rng rng(5);
  double mesh_rms = 0.0, chained_rms = 0.0, mesh_rms_5 = 0.0;
  for (int k = 1; k <= 20; ++k) {
    const Vector2d flow = Shift(k) - Shift(k - 1);
    std::vector<std::optional<Vector2d>> measured;
    for (size_t i = 0; i < start.size(); ++i) {
      measured.emplace_back(mesh.positions()[i] + flow + 2.0 * Vector2d(rng.Normal(), rng.Normal()));
      chained[i] += flow + 2.0 * Vector2d(rng.Normal(), rng.Normal());
    }
    mesh.Step(measured);
    double m2 = 0.0, c2 = 0.0;
    for (size_t i = 0; i < start.size(); ++i) {
      m2 += (mesh.positions()[i] - (start[i] + Shift(k))).squaredNorm();
      c2 += (chained[i] - (start[i] + Shift(k))).squaredNorm();
    }
    mesh_rms = std::sqrt(m2 / start.size()), chained_rms = std::sqrt(c2 / start.size());
    if (k == 5) mesh_rms_5 = mesh_rms;
  }
  EXPECT_NEAR(chained_rms, 2.0 * std::sqrt(2.0 * 20), 1.0);  // σ √(2k) for 2D noise
  EXPECT_LT(mesh_rms, 0.5 * chained_rms);
  EXPECT_GT(mesh_rms, mesh_rms_5);  // it accumulates all the same
  // With nothing measured, every node is lost.
  mesh.Step(std::vector<std::optional<Vector2d>>(start.size()));
  for (TrackState s : mesh.states()) EXPECT_EQ(s, TrackState::kLost);
}

}  // namespace
}  // namespace grove::algos

namespace grove::algos {
namespace {

// Three layers as a pyramid gives them: many fine features, fewer coarse ones.
std::vector<std::vector<Eigen::Vector2d>> Layers(std::uint64_t seed) {
  return {Scatter(240, seed), Scatter(60, seed + 1), Scatter(15, seed + 2)};
}

TEST(ActiveTreeTest, EachFeatureHangsFromTheNearestFeatureOfTheLayerAbove) {
  const auto layers = Layers(7);
  const ActiveTree tree(layers);
  ASSERT_EQ(tree.size(), 315u);
  for (size_t i = 0; i < tree.size(); ++i) {
    const int l = tree.layers()[i];
    if (l == 2) {
      EXPECT_EQ(tree.parents()[i], -1);
      continue;
    }
    const int p = tree.parents()[i];
    ASSERT_GE(p, 0);
    EXPECT_EQ(tree.layers()[p], l + 1);
    for (const Vector2d& other : layers[l + 1]) {
      EXPECT_LE((tree.positions()[p] - tree.positions()[i]).norm(), (other - tree.positions()[i]).norm() + 1e-12);
    }
  }
}

TEST(ActiveTreeTest, FollowsTheSinusoidAndHoldsHiddenNodesOnTheTruePath) {
  const auto layers = Layers(8);
  ActiveTree tree(layers);
  std::vector<Vector2d> start;
  for (const auto& l : layers) start.insert(start.end(), l.begin(), l.end());
  int held = 0;
  for (int k = 1; k <= 40; ++k) {
    std::vector<std::optional<Vector2d>> measured;
    for (size_t i = 0; i < start.size(); ++i) {
      const bool hidden = k >= 10 && k <= 25 && i % 7 == 0 && tree.layers()[i] < 2;  // lower nodes only
      measured.emplace_back(hidden ? std::nullopt : std::optional<Vector2d>(start[i] + Shift(k)));
    }
    tree.Step(measured);
    for (size_t i = 0; i < start.size(); ++i) {
      held += tree.states()[i] == TrackState::kHeld;
      ASSERT_LT((tree.positions()[i] - (start[i] + Shift(k))).norm(), 1e-9) << k << " " << i;
    }
  }
  EXPECT_GT(held, 0);
  tree.Step(std::vector<std::optional<Vector2d>>(start.size()));
  for (TrackState s : tree.states()) EXPECT_EQ(s, TrackState::kLost);
}

}  // namespace
}  // namespace grove::algos
