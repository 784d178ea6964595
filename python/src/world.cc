// The simulator in the loop: a scenario's grove built once, then the camera rendered at any pose
// a planner asks for, the arm moved by its own IK, the truth of what a frame shows, and the
// episode written as an ordinary Recording. Rendering releases the GIL; every array comes back
// without a copy.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <span>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "app/pipeline.h"
#include "app/scenario.h"
#include "core/file_io.h"
#include "core/recording.h"
#include "eval/detection_score.h"
#include "python/src/bindings.h"
#include "scenes/grove.h"
#include "scenes/truth_writer.h"
#include "sensors/camera.h"
#include "sensors/camera_recorder.h"
#include "sensors/embree_caster.h"
#include "sensors/gps.h"
#include "sensors/ladar.h"
#include "sensors/occluder_caster.h"
#include "sensors/ray_geometry.h"
#include "sim/arm.h"
#include "sim/arm_path.h"
#include "sim/pose_track.h"
#include "sim/recorders.h"
#include "sim/simulate.h"
#include "sim/vehicle.h"

namespace grove::python {
namespace {

namespace fs = std::filesystem;

std::string Number(double x) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", x);
  return text;
}

// A pose from Python: 7 numbers (tx ty tz qx qy qz qw, as the Recording's poses) or a 4×4
// matrix, each a rigid transform (a unit quaternion; an orthonormal rotation, det +1, within
// 1e-6), or ValueError naming `name` and what is wrong.
core::Rigid3d PoseOf(const py::handle& value, const char* name) {
  if (value.is_none())
    throw py::value_error(std::string(name) + ": None; a pose is 7 numbers (tx ty tz qx qy qz qw) or a 4×4 matrix");
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!a) throw py::value_error(std::string(name) + ": not an array of numbers");
  for (py::ssize_t i = 0; i < a.size(); ++i) {
    if (!std::isfinite(a.data()[i])) throw py::value_error(std::string(name) + ": holds a number that is not finite");
  }
  const double* p = a.data();
  if (a.ndim() == 1 && a.shape(0) == 7) {
    const Eigen::Quaterniond q(p[6], p[3], p[4], p[5]);
    if (std::abs(q.norm() - 1.0) > 1e-6) {
      throw py::value_error(std::string(name) + ": the quaternion (qx qy qz qw) has norm " + Number(q.norm()) +
                            ", not 1 (within 1e-6): not a rotation");
    }
    return core::Rigid3d(q, Eigen::Vector3d(p[0], p[1], p[2]));
  }
  if (a.ndim() == 2 && a.shape(0) == 4 && a.shape(1) == 4) {
    const Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>> m(p);
    const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
    const double off = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    if (off > 1e-6 || r.determinant() < 0 || (m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-9) {
      throw py::value_error(std::string(name) + ": the 4×4 matrix is not a rigid transform (its rotation is off orthonormal by " +
                            Number(off) + ", det " + Number(r.determinant()) + "; the last row must be 0 0 0 1)");
    }
    return core::Rigid3d(Eigen::Quaterniond(r), m.topRightCorner<3, 1>());
  }
  std::string shape;
  for (py::ssize_t i = 0; i < a.ndim(); ++i) shape += (i ? "×" : "") + std::to_string(a.shape(i));
  throw py::value_error(std::string(name) + ": shape " + (shape.empty() ? "()" : shape) +
                        "; a pose is 7 numbers (tx ty tz qx qy qz qw) or a 4×4 matrix");
}

py::array PoseArray(const core::Rigid3d& x) {
  std::vector<double> p = {x.translation.x(), x.translation.y(), x.translation.z(), x.rotation.x(),
                           x.rotation.y(),    x.rotation.z(),    x.rotation.w()};
  return Owned<double>(std::move(p), {7});
}

// A LADAR beam as a NumPy record: ladar/scans.csv's columns, then truth/ladar_clean.csv's.
struct LadarRow {
  double t_s;
  std::int32_t scan, beam;
  double angle_rad, elevation_rad, range_m, clean_range_m;
  std::uint32_t id;
  double ox_m, oy_m, oz_m, dx, dy, dz;
};
// A GPS fix as a NumPy record: the antenna's true and reported position in the local frame (ENU,
// m) and the fix as gps/fixes.nmea writes it.
struct GpsRow {
  double t_s, true_e_m, true_n_m, true_u_m, e_m, n_m, u_m, lat_deg, lon_deg, alt_m;
  std::int32_t quality;
};

GpsRow GpsRowOf(const sensors::GpsSample& s) {
  return {s.t_s,
          s.true_enu.x(),
          s.true_enu.y(),
          s.true_enu.z(),
          s.reported_enu.x(),
          s.reported_enu.y(),
          s.reported_enu.z(),
          s.fix.position.lat_deg,
          s.fix.position.lon_deg,
          s.fix.position.alt_m,
          s.fix.quality};
}

class World {
 public:
  explicit World(const ScenarioHandle& s) : scenario_(s.scenario), file_(s.file), thread_(std::this_thread::get_id()) {
    Tag<ScenarioInputError>([&] {
      app::CheckRunnable(scenario_, s.text, s.file, app::MemoryBudget::Default());
      return 0;
    });
    py::gil_scoped_release unlocked;
    grove_ = std::make_unique<scenes::Grove>(scenes::BuildGrove(scenario_.grove, scenario_.seed));
    for (const scenes::FruitTruth& f : grove_->fruits) fruits_.push_back({f.id, f.center, f.radius_m, f.ripe});
  }

