#include "sim/arm.h"

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <cstdio>
#include <mutex>
#include <string>

#include "core/data_dir.h"
#include "core/error.h"
#include "core/file_io.h"

namespace grove::sim {
namespace {

core::Rigid3d SitePose(const mjData* d, int site) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = d->site_xmat[9 * site + 3 * i + j];
  return core::Rigid3d(Eigen::Quaterniond(r),
                       Eigen::Vector3d(d->site_xpos[3 * site], d->site_xpos[3 * site + 1], d->site_xpos[3 * site + 2]));
}

// Rotation vector of a_from_b's rotation error: R_target · R_currentᵀ as axis·angle.
Eigen::Vector3d RotationError(const Eigen::Quaterniond& target, const Eigen::Quaterniond& current) {
  const Eigen::AngleAxisd aa(target * current.conjugate());
  double angle = aa.angle();
  Eigen::Vector3d axis = aa.axis();
  if (angle > M_PI) angle -= 2.0 * M_PI;
  return axis * angle;
}

}  // namespace

struct ArmModel::Impl {
  std::filesystem::path file;
  mjModel* model = nullptr;
  mutable mjData* data = nullptr;
  mutable std::mutex mutex;  // mjData is scratch space shared by the const queries
  int camera_site = -1, flange_site = -1;

  void Set(const JointVector& q) const {
    for (int i = 0; i < kArmJoints; ++i) data->qpos[model->jnt_qposadr[i]] = q[i];
    mj_kinematics(model, data);
    mj_comPos(model, data);
  }
};

ArmModel::ArmModel(const std::filesystem::path& mjcf, const core::Rigid3d& flange_from_camera) : impl_(std::make_unique<Impl>()) {
  char error[1024] = {0};
  impl_->file = mjcf;
  impl_->model = mj_loadXML(mjcf.c_str(), nullptr, error, sizeof(error));
  if (!impl_->model) throw core::InputError(core::Problem{mjcf.string(), 0, 0, "", std::string("MuJoCo: ") + error});
  if (impl_->model->njnt != kArmJoints) {
    throw core::InputError(core::Problem{mjcf.string(), 0, 0, "", "the arm needs 7 hinge joints"});
  }
  impl_->data = mj_makeData(impl_->model);
  impl_->camera_site = mj_name2id(impl_->model, mjOBJ_SITE, "camera");
  impl_->flange_site = mj_name2id(impl_->model, mjOBJ_SITE, "flange");
  if (impl_->camera_site < 0 || impl_->flange_site < 0) {
    throw core::InputError(core::Problem{mjcf.string(), 0, 0, "", "the arm needs sites 'flange' and 'camera'"});
  }
  // The camera rides on the last link: its site pose there is flange ∘ mount.
  mjModel* m = impl_->model;
  const int f = impl_->flange_site, c = impl_->camera_site;
  const Eigen::Vector3d flange_pos(m->site_pos[3 * f], m->site_pos[3 * f + 1], m->site_pos[3 * f + 2]);
  const Eigen::Quaterniond flange_q(m->site_quat[4 * f], m->site_quat[4 * f + 1], m->site_quat[4 * f + 2],
                                    m->site_quat[4 * f + 3]);
  const core::Rigid3d link_from_camera = core::Rigid3d(flange_q, flange_pos) * flange_from_camera;
  for (int i = 0; i < 3; ++i) m->site_pos[3 * c + i] = link_from_camera.translation[i];
  m->site_quat[4 * c] = link_from_camera.rotation.w();
  m->site_quat[4 * c + 1] = link_from_camera.rotation.x();
  m->site_quat[4 * c + 2] = link_from_camera.rotation.y();
  m->site_quat[4 * c + 3] = link_from_camera.rotation.z();
  for (int i = 0; i < kArmJoints; ++i) {
    lower_[i] = m->jnt_range[2 * i];
    upper_[i] = m->jnt_range[2 * i + 1];
  }
}

ArmModel::~ArmModel() {
  if (impl_->data) mj_deleteData(impl_->data);
  if (impl_->model) mj_deleteModel(impl_->model);
}

core::Rigid3d ArmModel::CameraPose(const JointVector& q) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->Set(q);
  return SitePose(impl_->data, impl_->camera_site);
}

core::Rigid3d ArmModel::FlangePose(const JointVector& q) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->Set(q);
  return SitePose(impl_->data, impl_->flange_site);
}

Eigen::Matrix<double, 6, kArmJoints> ArmModel::Jacobian(const JointVector& q) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->Set(q);
  const int nv = impl_->model->nv;
  std::vector<mjtNum> jacp(3 * nv), jacr(3 * nv);
  mj_jacSite(impl_->model, impl_->data, jacp.data(), jacr.data(), impl_->camera_site);
  Eigen::Matrix<double, 6, kArmJoints> j;
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < kArmJoints; ++k) {
      j(r, k) = jacp[r * nv + k];
      j(3 + r, k) = jacr[r * nv + k];
    }
  }
  return j;
}

