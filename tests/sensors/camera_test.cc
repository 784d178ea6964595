// The camera against analytic ground truth: every delivered pixel's ray is back-projected
// through the lens model and intersected with the known geometry by hand (a swaying occluder's
// in its rest frame at the frame's time, and the LADAR's beams likewise).
#include "sensors/camera.h"

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <fstream>

#include "core/ids.h"
#include "sensors/camera_recorder.h"
#include "sensors/occluder_caster.h"
#include "sensors/ray_geometry.h"
#include "support/test_support.h"

namespace grove::sensors {
namespace {

using Eigen::Vector3d;

constexpr std::uint32_t kQuadId = core::MakeId(core::IdClass::kTrunk, 1, 1);
constexpr std::uint32_t kLeafId = core::MakeId(core::IdClass::kLeaf, 1, 7);

// A quad centred at `center` spanned by half-axes u, v (normal u × v), uv over [0, 1]².
scenes::Mesh Quad(const Vector3d& center, const Vector3d& u, const Vector3d& v, std::uint32_t id, float v0 = 0.0f,
                  float v1 = 1.0f) {
  scenes::Mesh m;
  for (const Vector3d& p : std::initializer_list<Vector3d>{center - u - v, center + u - v, center + u + v, center - u + v}) {
    m.positions.push_back(p.cast<float>());
  }
  m.uvs = {{0.0f, v0}, {1.0f, v0}, {1.0f, v1}, {0.0f, v1}};
  m.ids.assign(4, id);
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  m.ComputeNormals();
  return m;
}

// A scene of hand-made parts: no ground, no shadows.
scenes::Grove SceneOf(std::vector<scenes::Part> parts) {
  scenes::Grove g = scenes::BuildGrove(
      [] {
        scenes::GroveOptions o;
        o.trees_per_row = 1;
        o.leaves.area_density_m2_per_m3 = 0.01;
        return o;
      }(),
      1);  // for its textures
  g.parts = std::move(parts);
  g.options.light.shadows = false;
  return g;
}

CameraOptions Camera(bool distorted) {
  CameraOptions o;
  o.preset = distorted ? CameraPreset::kTable8_1 : CameraPreset::kCustom;
  if (!distorted) {
    o.intrinsics.width = 320;
    o.intrinsics.height = 240;
    o.intrinsics.fx = o.intrinsics.fy = 400;
    o.intrinsics.cx = 150.5;
    o.intrinsics.cy = 110.25;
    o.intrinsics.distortion = {0, 0, 0, 0, 0};
  } else {
    o.ApplyPreset();
  }
  o.image_noise_sigma = 0.0;
  return o;
}

// The camera looks along world +y from the origin (image right = +x, down = −z).
core::Rigid3d LookNorth() {
  return core::WorldFromCameraLooking(Vector3d::Zero(), 0, 0, M_PI / 2);
}

struct Expected {
  std::uint32_t id = 0;
  double depth = 0;
  double edge_px = 1e9;  // distance of the hit to the quad's border, in pixels at that depth
};

// What the pixel's ray meets on the quad centred at `c` with half-axes `a`, `b` (orthogonal).
Expected Analytic(const core::CameraModel& m, int u, int v, const Vector3d& c, const Vector3d& a, const Vector3d& b,
                  std::uint32_t id) {
  Expected e;
  const auto ray_cam = m.BackProject(Eigen::Vector2d(u, v));
  if (!ray_cam) return e;
  const Vector3d ray = LookNorth().rotation * *ray_cam;
  const Vector3d n = a.cross(b);
  if (std::abs(ray.dot(n)) < 1e-12) return e;
  const double t = c.dot(n) / ray.dot(n);
  if (t <= 0) return e;
  const Vector3d hit = t * ray;
  const double s = (hit - c).dot(a) / a.squaredNorm(), r = (hit - c).dot(b) / b.squaredNorm();  // −1…1 inside
  const double px_per_m = m.fx / hit.y();
  e.edge_px = std::min((1 - std::abs(s)) * a.norm(), (1 - std::abs(r)) * b.norm()) * px_per_m;
  if (std::abs(s) <= 1 && std::abs(r) <= 1) {
    e.id = id;
    e.depth = hit.y();  // along the optical axis (world y)
  }
  return e;
}

// A quad at `distance`, turned 35° about the vertical so its depth changes across the image.
void CheckQuad(bool distorted, double distance) {
  const double turn = 35.0 * M_PI / 180.0;
  const Vector3d c(0.03 * distance, distance, -0.02 * distance);
  const Vector3d a = 0.1 * distance * Vector3d(std::cos(turn), std::sin(turn), 0), b(0, 0, 0.07 * distance);
  scenes::Part quad{"quad", scenes::Material::kTrunk, core::IdClass::kTrunk, 1, Quad(c, a, b, kQuadId)};
  const scenes::Grove scene = SceneOf({quad});
  CameraRenderer renderer(scene, Camera(distorted));
  const core::CameraModel& m = renderer.model();
  const CameraFrame f = renderer.Render(LookNorth(), 1, 0);
  int interior = 0, wrong = 0;
  double sum_u = 0, sum_v = 0, n = 0, sum_u_true = 0, sum_v_true = 0, n_true = 0, worst_depth = 0, depth_span = 0;
  double nearest = 1e9, farthest = 0;
  for (int v = 0; v < m.height; ++v) {
    for (int u = 0; u < m.width; ++u) {
      const size_t i = static_cast<size_t>(v) * m.width + u;
      const Expected e = Analytic(m, u, v, c, a, b, kQuadId);
      if (f.ids[i] == kQuadId) sum_u += u, sum_v += v, ++n;
      if (e.id == kQuadId) sum_u_true += u, sum_v_true += v, ++n_true;
      if (std::abs(e.edge_px) < 1.0) continue;  // within a pixel of the border
      ++interior;
      if (f.ids[i] != e.id) ++wrong;
      if (e.id) {
        worst_depth = std::max(worst_depth, std::abs(f.depth_m[i] - e.depth));
        nearest = std::min(nearest, e.depth), farthest = std::max(farthest, e.depth);
      } else {
        ASSERT_EQ(f.depth_m[i], 0.0f);
      }
    }
  }
  depth_span = farthest - nearest;
  std::printf("quad at %.0f m%s: centroid off by (%.3f, %.3f) px; depth error %.2e m over a %.2f m span\n", distance,
              distorted ? " distorted" : "", sum_u / n - sum_u_true / n_true, sum_v / n - sum_v_true / n_true, worst_depth,
              depth_span);
  EXPECT_GT(n_true, 500);
  EXPECT_GT(depth_span, 0.05 * distance);
  EXPECT_EQ(wrong, 0) << "of " << interior << " interior pixels";
  // The rendered silhouette sits where the lens model puts it, to the render's sampling: through
  // the lens an edge is quantised at the undistorted render's pixels, 1 / oversample delivered
  // pixels apart, and along a long straight edge that error does not average out.
  const double tolerance = distorted ? 0.5 / Camera(true).oversample : 0.25;
  EXPECT_NEAR(sum_u / n, sum_u_true / n_true, tolerance);
  EXPECT_NEAR(sum_v / n, sum_v_true / n_true, tolerance);
  if (distance <= 1.0) {
    EXPECT_LT(worst_depth, 1e-3);
  }
  EXPECT_LT(worst_depth, 1e-3 * distance);
}

TEST(CameraTest, QuadAtOneMetreWithoutDistortion) {
  CheckQuad(false, 1.0);
}
TEST(CameraTest, QuadAtOneMetreThroughTheDissertationLens) {
  CheckQuad(true, 1.0);
}
TEST(CameraTest, QuadAtTwentyMetres) {
  CheckQuad(false, 20.0);
}

TEST(CameraTest, ProjectedPointsLandWhereTheLensModelPutsThem) {
  // Small spheres at known points: each silhouette's centroid against the centroid of the
  // pixels whose rays meet the sphere analytically.
  for (bool distorted : {false, true}) {
    std::vector<scenes::Part> parts;
    std::vector<Vector3d> centers = {{0.0, 2.0, 0.0}, {0.45, 2.0, 0.3}, {-0.5, 2.5, -0.35}, {0.6, 3.0, -0.5}};
    const double r = 0.03;
    for (size_t k = 0; k < centers.size(); ++k) {
      scenes::Mesh s = scenes::UnitIcosphere(6);
      for (auto& p : s.positions) p = (centers[k] + r * p.cast<double>()).cast<float>();
      s.ids.assign(s.positions.size(), core::MakeId(core::IdClass::kFruit, 1, static_cast<std::uint32_t>(k + 1)));
      parts.push_back({"s", scenes::Material::kRipeFruit, core::IdClass::kFruit, 1, s});
    }
    const scenes::Grove scene = SceneOf(parts);
    CameraRenderer renderer(scene, Camera(distorted));
    const core::CameraModel& m = renderer.model();
    const CameraFrame f = renderer.Render(LookNorth(), 1, 0);
    for (size_t k = 0; k < centers.size(); ++k) {
      const std::uint32_t id = core::MakeId(core::IdClass::kFruit, 1, static_cast<std::uint32_t>(k + 1));
      const RaySphere sphere{centers[k], r, id};
      double su = 0, sv = 0, n = 0, tu = 0, tv = 0, tn = 0;
      for (int v = 0; v < m.height; ++v) {
        for (int u = 0; u < m.width; ++u) {
          if (f.ids[static_cast<size_t>(v) * m.width + u] == id) su += u, sv += v, ++n;
          const auto ray = m.BackProject(Eigen::Vector2d(u, v));
          if (ray && std::isfinite(RangeToSphere(Ray{Vector3d::Zero(), LookNorth().rotation * *ray, 100}, sphere))) {
            tu += u, tv += v, ++tn;
          }
        }
      }
      ASSERT_GT(tn, 20) << k;
      std::printf("sphere %zu%s: centroid off by (%.3f, %.3f) px\n", k, distorted ? " distorted" : "", su / n - tu / tn,
                  sv / n - tv / tn);
      EXPECT_NEAR(su / n, tu / tn, 0.25) << "sphere " << k << (distorted ? " distorted" : "");
      EXPECT_NEAR(sv / n, tv / tn, 0.25) << "sphere " << k << (distorted ? " distorted" : "");
      // And the centroid is within a pixel of the centre's projection.
      const Eigen::Vector2d c = *m.Project(LookNorth().Inverse() * centers[k]);
      EXPECT_NEAR(su / n, c.x(), 1.0);
      EXPECT_NEAR(sv / n, c.y(), 1.0);
    }
  }
}

TEST(CameraTest, ALeafsIdMaskFollowsItsAlphaShape) {
  // One leaf quad (the first atlas tile) filling much of the view at 0.5 m.
  const double d = 0.5;
  scenes::Part leaf{"leaf", scenes::Material::kLeaf, core::IdClass::kLeaf, 1,
                    Quad(Vector3d(0, d, 0), Vector3d(0.12, 0, 0), Vector3d(0, 0, 0.06), kLeafId, 0.0f, 0.25f)};
  const scenes::Grove scene = SceneOf({leaf});
  CameraRenderer renderer(scene, Camera(false));
  const core::CameraModel& m = renderer.model();
  const CameraFrame f = renderer.Render(LookNorth(), 1, 0);
  RayGeometry g;
  g.surfaces = {{&scene.parts[0].mesh, &scene.leaf_atlas}};
  int leaf_pixels = 0, transparent = 0, agree = 0, total = 0;
  for (int v = 0; v < m.height; ++v) {
    for (int u = 0; u < m.width; ++u) {
      const Expected e = Analytic(m, u, v, Vector3d(0, d, 0), Vector3d(0.12, 0, 0), Vector3d(0, 0, 0.06), kLeafId);
      if (!e.id) continue;
      // The LADAR's alpha test at the same point decides what the pixel should show.
      const Vector3d ray = LookNorth().rotation * *m.BackProject(Eigen::Vector2d(u, v));
      const Vector3d hit = ray * (d / ray.y());
      const double s = (hit.x() + 0.12) / 0.24, t = (hit.z() + 0.06) / 0.12;  // quad coordinates
      // Triangle 0 = (v0, v1, v2): barycentric from (s, t).
      const bool first = s >= t;
      const double bu = first ? s - t : s, bv = first ? t : t - s;
      const bool opaque = first ? g.Opaque(0, 0, bu, bv) : g.Opaque(0, 1, s, t - s);
      (void)bu;
      const bool rendered = f.ids[static_cast<size_t>(v) * m.width + u] == kLeafId;
      ++total;
      agree += rendered == opaque;
      leaf_pixels += rendered;
      transparent += !rendered;
    }
  }
  EXPECT_GT(leaf_pixels, 3000);
  EXPECT_GT(transparent, 1000);  // the quad's corners are see-through
  EXPECT_GT(agree, 0.99 * total) << agree << " of " << total;
}

// A swaying occluder: a quad hanging from its pivot 2 m in front of the camera, swung by 0.35 rad
// about world y. Each pixel's ray is taken into the quad's rest frame at the frame's time.
constexpr std::uint32_t kBranchId = core::MakeId(core::IdClass::kOccluder, 1, 0);

scenes::Grove SwayingQuad() {
  scenes::Part quad{"occluder_0001/stick",
                    scenes::Material::kTrunk,
                    core::IdClass::kOccluder,
                    0,
                    Quad(Vector3d(0, 2, 0), Vector3d(0.05, 0, 0), Vector3d(0, 0, 0.3), kBranchId),
                    1};
  scenes::Grove scene = SceneOf({quad});
  scenes::OccluderTruth o;
  o.number = 1;
  o.pivot = {0.0, 2.0, 0.3};
  o.length_m = 0.6;
  o.amplitude_rad[0] = 0.35;
  o.period_s[0] = o.period_s[1] = 4.0;
  scene.occluders = {o};
  return scene;
}

TEST(OccluderTest, TheCameraSeesAnOccluderWhereItsPoseAtTheFrameTimePutsIt) {
  const scenes::Grove scene = SwayingQuad();
  CameraRenderer renderer(scene, Camera(false));
  const core::CameraModel& m = renderer.model();
  std::vector<std::uint32_t> previous;
  for (double t : {0.0, 1.0, 2.6}) {
    const CameraFrame f = renderer.Render(LookNorth(), 1, 0, {}, t);
    const core::Rigid3d rest_from_world = scenes::OccluderPose(scene.occluders[0], t).Inverse();
    int inside = 0, wrong = 0;
    double worst_depth = 0.0;
    for (int v = 0; v < m.height; ++v) {
      for (int u = 0; u < m.width; ++u) {
        const Vector3d ray = LookNorth().rotation * *m.BackProject(Eigen::Vector2d(u, v));
        const Vector3d o = rest_from_world * Vector3d::Zero(), d = rest_from_world.rotation * ray;
        const double along = (2.0 - o.y()) / d.y();
        const Vector3d hit = o + along * d;
        const double margin_px = std::min(0.05 - std::abs(hit.x()), 0.3 - std::abs(hit.z())) * m.fx / 2.0;
        const size_t i = static_cast<size_t>(v) * m.width + u;
        if (std::abs(margin_px) < 1.0) continue;  // the edge's own pixels
        const bool expect = margin_px > 0;
        wrong += (f.ids[i] == kBranchId) != expect;
        if (expect) {
          ++inside;
          worst_depth = std::max(worst_depth, std::abs(f.depth_m[i] - (along * ray).y()));
        }
      }
    }
    EXPECT_GT(inside, 1500) << t;
    EXPECT_EQ(wrong, 0) << t;
    EXPECT_LT(worst_depth, 1e-3) << t;
    EXPECT_NE(f.ids, previous) << t;  // it moved
    previous = f.ids;
  }
}

TEST(OccluderTest, LadarBeamsMeetAnOccluderWhereItIsAtTheirOwnTime) {
  const scenes::Grove scene = SwayingQuad();
  const OccluderCaster caster(scene);
  const Vector3d centre = scenes::OccluderPose(scene.occluders[0], 1.0) * Vector3d(0, 2, 0);
  const Ray ray{Vector3d::Zero(), centre.normalized(), 81.0};
  const Ray rays[2] = {ray, ray};
  const double times[2] = {1.0, 0.0};  // swung out to the centre; hanging straight down, 10 cm away
  RayHit hits[2];
  caster.Trace(rays, times, hits);
  EXPECT_EQ(hits[0].id, kBranchId);
  EXPECT_NEAR(hits[0].range_m, centre.norm(), 1e-6);
  EXPECT_NEAR(std::abs(hits[0].normal.y()), 1.0, 1e-9);
  EXPECT_FALSE(hits[1].hit());
  // A nearer hit already there stays.
  RayHit nearer[2];
  nearer[0].range_m = 1.0;
  nearer[0].id = 42;
  caster.Trace(std::span<const Ray>(rays, 1), std::span<const double>(times, 1), std::span<RayHit>(nearer, 1));
  EXPECT_EQ(nearer[0].id, 42u);
}

TEST(CameraTest, RenderingTwiceIsByteIdenticalAndNoiseHasItsSigma) {
  scenes::GroveOptions o;
  o.trees_per_row = 1;
  o.leaves.area_density_m2_per_m3 = 1.0;
  const scenes::Grove grove = scenes::BuildGrove(o, 3);
  CameraOptions c = Camera(true);
  c.image_noise_sigma = 3.0;
  CameraRenderer renderer(grove, c);
  const core::Rigid3d pose = core::WorldFromCameraLooking(Vector3d(0, -3, 1.2), 0, 0.1, M_PI / 2);
  const CameraFrame a = renderer.Render(pose, 5, 2), b = renderer.Render(pose, 5, 2);
  EXPECT_EQ(a.rgb.data, b.rgb.data);
  EXPECT_EQ(a.ids, b.ids);
  EXPECT_EQ(a.depth_m, b.depth_m);
  c.image_noise_sigma = 0.0;
  CameraRenderer clean(grove, c);
  const CameraFrame z = clean.Render(pose, 5, 2);
  double sum2 = 0;
  int n = 0;
  for (size_t i = 0; i < z.rgb.data.size(); ++i) {
    if (z.rgb.data[i] < 20 || z.rgb.data[i] > 235) continue;  // away from clipping
    sum2 += std::pow(double(a.rgb.data[i]) - z.rgb.data[i], 2);
    ++n;
  }
  EXPECT_NEAR(std::sqrt(sum2 / n), std::sqrt(9.0 + 1.0 / 12.0), 0.1);  // σ plus rounding
  EXPECT_NE(renderer.Render(pose, 5, 3).rgb.data, a.rgb.data);         // a new frame, new noise
}

// The benchmark's breakdown of a frame: each stage's wall time, all inside the call's; the raw
// draw has no lens stage.
TEST(CameraTest, AFramesStageTimesAreEachPositiveAndFitInsideTheCall) {
  scenes::GroveOptions o;
  o.trees_per_row = 1;
  o.leaves.area_density_m2_per_m3 = 1.0;
  const scenes::Grove grove = scenes::BuildGrove(o, 3);
  CameraRenderer renderer(grove, Camera(true));
  const core::Rigid3d pose = core::WorldFromCameraLooking(Vector3d(0, -3, 1.2), 0, 0.1, M_PI / 2);
  const auto t0 = std::chrono::steady_clock::now();
  renderer.Render(pose, 5, 2);
  const double call_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const CameraRenderer::StageTimes frame = renderer.last_stage_times();
  EXPECT_GT(frame.draw_s, 0.0);
  EXPECT_GT(frame.readback_s, 0.0);
  EXPECT_GT(frame.lens_s, 0.0);
  EXPECT_LE(frame.draw_s + frame.readback_s + frame.lens_s, call_s);
  renderer.RenderRaw(pose, true);
  EXPECT_GT(renderer.last_stage_times().draw_s, 0.0);
  EXPECT_EQ(renderer.last_stage_times().lens_s, 0.0);
}

// The depth pre-pass (the benchmark's alternative) shades each pixel once, by the fragment at the
// nearest depth: the one pass's frame but where two surfaces tie in the 24-bit depth buffer (the
// one pass keeps the first drawn, the pre-pass the last), on two dense trees near and far.
TEST(CameraTest, TheDepthPrePassDrawsTheSameFrameButAtDepthTies) {
  scenes::GroveOptions o;
  o.trees_per_row = 2;
  o.canopy.structure = scenes::CrownStructure::kShell;  // the counts below were measured on it
  const scenes::Grove grove = scenes::BuildGrove(o, 3);
  CameraRenderer renderer(grove, Camera(true));
  for (const Vector3d& from : {Vector3d(0, -2.2, 1.2), Vector3d(-3, -6, 1.6)}) {
    const core::Rigid3d pose = core::WorldFromCameraLooking(from, 0, 0.1, M_PI / 2.5);
    const CameraFrame one = renderer.Render(pose, 5, 2);
    renderer.SetDepthPrepass(true);
    const CameraFrame two = renderer.Render(pose, 5, 2);
    renderer.SetDepthPrepass(false);
    size_t differ = 0;
    for (size_t i = 0; i < one.ids.size(); ++i) differ += one.ids[i] != two.ids[i] || one.depth_m[i] != two.depth_m[i];
    size_t rgb_differ = 0;
    for (size_t i = 0; i < one.rgb.data.size(); ++i) rgb_differ += one.rgb.data[i] != two.rgb.data[i];
    EXPECT_LE(differ, one.ids.size() / 10000) << from.transpose();  // 1 and 7 of 307,200 when measured
    EXPECT_LE(rgb_differ, one.rgb.data.size() / 10000) << from.transpose();
  }
}

// Two quads facing the view at depths 2 m and 4 m over a ground plane 0.4 m below it, through a
// panorama of depth_m = 2: in the orthographic view both keep their size; in the pushbroom the far
// one's rows shrink by 2/4 (perspective across the travel) and the ground is met where the
// pushbroom's ray for its row comes down to it.
void CheckPanorama(core::PanoramaProjection projection) {
  constexpr std::uint32_t kNear = core::MakeId(core::IdClass::kTrunk, 1, 1), kFar = core::MakeId(core::IdClass::kTrunk, 2, 1);
  constexpr std::uint32_t kGround = core::MakeId(core::IdClass::kGround, 0, 0);
  const core::Rigid3d world_from_view = LookNorth();  // view x = world x, y = −world z, z = world y
  struct Box {
    double x0, x1, y0, y1, z;
    std::uint32_t id;
  };
  const std::array<Box, 2> boxes = {Box{0.2, 0.8, -0.2, 0.2, 2.0, kNear}, Box{1.2, 1.8, -0.3, 0.3, 4.0, kFar}};
  std::vector<scenes::Part> parts;
  for (const Box& b : boxes) {
    const Vector3d c(0.5 * (b.x0 + b.x1), b.z, -0.5 * (b.y0 + b.y1));
    parts.push_back({"quad", scenes::Material::kTrunk, core::IdClass::kTrunk, 1,
                     Quad(c, Vector3d(0.5 * (b.x1 - b.x0), 0, 0), Vector3d(0, 0, 0.5 * (b.y1 - b.y0)), b.id)});
  }
  parts.push_back({"ground", scenes::Material::kGround, core::IdClass::kGround, 0,
                   Quad(Vector3d(0, 5, -0.4), Vector3d(6, 0, 0), Vector3d(0, 5, 0), kGround)});
  const scenes::Grove scene = SceneOf(parts);
  CameraRenderer renderer(scene, Camera(false));
  core::PanoramaView view;
  view.projection = projection;
  view.world_from_view = world_from_view;
  view.px_per_m = 100.0;
  view.depth_m = 2.0;
  view.x0_m = -1.0, view.y0_m = -0.5;
  view.width = 300, view.height = 100;
  const CameraFrame f = renderer.RenderPanorama(view);
  ASSERT_EQ(f.rgb.width, 300);
  ASSERT_EQ(f.rgb.height, 100);
  const bool push = view.pushbroom();
  int checked = 0, wrong = 0, ground = 0;
  double worst_depth = 0.0, worst_ground = 0.0;
  for (int v = 0; v < view.height; ++v) {
    for (int u = 0; u < view.width; ++u) {
      const size_t i = static_cast<size_t>(v) * view.width + u;
      const double x = view.x0_m + (u + 0.5) / view.px_per_m, row = view.y0_m + (v + 0.5) / view.px_per_m;
      std::uint32_t expected = 0;
      double depth = 0.0, margin = 1e9;
      for (const Box& b : boxes) {
        const double y = push ? row * b.z / view.depth_m : row;  // the view y this pixel meets at b.z
        const double m = std::min({x - b.x0, b.x1 - x, y - b.y0, b.y1 - y}) * view.px_per_m * (push ? view.depth_m / b.z : 1.0);
        if (m > -1.0 && m < 1.0) margin = std::min(margin, std::abs(m));
        if (m > 0 && (expected == 0 || b.z < depth)) expected = b.id, depth = b.z;
      }
      if (margin < 1.0) continue;                  // within a pixel of a quad's border
      if (expected == 0 && f.ids[i] == kGround) {  // the ground, 0.4 m down
        ++ground;
        const double z = push ? 0.4 * view.depth_m / row : 0.0;
        if (push) worst_ground = std::max(worst_ground, std::abs(f.depth_m[i] - z) / z);
        continue;
      }
      ++checked;
      if (f.ids[i] != expected) ++wrong;
      if (expected) worst_depth = std::max(worst_depth, std::abs(f.depth_m[i] - depth));
    }
  }
  EXPECT_GT(checked, 15000);
  EXPECT_EQ(wrong, 0) << "of " << checked;
  EXPECT_LT(worst_depth, 1e-3);
  // The orthographic view looks level over the ground; the pushbroom's lower rows come down to it.
  if (push) {
    EXPECT_GT(ground, 5000);
    EXPECT_LT(worst_ground, 0.01);
  } else {
    EXPECT_EQ(ground, 0);
  }
  // PanoramaView::Project agrees with the render: the far quad's top-left corner.
  const auto corner = view.Project(world_from_view * Vector3d(1.2, -0.3, 4.0));
  ASSERT_TRUE(corner.has_value());
  EXPECT_NEAR(corner->x(), (1.2 + 1.0) * 100 - 0.5, 1e-9);
  EXPECT_NEAR(corner->y(), ((push ? -0.15 : -0.3) + 0.5) * 100 - 0.5, 1e-9);
}

TEST(CameraTest, APushbroomPanoramaShrinksFarRowsAndComesDownToTheGround) {
  CheckPanorama(core::PanoramaProjection::kPushbroom);
}
TEST(CameraTest, AnOrthographicPanoramaKeepsEveryDepthsSize) {
  CheckPanorama(core::PanoramaProjection::kOrthographic);
}

TEST(CameraTest, DepthAndIdImagesRoundTripThroughTheirPngs) {
  const std::vector<float> depth = {0.0f, 1.0006f, 20.0f, 70.0f};
  const core::Image mm = DepthToMillimetres(depth, 2, 2);
  const auto* d = reinterpret_cast<const std::uint16_t*>(mm.data.data());
  EXPECT_EQ(d[0], 0);
  EXPECT_EQ(d[1], 1001);
  EXPECT_EQ(d[2], 20000);
  EXPECT_EQ(d[3], 65535);
  const std::vector<std::uint32_t> ids = {0u, kLeafId, kQuadId, 0xfedcba98u};
  const core::Image rgba = IdsToRgba(ids, 2, 2);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(IdFromRgba(&rgba.data[4 * i]), ids[i]);
  EXPECT_EQ(rgba.data[4], kLeafId & 0xff);  // R is the low byte
}

// A 2 × 2 frame whose pixels are `level`.
CameraFrame FlatFrame(std::uint8_t level) {
  CameraFrame f;
  f.rgb = core::Image::Make(2, 2, 3);
  std::fill(f.rgb.data.begin(), f.rgb.data.end(), level);
  f.depth_m.assign(4, 1.0f);
  f.ids.assign(4, kLeafId);
  return f;
}

core::CameraModel TinyModel() {
  core::CameraModel m = core::CameraModel::DissertationTable7_1();
  m.width = 2, m.height = 2, m.cx = 1, m.cy = 1;
  return m;
}

TEST(CameraRecorderTest, EveryFrameIsWrittenWhenFinishReturns) {
  testing::ScratchDir dir;
  CameraRecorder recorder(dir.path(), TinyModel());
  for (int k = 0; k < 5; ++k) recorder.Add(k, 0.1 * k, FlatFrame(static_cast<std::uint8_t>(10 * k)), {}, {});
  recorder.Finish();
  for (int k = 0; k < 5; ++k) {
    const std::string name = "00000" + std::to_string(k) + ".png";
    const core::Image rgb = core::ReadPng(dir.path() / "camera" / name);
    EXPECT_EQ(rgb.data, FlatFrame(static_cast<std::uint8_t>(10 * k)).rgb.data) << name;
    EXPECT_TRUE(std::filesystem::exists(dir.path() / "truth/depth" / name));
    EXPECT_TRUE(std::filesystem::exists(dir.path() / "truth/ids" / name));
  }
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "camera/intrinsics.yaml"));
}

TEST(CameraRecorderTest, AFrameThatCannotBeWrittenFailsTheRecordingWithItsPath) {
  testing::ScratchDir dir;
  std::ofstream(dir.path() / "camera") << "a file where the folder should be";
  CameraRecorder recorder(dir.path(), TinyModel());
  recorder.Add(0, 0.0, FlatFrame(1), {}, {});  // written after the call returns
  try {
    recorder.Add(1, 0.1, FlatFrame(2), {}, {});
    recorder.Finish();
    FAIL() << "expected an error";
  } catch (const core::RuntimeError& e) {
    EXPECT_EQ(std::string(e.what()), (dir.path() / "camera/000000.png").string() + ": cannot create: Not a directory");
  }
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "camera/poses.tum"));
}

}  // namespace
}  // namespace grove::sensors