  // ---- the camera ----
  const core::CameraModel& Intrinsics() { return Renderer().model(); }

  // What the camera delivers at world_from_camera at time t (which poses the swaying occluders),
  // as the n-th frame of the episode (its noise stream): rgb, depth (NaN: no surface), ids.
  py::tuple Render(const py::handle& pose, double t) {
    CheckThread();
    const core::Rigid3d world_from_camera = PoseOf(pose, "pose");
    if (!std::isfinite(t)) throw py::value_error("t: not a finite number of seconds");
    sensors::CameraRenderer& renderer = Renderer();
    const int index = static_cast<int>(observed_.size());
    sensors::CameraFrame frame;
    {
      py::gil_scoped_release unlocked;
      frame = Observe(renderer, world_from_camera, t, index);
    }
    observed_.push_back({t, world_from_camera});
    const py::ssize_t h = frame.rgb.height, w = frame.rgb.width;
    for (float& d : frame.depth_m) {
      if (d == 0.0f) d = std::nanf("");
    }
    return py::make_tuple(Owned<std::uint8_t>(std::move(frame.rgb.data), {h, w, 3}),
                          Owned<float>(std::move(frame.depth_m), {h, w}), Owned<std::uint32_t>(std::move(frame.ids), {h, w}));
  }
  int Frames() const { return static_cast<int>(observed_.size()); }

  // ---- the LADAR ----
  // The episode's next scan (numbered from 0: each beam's noise stream is its scan's and its own) by the
  // LADAR at world_from_ladar, held still over the scan, starting at time t.
  py::array Scan(const py::handle& pose, double t) {
    CheckThread();
    const core::Rigid3d world_from_ladar = PoseOf(pose, "pose");
    if (!std::isfinite(t)) throw py::value_error("t: not a finite number of seconds");
    const sensors::LadarOptions& ladar = scenario_.sensors.ladar;
    std::vector<LadarRow> rows;
    {
      py::gil_scoped_release unlocked;
      if (!caster_) {
        geometry_ = std::make_unique<sensors::RayGeometry>(sensors::RayGeometry::FromGrove(*grove_));
        caster_ = std::make_unique<sensors::EmbreeCaster>(*geometry_);
        occluders_ = std::make_unique<sensors::OccluderCaster>(*grove_);
      }
      const int n = scans_++;
      sensors::SimulateLadar(
          ladar, *caster_, scenario_.seed, [&](double) { return world_from_ladar; }, t - n / ladar.rate_hz, n + 1,
          [&](std::span<const sensors::BeamRecord> beams) {
            scans_taken_.push_back({std::vector<sensors::BeamRecord>(beams.begin(), beams.end()), world_from_ladar});
            for (const sensors::BeamRecord& b : beams) {
              const Eigen::Vector3d& o = b.ray.origin;
              const Eigen::Vector3d& d = b.ray.direction;
              rows.push_back({b.t_s, b.scan, b.beam, b.angle_rad, b.elevation_rad, b.range_m, b.clean_range_m, b.id, o.x(), o.y(),
                              o.z(), d.x(), d.y(), d.z()});
            }
          },
          occluders_.get(), n);
    }
    const auto n = static_cast<py::ssize_t>(rows.size());
    return Owned<LadarRow>(std::move(rows), {n});
  }

