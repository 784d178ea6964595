// The active mesh on synthetic point sets with known motion (the dissertation's Fig 6-3 set-up).
#include "algos/tracking/active_mesh.h"
#include "algos/tracking/active_tree.h"

#include <gtest/gtest.h>

#include <array>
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
Vector2d Shift(int k) {
  return Vector2d(3.0 * k, 40.0 * std::sin(2 * std::numbers::pi * k / 20.0));
}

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

// Fig 6-4's experiment as the dissertation set it up: 16,384 nodes (a jittered 128 × 128 grid),
// the 2D sinusoidal camera motion, and 10.53, 18.99 and 30.54 % of the nodes removed at random in
// every frame, each measured exactly otherwise. "When an occlusion of over 10 % occurs, the
// estimation diverges": with the normalised α the mesh follows exactly at every one of these
// rates (a node is only lost when none of its neighbours is measured); with α as printed it
// diverges at every rate, none removed included (with ~6 neighbours the first step is a Σβ ≈ 4×
// the motion, and each later step, the change of a force that grows with the error, feeds it:
// median errors of 10⁹–10¹³ px after 19 frames). Neither shows a threshold at 10 %.
TEST(ActiveMeshTest, Fig6_4OcclusionRatesShowNoDivergenceThreshold) {
  core::Rng jitter(21);
  std::vector<Vector2d> start;
  for (int r = 0; r < 128; ++r) {
    for (int c = 0; c < 128; ++c) start.emplace_back(5.0 * c + jitter.Uniform(-1, 1), 5.0 * r + jitter.Uniform(-1, 1));
  }
  ActiveMeshOptions printed;
  printed.alpha = MeshAlpha::kAsPrinted;
  for (double rate : {0.0, 0.1053, 0.1899, 0.3054}) {
    ActiveMesh normalised(start), as_printed(start, printed);
    core::Rng rng(22);
    double worst_normalised = 0.0, median_printed = 0.0;
    int lost = 0;
    for (int k = 1; k <= 19; ++k) {  // the dissertation's 19 frames
      std::vector<std::optional<Vector2d>> measured;
      for (const Vector2d& p : start)
        measured.emplace_back(rng.Uniform() < rate ? std::nullopt : std::optional<Vector2d>(p + Shift(k)));
      normalised.Step(measured), as_printed.Step(measured);
      std::vector<double> printed_error;
      for (size_t i = 0; i < start.size(); ++i) {
        if (normalised.states()[i] != TrackState::kLost) {
          worst_normalised = std::max(worst_normalised, (normalised.positions()[i] - (start[i] + Shift(k))).norm());
        }
        if (as_printed.states()[i] != TrackState::kLost)
          printed_error.push_back((as_printed.positions()[i] - (start[i] + Shift(k))).norm());
      }
      std::nth_element(printed_error.begin(), printed_error.begin() + printed_error.size() / 2, printed_error.end());
      median_printed = printed_error[printed_error.size() / 2];
    }
    for (TrackState s : normalised.states()) lost += s == TrackState::kLost;
    EXPECT_LT(worst_normalised, 1e-9) << rate;
    EXPECT_LT(lost, 0.01 * start.size()) << rate;  // isolated nodes only
    EXPECT_GT(median_printed, 1e6) << rate;        // diverged
  }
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

// Eq 6-3 as printed, on a triangle moving rigidly by t a frame, measured exactly: each node has
// two neighbours (Σβ = 1) and the edges keep their length (γ = 0), so every node shares one
// offset p and S⁽ᵏ⁾ = a (k t − p⁽ᵏ⁻¹⁾): the first step moves by S (α = 1), then each step by the
// change of the force, ‖S⁽ᵏ⁾ − S⁽ᵏ⁻¹⁾‖ along S⁽ᵏ⁾ — the node falls behind. The normalised α
// follows exactly.
TEST(ActiveMeshTest, AlphaAsPrintedMovesByTheChangeOfTheForce) {
  const std::vector<Vector2d> start = {{100, 100}, {220, 110}, {150, 200}};
  const Vector2d t(5.0, -3.0);
  ActiveMeshOptions printed;
  printed.alpha = MeshAlpha::kAsPrinted;
  ActiveMesh mesh(start, printed), normalised(start);
  Vector2d p = Vector2d::Zero(), last_force = Vector2d::Zero();
  for (int k = 1; k <= 10; ++k) {
    std::vector<std::optional<Vector2d>> measured;
    for (const Vector2d& x : start) measured.emplace_back(x + k * t);
    mesh.Step(measured), normalised.Step(measured);
    const Vector2d force = 0.85 * (k * t - p);
    p += (force - last_force).norm() * force.normalized();
    last_force = force;
    for (size_t i = 0; i < start.size(); ++i) {
      ASSERT_LT((mesh.positions()[i] - (start[i] + p)).norm(), 1e-9) << k << " " << i;
      ASSERT_LT((normalised.positions()[i] - (start[i] + k * t)).norm(), 1e-9) << k << " " << i;
    }
    if (k == 1) {
      EXPECT_LT((p - 0.85 * t).norm(), 1e-12);
    }
  }
  EXPECT_GT((10.0 * t - p).norm(), 5.0 * t.norm());  // after 10 frames, more than 5 frames behind
  // A node whose force is zero does not move (α = 0, not 0/0).
  ActiveMesh still(start, printed);
  still.Step({start[0], start[1], start[2]});
  for (size_t i = 0; i < start.size(); ++i) EXPECT_EQ(still.positions()[i], start[i]);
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
  EXPECT_EQ(held, 43 * 16);  // i = 0, 7, …, 294 on the two lower layers (indices 0 … 299), frames 10 … 25
  tree.Step(std::vector<std::optional<Vector2d>>(start.size()));
  for (TrackState s : tree.states()) EXPECT_EQ(s, TrackState::kLost);
}

}  // namespace
}  // namespace grove::algos