bool ArmModel::WithinLimits(const JointVector& q) const {
  return (q.array() >= lower_.array()).all() && (q.array() <= upper_.array()).all();
}

IkResult ArmModel::SolveIk(const core::Rigid3d& target, const JointVector& seed, double position_tol_m,
                           double rotation_tol_rad) const {
  IkResult r;
  JointVector q = seed.cwiseMax(lower_).cwiseMin(upper_);
  constexpr int kMaxIterations = 400;
  for (r.iterations = 0; r.iterations < kMaxIterations; ++r.iterations) {
    const core::Rigid3d current = CameraPose(q);
    Eigen::Matrix<double, 6, 1> e;
    e.head<3>() = target.translation - current.translation;
    e.tail<3>() = RotationError(target.rotation, current.rotation);
    r.position_error_m = e.head<3>().norm();
    r.rotation_error_rad = e.tail<3>().norm();
    if (r.position_error_m < position_tol_m && r.rotation_error_rad < rotation_tol_rad) {
      r.status = IkResult::Status::kReached;
      break;
    }
    // Damped least squares: dq = Jᵀ (J Jᵀ + λ² I)⁻¹ e, with the step capped.
    const Eigen::Matrix<double, 6, kArmJoints> j = Jacobian(q);
    const double lambda = 0.02;
    const Eigen::Matrix<double, 6, 6> a = j * j.transpose() + lambda * lambda * Eigen::Matrix<double, 6, 6>::Identity();
    JointVector dq = j.transpose() * a.ldlt().solve(e);
    const double largest = dq.cwiseAbs().maxCoeff();
    if (largest > 0.3) dq *= 0.3 / largest;
    q = (q + dq).cwiseMax(lower_).cwiseMin(upper_);
  }
  r.q = q;
  return r;
}

void ArmModel::WriteMjcf(const std::filesystem::path& file, const core::Rigid3d& world_from_base, const JointVector& home,
                         double fovy_deg) const {
  // The source model's text with four elements rewritten, so its comments travel with it.
  // (MuJoCo's own mj_saveLastXML would drop them, writes 6 digits and does not write cameras back.)
  std::string xml = core::ReadFile(impl_->file);
  const auto replace = [&](const std::string& opening, const std::string& element, bool whole) {
    const size_t start = xml.find(opening);
    const size_t end = start == std::string::npos ? start : xml.find(whole ? "/>" : ">", start);
    if (end == std::string::npos) throw core::RuntimeError(impl_->file.string() + ": no " + opening + "…> to rewrite");
    xml.replace(start, end + (whole ? 2 : 1) - start, element);
  };
  const auto pose = [](const core::Rigid3d& t) {
    char text[160];
    std::snprintf(text, sizeof(text), "pos=\"%.9g %.9g %.9g\" quat=\"%.12g %.12g %.12g %.12g\"", t.translation.x(),
                  t.translation.y(), t.translation.z(), t.rotation.w(), t.rotation.x(), t.rotation.y(), t.rotation.z());
    return std::string(text);
  };
  replace("<body name=\"trailer\"", "<body name=\"trailer\" " + pose(world_from_base) + ">", false);
  // MuJoCo's camera looks along its −z with y up: the OpenCV camera site turned π about x.
  const mjModel* m = impl_->model;
  const int c = impl_->camera_site;
  const core::Rigid3d link_from_site(
      Eigen::Quaterniond(m->site_quat[4 * c], m->site_quat[4 * c + 1], m->site_quat[4 * c + 2], m->site_quat[4 * c + 3]),
      Eigen::Vector3d(m->site_pos[3 * c], m->site_pos[3 * c + 1], m->site_pos[3 * c + 2]));
  const core::Rigid3d site_from_mujoco_camera(Eigen::Quaterniond(0.0, 1.0, 0.0, 0.0), Eigen::Vector3d::Zero());
  replace("<site name=\"camera\"", "<site name=\"camera\" " + pose(link_from_site) + "/>", true);
  char fovy[48];
  std::snprintf(fovy, sizeof(fovy), " fovy=\"%.9g\"/>", fovy_deg);
  replace("<camera name=\"camera\"", "<camera name=\"camera\" " + pose(link_from_site * site_from_mujoco_camera) + fovy, true);
  std::string q;
  for (int i = 0; i < kArmJoints; ++i) {
    char v[32];
    std::snprintf(v, sizeof(v), "%s%.12g", i ? " " : "", home[i]);
    q += v;
  }
  replace("<key name=\"home\"", "<key name=\"home\" qpos=\"" + q + "\" ctrl=\"" + q + "\"/>", true);
  core::WriteFileAtomic(file, xml);
}

std::filesystem::path ArmModel::DefaultModelPath() {
  return core::DataFile("models/r1207_arm.xml");
}

}  // namespace grove::sim