  // ---- the GPS ----
  // Fixes of the scenario's GPS along an antenna track (times, N; positions N×3, ENU m; linear
  // between them) at its rate from the first time to the last: the preset's noise, bias and
  // multipath drawn as a run draws them.
  py::array Fixes(const py::handle& times_value, const py::handle& positions_value) {
    CheckThread();
    const auto times = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(times_value);
    const auto positions = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(positions_value);
    if (!times || times.ndim() != 1 || times.shape(0) < 1) throw py::value_error("t: a 1-D array of at least one time (s)");
    const py::ssize_t n = times.shape(0);
    if (!positions || positions.ndim() != 2 || positions.shape(0) != n || positions.shape(1) != 3)
      throw py::value_error("positions: an N×3 array (ENU, m), one row per time of t (" + std::to_string(n) + ")");
    const double* t = times.data();
    for (py::ssize_t i = 0; i < n; ++i) {
      if (!std::isfinite(t[i]) || (i > 0 && t[i] <= t[i - 1]))
        throw py::value_error("t[" + std::to_string(i) + "]: " + Number(t[i]) + " s; times must be finite and increasing");
    }
    std::vector<Eigen::Vector3d> track(static_cast<size_t>(n));
    for (py::ssize_t i = 0; i < n; ++i) {
      track[i] = Eigen::Vector3d(positions.data() + 3 * i);
      if (!track[i].allFinite()) throw py::value_error("positions[" + std::to_string(i) + "]: holds a number that is not finite");
    }
    const double count = (t[n - 1] - t[0]) * scenario_.sensors.gps.rate_hz;
    if (count > kMaxFixes) {
      throw py::value_error("t: " + Number(t[n - 1] - t[0]) + " s at " + Number(scenario_.sensors.gps.rate_hz) + " Hz is " +
                            Number(count) + " fixes, over the " + Number(kMaxFixes) + " one call gives");
    }
    std::vector<double> at(t, t + n);
    const auto antenna = [&](double s) {
      const auto hi = std::upper_bound(at.begin(), at.end(), s);
      if (hi == at.begin()) return track.front();
      if (hi == at.end()) return track.back();
      const size_t k = static_cast<size_t>(hi - at.begin());
      const double w = (s - at[k - 1]) / (at[k] - at[k - 1]);
      return Eigen::Vector3d((1 - w) * track[k - 1] + w * track[k]);
    };
    const scenes::OriginOptions& origin = grove_->options.origin;
    const core::LocalFrame frame(core::Geodetic{origin.lat_deg, origin.lon_deg, origin.alt_m});
    const auto fixes = sensors::SimulateGps(scenario_.sensors.gps, frame, antenna, at.front(), at.back(), scenario_.seed);
    std::vector<GpsRow> rows;
    for (const sensors::GpsSample& s : fixes) {
      fixes_taken_.push_back(s.fix);
      rows.push_back(GpsRowOf(s));
    }
    const auto m = static_cast<py::ssize_t>(rows.size());
    return Owned<GpsRow>(std::move(rows), {m});
  }