namespace grove::algos {
namespace {

// A noise vector uniform in the disk of radius r: bounded, so an error bound can be proved.
Vector2d InDisk(core::Rng& rng, double r) {
  const double angle = rng.Uniform(0, 2 * std::numbers::pi), radius = r * std::sqrt(rng.Uniform());
  return radius * Vector2d(std::cos(angle), std::sin(angle));
}

// The dissertation's noise experiment (Fig 6-14): every feature measured where it is, plus noise
// |n| ≤ ε. A top node goes where it is measured (error ≤ ε). A node whose parent's error is
// within E_p mixes its own flow with its parent's motion, weight w = ½(1 + cos θ) on its own:
// e⁽ᵏ⁾ = w n⁽ᵏ⁾ + (1 − w)(e⁽ᵏ⁻¹⁾ + Δe_p), so by induction |e| ≤ E whenever
// E ≥ ε + 2 E_p (1 − w_min) / w_min, where w_min bounds w from below through the largest angle
// between two flows within ε + E and 2 E_p of the true flow (|flow| ≥ T):
// θ ≤ asin((ε + E) / T) + asin(2 E_p / T). The errors stay bounded — no accumulation — and the
// tree is checked against that bound, layer by layer, over 400 frames.
TEST(ActiveTreeTest, BoundedNoiseStaysWithinTheAnalyticBoundOnEveryLayer) {
  const auto layers = Layers(9);
  ActiveTree tree(layers);
  std::vector<Vector2d> start;
  for (const auto& l : layers) start.insert(start.end(), l.begin(), l.end());
  const double eps = 0.25;
  double min_flow = 1e9;
  for (int k = 1; k <= 400; ++k) min_flow = std::min(min_flow, (Shift(k) - Shift(k - 1)).norm());
  ASSERT_GE(min_flow, 3.0);
  // The bound per layer, top (2) down: the smallest E on a 0.001-px grid that satisfies it.
  std::array<double, 3> bound{};
  bound[2] = eps;
  for (int l = 1; l >= 0; --l) {
    const double ep = bound[l + 1];
    for (double e = eps; e < 10.0; e += 0.001) {
      const double theta = std::asin(std::min(1.0, (eps + e) / min_flow)) + std::asin(std::min(1.0, 2 * ep / min_flow));
      const double w = 0.5 * (1.0 + std::cos(theta));
      if (e >= eps + 2 * ep * (1 - w) / w) {
        bound[l] = e;
        break;
      }
    }
    ASSERT_GT(bound[l], 0.0) << l;
  }
  core::Rng rng(11);
  std::array<double, 3> worst{};
  for (int k = 1; k <= 400; ++k) {
    std::vector<std::optional<Vector2d>> measured;
    for (const Vector2d& x : start) measured.emplace_back(x + Shift(k) + InDisk(rng, eps));
    tree.Step(measured);
    for (size_t i = 0; i < start.size(); ++i) {
      const int l = tree.layers()[i];
      worst[l] = std::max(worst[l], (tree.positions()[i] - (start[i] + Shift(k))).norm());
    }
  }
  for (int l = 0; l < 3; ++l) {
    EXPECT_LE(worst[l], bound[l]) << "layer " << l;
    EXPECT_GT(worst[l], 0.5 * eps) << "layer " << l;  // the noise is there, and reaches the bound's scale
  }
}

}  // namespace
}  // namespace grove::algos