  // ---- the vehicle ----
  // The scenario's drive (its path, pure pursuit and vibration, as `grove run` drives it), its
  // clock moved by step(): world_from_vehicle (rear axle) now, and each sensor where it sits.
  const sim::PoseTrack& Drive() {
    CheckThread();
    if (scenario_.platform.type != sim::PlatformType::kVehicle)
      throw py::value_error("world.vehicle: the scenario's platform.type is " +
                            std::string(core::NameOf(scenario_.platform.type)) + ", not vehicle");
    if (!drive_) {
      const sim::VehicleOptions& o = scenario_.platform.vehicle;
      py::gil_scoped_release unlocked;
      drive_ = std::make_unique<sim::PoseTrack>(sim::DriveVehicle(o, sim::PlanVehiclePath(o, grove_->options), kStepS));
    }
    return *drive_;
  }
  double Step(double dt) {
    const sim::PoseTrack& drive = Drive();
    if (!std::isfinite(dt) || dt < 0)
      throw py::value_error("dt: " + Number(dt) + " s; a step is finite and at least 0 (the drive runs one way)");
    drive_t_ = std::min(drive_t_ + dt, drive.end_s());
    return drive_t_;
  }
  double DriveTime() {
    Drive();
    return drive_t_;
  }
  double DriveEnd() { return Drive().end_s(); }
  // world_from_{vehicle, camera, ladar} at the drive's time now; the GPS antenna is the LADAR's.
  py::array VehiclePose(const std::string& frame) {
    const core::Rigid3d vehicle = Drive().At(drive_t_);
    const sim::VehicleOptions& o = scenario_.platform.vehicle;
    if (frame == "vehicle") return PoseArray(vehicle);
    if (frame == "camera") return PoseArray(vehicle * sim::CameraMount(o.camera_mount));
    if (frame == "ladar") return PoseArray(vehicle * sim::SensorMount(o.ladar_mount));
    throw py::value_error("frame: '" + frame + "' is none of vehicle, camera, ladar");
  }

  // The fix a vehicle's GPS gives at time t of its drive (the last at or before t, at its rate),
  // its antenna the LADAR's as in `grove run`: the run's fix of that time, field for field.
  py::array FixAt(double t) {
    CheckThread();
    const sim::PoseTrack& drive = Drive();
    if (!std::isfinite(t) || t < 0 || t > drive.end_s() + 1e-9)
      throw py::value_error("t: " + Number(t) + " s is outside the drive's 0 … " + Number(drive.end_s()) + " s");
    if (drive_fixes_.empty()) {
      const core::Rigid3d vehicle_from_ladar = sim::SensorMount(scenario_.platform.vehicle.ladar_mount);
      const scenes::OriginOptions& origin = grove_->options.origin;
      const core::LocalFrame frame(core::Geodetic{origin.lat_deg, origin.lon_deg, origin.alt_m});
      drive_fixes_ = sensors::SimulateGps(
          scenario_.sensors.gps, frame, [&](double s) { return (drive.At(s) * vehicle_from_ladar).translation; }, 0.0,
          drive.end_s(), scenario_.seed);
    }
    const sensors::GpsSample* at = &drive_fixes_.front();
    for (const sensors::GpsSample& s : drive_fixes_) {
      if (s.t_s <= t + 1e-9) at = &s;
    }
    fixes_taken_.push_back(at->fix);
    std::vector<GpsRow> row = {GpsRowOf(*at)};
    return Owned<GpsRow>(std::move(row), {1});
  }

  // ---- the truth ----
  py::array Fruits() const {
    std::vector<FruitRow> rows;
    for (const scenes::FruitTruth& f : grove_->fruits) rows.push_back(FruitRowOf(f));
    const auto n = static_cast<py::ssize_t>(rows.size());
    return Owned<FruitRow>(std::move(rows), {n});
  }

  // Each fruit the ids image (rendered at `pose`) shows a pixel of: id, ripe, its disk's centre
  // and radius in pixels, and the share of the disk that shows it (the detection scorer's test).
  py::list Visible(const py::handle& ids_value, const py::handle& pose) {
    CheckThread();
    const core::Rigid3d world_from_camera = PoseOf(pose, "pose");
    const core::CameraModel& k = Intrinsics();
    const auto ids = py::array_t<std::uint32_t, py::array::c_style>::ensure(ids_value);
    if (!ids || ids.ndim() != 2 || ids.shape(0) != k.height || ids.shape(1) != k.width) {
      throw py::value_error("ids: an H×W uint32 array of the camera's " + std::to_string(k.height) + "×" +
                            std::to_string(k.width) + " pixels, as render() returns it");
    }
    const std::uint32_t* at = ids.data();
    const auto id_at = [&](const Eigen::Vector2d& pixel) -> std::uint32_t {
      const long u = std::lround(pixel.x()), v = std::lround(pixel.y());
      if (u < 0 || v < 0 || u >= k.width || v >= k.height) return 0;
      return at[v * k.width + u];
    };
    py::list shown;
    for (const eval::FruitDisk& d : eval::FruitDisks(k, world_from_camera, fruits_, id_at)) {
      shown.append(py::dict(py::arg("id") = d.id, py::arg("ripe") = d.ripe, py::arg("u") = d.centre.x(),
                            py::arg("v") = d.centre.y(), py::arg("radius_px") = d.radius_px,
                            py::arg("visible_fraction") = d.visible_fraction()));
    }
    return shown;
  }

  // ---- the arm ----
  sim::ArmModel& Arm() {
    CheckThread();
    if (scenario_.platform.type != sim::PlatformType::kArm)
      throw py::value_error("world.arm: the scenario's platform.type is " + std::string(core::NameOf(scenario_.platform.type)) +
                            ", not arm");
    if (!arm_) {
      auto arm = std::make_unique<sim::ArmModel>(sim::ArmModel::DefaultModelPath(),
                                                 sim::SensorMount(scenario_.platform.arm.camera_mount));
      try {
        plan_ = sim::ArmTrajectory::Plan(scenario_.platform.arm, *arm, *grove_);
      } catch (const core::InputError& e) {  // located in the scenario as read
        std::vector<core::Problem> problems = e.problems();
        for (core::Problem& p : problems) {
          if (p.file.empty()) p.file = file_;
        }
        throw ScenarioInputError(core::InputError(std::move(problems)));
      }
      q_ = plan_->JointsAt(0.0);
      arm_ = std::move(arm);  // only a planned arm is kept
    }
    return *arm_;
  }
  py::array BasePose() {
    Arm();
    return PoseArray(plan_->world_from_base());
  }
  // Joints that put the camera at world_from_camera (from the arm's joints now, and eight other
  // starts where those fail), or what is left where none do.
  sim::IkResult Solve(const py::handle& target) {
    const core::Rigid3d want = PoseOf(target, "target");
    sim::ArmModel& arm = Arm();
    const core::Rigid3d base_target = plan_->world_from_base().Inverse() * want;
    py::gil_scoped_release unlocked;
    return sim::SolveIkWithRestarts(arm, base_target, q_);
  }
  py::array Ik(const py::handle& target) {
    const sim::IkResult r = Solve(target);
    if (r.status != sim::IkResult::Status::kReached) {
      throw py::value_error("target: out of the arm's reach: its joints come no closer than " + Number(r.position_error_m) +
                            " m and " + Number(r.rotation_error_rad / core::kRadiansPerDegree) +
                            "° (reached: within 1e-05 m and 1e-05 rad); world.arm.reachable(target) asks first");
    }
    return Owned<double>(std::vector<double>(r.q.data(), r.q.data() + sim::kArmJoints), {sim::kArmJoints});
  }
  bool Reachable(const py::handle& target) { return Solve(target).status == sim::IkResult::Status::kReached; }
  void SetJoints(const py::handle& value) {
    CheckThread();
    sim::ArmModel& arm = Arm();
    const auto q = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
    if (!q || q.ndim() != 1 || q.shape(0) != sim::kArmJoints) throw py::value_error("q: 7 joint angles (rad), q1 … q7");
    for (int i = 0; i < sim::kArmJoints; ++i) {  // every angle checked before any is set
      const double x = q.data()[i], lo = arm.lower_limits()[i], hi = arm.upper_limits()[i];
      if (!(x >= lo && x <= hi)) {
        throw py::value_error("q[" + std::to_string(i) + "]: " + Number(x) + " rad is outside joint q" + std::to_string(i + 1) +
                              "'s limits [" + Number(lo) + ", " + Number(hi) + "]");
      }
    }
    for (int i = 0; i < sim::kArmJoints; ++i) q_[i] = q.data()[i];
  }
  py::array Joints() {
    Arm();
    return Owned<double>(std::vector<double>(q_.data(), q_.data() + sim::kArmJoints), {sim::kArmJoints});
  }
  py::array CameraPose() {
    sim::ArmModel& arm = Arm();
    return PoseArray(plan_->world_from_base() * arm.CameraPose(q_));
  }
  // The scenario's zigzag: every planned camera pose (N×7) and whether the arm reaches it; and
  // the frames `grove run` renders of it: each reached shot's capture time and the camera's pose
  // there (the joints' pose, not the planned one), exactly as the simulation computes it.
  py::dict Zigzag() {
    sim::ArmModel& arm = Arm();
    std::vector<double> planned, captured, times;
    std::vector<std::uint8_t> reached;
    const auto append = [](std::vector<double>& to, const core::Rigid3d& x) {
      for (double v : {x.translation.x(), x.translation.y(), x.translation.z(), x.rotation.x(), x.rotation.y(), x.rotation.z(),
                       x.rotation.w()})
        to.push_back(v);
    };
    for (const sim::Shot& s : plan_->shots()) {
      append(planned, s.world_from_camera);
      reached.push_back(s.reached);
      if (!s.reached) continue;
      times.push_back(s.capture_t_s);
      append(captured, plan_->world_from_base() * arm.CameraPose(plan_->JointsAt(s.capture_t_s)));
    }
    const auto n = static_cast<py::ssize_t>(reached.size()), m = static_cast<py::ssize_t>(times.size());
    py::dict d;
    d["planned"] = Owned<double>(std::move(planned), {n, 7});
    d["reached"] = Owned<bool>(std::move(reached), {n});
    d["capture_t"] = Owned<double>(std::move(times), {m});
    d["capture_poses"] = Owned<double>(std::move(captured), {m, 7});
    return d;
  }

  // ---- the episode as a Recording ----
  // The episode into a new run folder: every frame rendered so far, in order — camera/ (the
  // poses as the platform's reported-pose model reports them), truth/ (depth, ids, true poses),
  // each frame rendered again to the same bytes — every scan (ladar/scans.csv,
  // truth/ladar_clean.csv, truth/ladar_poses.tum) and fix (gps/fixes.nmea), the grove's truth and
  // scenario.yaml; then, with `pipeline`, the scenario's stages on it as `grove run` runs them
  // after its simulation (metrics.json; `summary` their headline). Returns the folder.
  fs::path Record(const fs::path& out, bool pipeline, std::string* summary) {
    CheckThread();
    if (out.empty()) throw py::value_error("out: an empty path; the episode goes into a new folder");
    sensors::CameraRenderer& renderer = Renderer();
    const auto run = Tag<RecordingInputError>([&] { return std::make_unique<core::RunFolder>(out); });
    {
      py::gil_scoped_release unlocked;
      core::WriteRecordingFile(run->dir(), core::files::kScenario, app::ResolvedScenarioYaml(scenario_));
      scenes::WriteGroveTruth(*grove_, run->dir());
      const sim::ReportedPoseModel reported(ReportedError(), scenario_.seed);
      sensors::CameraRecorder recorder(run->dir(), renderer.model());
      for (size_t i = 0; i < observed_.size(); ++i) {
        const core::StampedPose& o = observed_[i];
        recorder.Add(static_cast<int>(i), o.t_s, Observe(renderer, o.pose, o.t_s, static_cast<int>(i)), o.pose,
                     reported.Report(o.pose, i));
      }
      recorder.Finish();
      if (!observed_.empty()) {
        core::WritePoseUncertainty(run->dir(), reported.Stated());
        sim::RecordTreeViews(renderer, *grove_, run->dir());
      }
      if (!scans_taken_.empty()) {
        sensors::LadarRecorder ladar(scenario_.sensors.ladar);
        for (const TakenScan& s : scans_taken_) ladar.Add(s.beams, s.world_from_ladar);
        ladar.Write(run->dir());
      }
      if (!fixes_taken_.empty()) core::WriteGpsFixes(run->dir(), fixes_taken_);
      if (pipeline) *summary = app::RunPipeline(scenario_, run->dir());
      run->Commit();
    }
    return run->final_path();
  }

 private:
  // Every call on the thread that made the World: its OpenGL context is that thread's, and its
  // state (the episode, the caster, the drive) is built and changed with the GIL released.
  void CheckThread() const {
    if (std::this_thread::get_id() != thread_)
      throw std::runtime_error("World: use it from the thread that made it (its OpenGL context and episode are that thread's)");
  }
  sensors::CameraRenderer& Renderer() {
    CheckThread();
    if (!renderer_) {
      py::gil_scoped_release unlocked;
      renderer_ = std::make_unique<sensors::CameraRenderer>(*grove_, scenario_.sensors.camera);
    }
    return *renderer_;
  }
  // The reported-pose model of the scenario's platform (none for a platform without one).
  sim::ReportedPoseErrorOptions ReportedError() const {
    if (scenario_.platform.type == sim::PlatformType::kArm) return scenario_.platform.arm.reported_pose_error;
    if (scenario_.platform.type == sim::PlatformType::kVehicle) return scenario_.platform.vehicle.reported_pose_error;
    return {};
  }
  // Frame `index` as the camera delivers it (a still camera over a blurred exposure).
  sensors::CameraFrame Observe(sensors::CameraRenderer& renderer, const core::Rigid3d& pose, double t, int index) const {
    const sensors::CameraOptions& camera = scenario_.sensors.camera;
    const std::vector<core::Rigid3d> exposure(camera.motion_blur ? camera.blur_samples : 0, pose);
    return renderer.Render(pose, scenario_.seed, static_cast<std::uint64_t>(index), exposure, t);
  }

  app::Scenario scenario_;
  std::string file_;
  std::thread::id thread_;
  std::unique_ptr<scenes::Grove> grove_;
  std::vector<eval::TrueFruitDisk> fruits_;
  std::unique_ptr<sensors::CameraRenderer> renderer_;
  std::unique_ptr<sensors::RayGeometry> geometry_;
  std::unique_ptr<sensors::EmbreeCaster> caster_;
  std::unique_ptr<sensors::OccluderCaster> occluders_;
  int scans_ = 0;
  std::vector<core::StampedPose> observed_;  // every render: the episode
  struct TakenScan {
    std::vector<sensors::BeamRecord> beams;
    core::Rigid3d world_from_ladar;
  };
  std::vector<TakenScan> scans_taken_;
  std::vector<core::GnssFix> fixes_taken_;
  static constexpr double kStepS = 0.01;
  static constexpr double kMaxFixes =
      1e7;  // a year at 0.3 Hz: more is a mistake  // the simulation's clock (sim::SimulationInputs)
  std::unique_ptr<sim::PoseTrack> drive_;
  std::vector<sensors::GpsSample> drive_fixes_;  // the whole drive's, as `grove run` draws them
  double drive_t_ = 0.0;
  std::unique_ptr<sim::ArmModel> arm_;
  std::optional<sim::ArmTrajectory> plan_;
  sim::JointVector q_ = sim::JointVector::Zero();
};

}  // namespace

void BindWorld(py::module_& m) {
  PYBIND11_NUMPY_DTYPE(LadarRow, t_s, scan, beam, angle_rad, elevation_rad, range_m, clean_range_m, id, ox_m, oy_m, oz_m, dx, dy,
                       dz);
  PYBIND11_NUMPY_DTYPE(GpsRow, t_s, true_e_m, true_n_m, true_u_m, e_m, n_m, u_m, lat_deg, lon_deg, alt_m, quality);
  py::class_<World>(m, "World")
      .def(py::init<const ScenarioHandle&>(), py::arg("scenario"))
      .def("intrinsics", [](World& w) { return IntrinsicsDict(w.Intrinsics()); })
      .def("render", &World::Render, py::arg("pose"), py::arg("t") = 0.0)
      .def("frames", &World::Frames)
      .def("scan", &World::Scan, py::arg("pose"), py::arg("t") = 0.0)
      .def("gps_fixes", &World::Fixes, py::arg("t"), py::arg("positions"))
      .def("gps_fix", &World::FixAt, py::arg("t"))
      .def("fruits", &World::Fruits)
      .def("visible", &World::Visible, py::arg("ids"), py::arg("pose"))
      .def("arm_base_pose", &World::BasePose)
      .def("arm_ik", &World::Ik, py::arg("target"))
      .def("arm_reachable", &World::Reachable, py::arg("target"))
      .def("arm_set_joints", &World::SetJoints, py::arg("q"))
      .def("arm_joints", &World::Joints)
      .def("arm_camera_pose", &World::CameraPose)
      .def("arm_zigzag", &World::Zigzag)
      .def("vehicle_step", &World::Step, py::arg("dt"))
      .def("vehicle_t", &World::DriveTime)
      .def("vehicle_end", &World::DriveEnd)
      .def("vehicle_pose", &World::VehiclePose, py::arg("frame"))
      .def(
          "record",
          [](World& w, const fs::path& out, bool pipeline) {
            std::string summary;
            const fs::path path = w.Record(out, pipeline, &summary);
            return py::make_tuple(path, summary);
          },
          py::arg("out"), py::arg("pipeline") = true);
}

}  // namespace grove::python
