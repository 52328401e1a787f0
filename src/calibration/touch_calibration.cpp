// SPDX-License-Identifier: MIT
#include "calibration/touch_calibration.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <ceres/ceres.h>
#include <ceres/manifold.h>
#include <ceres/rotation.h>
#include <cmath>
#include <memory>
#include <set>

#include "core/error.h"
#include "core/fnv_hash.h"
#include "core/number_text.h"
#include "core/units.h"
#include "hand/kinematics.h"

namespace hx::calibration {

namespace {

constexpr const char* kWhere = "hx::calibration::calibrateByTouch()";
// Offsets shorter than this are not bones: scaling them changes nothing.
constexpr double kMinBone_m = 1e-6;
// The ceres block size stride for the dynamic residuals.
constexpr int kStride = 8;

// One frame of a finger's chain from the wrist: its pose in its parent is
// `R_offset, scale * t_offset`, then a turn about `axis` by its joint's angle.
struct Link {
  Matrix3 R_offset = Matrix3::Identity();
  Vector3 t_offset = Vector3::Zero();
  int frame = -1;
  int joint = -1;
  Vector3 axis = Vector3::UnitZ();
};

std::vector<Link> chainToFingertip(const hand::HandModel& model, hand::Finger finger) {
  std::vector<Link> chain;
  for (int f = model.fingertipFrame(finger); f >= 0; f = model.frames()[f].parent) {
    const hand::Frame& frame = model.frames()[f];
    Link link{frame.offset.linear(), frame.offset.translation(), f, frame.joint, Vector3::UnitZ()};
    if (frame.joint >= 0) link.axis = model.joints()[frame.joint].axis;
    chain.push_back(link);
  }
  std::reverse(chain.begin(), chain.end());
  return chain;
}

// The parameters, each block starting at zero: the start calibration is the origin.
struct Estimate {
  std::array<double, 6> band{};            // rotation vector (rad) and translation (m) of T_delta
  std::array<double, 3> creep{};           // the band's creep up to the last touch, m/s in its frame
  std::vector<double> bone;                // per frame: scale - 1
  std::vector<std::vector<double>> glove;  // per joint driven by sensors: offset, then each gain's change
  std::vector<std::vector<int>> glove_sensors;  // per joint: the sensors its gains multiply
  int gauge_joint = -1;                         // its offset stays where the held poses put it
};

// The joint whose offset is a turn of the band: the first one every fingertip's chain passes
// with no joint before it. Changing its offset moves every fingertip exactly as turning
// T_band_wrist about its axis does, so the touches cannot tell them apart; the held poses keep it.
int gaugeJoint(const hand::HandModel& model) {
  std::vector<std::vector<Link>> chains;
  chains.reserve(hand::kFingerCount);
  for (hand::Finger finger : hand::kAllFingers) chains.push_back(chainToFingertip(model, finger));
  for (std::size_t i = 0; i < chains.front().size(); ++i) {
    const int frame = chains.front()[i].frame;
    for (const std::vector<Link>& chain : chains) {
      if (i >= chain.size() || chain[i].frame != frame) return -1;
    }
    if (chains.front()[i].joint >= 0) return chains.front()[i].joint;
  }
  return -1;
}

Estimate startEstimate(const hand::HandModel& model, const glove::GloveCalibration& glove) {
  Estimate estimate;
  estimate.gauge_joint = gaugeJoint(model);
  estimate.bone.assign(model.frames().size(), 0.0);
  const auto dof = static_cast<std::size_t>(model.dof());
  estimate.glove.resize(dof);
  estimate.glove_sensors.resize(dof);
  for (std::size_t j = 0; j < dof; ++j) {
    if (glove.profile().jointSources()[j].kind != glove::JointSource::Kind::kSensor) continue;
    for (Eigen::Index s = 0; s < glove.gain().cols(); ++s) {
      if (glove.gain()(static_cast<Eigen::Index>(j), s) != 0.0)
        estimate.glove_sensors[j].push_back(static_cast<int>(s));
    }
    estimate.glove[j].assign(1 + estimate.glove_sensors[j].size(), 0.0);
  }
  return estimate;
}

// How a joint's angle depends on the glove's parameters for one raw reading: the start
// calibration's angle plus `ratio * (offset change + sum of gain changes * raw)` of the joint
// it follows (itself when a sensor drives it); a fixed joint has no block.
struct JointTerm {
  double theta_start = 0.0;
  int source_joint = -1;
  double ratio = 1.0;
};

JointTerm jointTerm(const glove::GloveProfile& profile, int joint, const hand::JointVector& theta_start) {
  JointTerm term{theta_start[joint], -1, 1.0};
  int j = joint;
  for (std::size_t guard = 0; guard <= profile.jointSources().size(); ++guard) {
    const glove::JointSource& source = profile.jointSources()[j];
    if (source.kind == glove::JointSource::Kind::kSensor) {
      term.source_joint = j;
      return term;
    }
    if (source.kind == glove::JointSource::Kind::kFixed) return term;
    term.ratio *= source.ratio;
    j = source.followed_joint;
  }
  return term;
}

// Everything one sample's residual needs, and the parameter blocks it reads, in order: the
// band, its creep, one block per scaled bone of the chain, one per glove joint the chain depends on.
struct SampleModel {
  std::vector<Link> chain;
  std::vector<int> bone_block;   // per link: index of its block, -1 when it is no bone
  std::vector<JointTerm> joint;  // per link (theta_start unused when it has no joint)
  std::vector<int> glove_block;  // per link: index of its source joint's block, -1 when none
  Eigen::VectorXd raw;
  Transform3 T_world_band = Transform3::Identity();
  Transform3 T_band_wrist_start = Transform3::Identity();
  double before_end_s = 0.0;  // how long before the last touch's last sample it was taken
  std::vector<double*> blocks;
  std::vector<int> block_sizes;
  std::vector<int> glove_joint_of_block;  // per block: the joint whose glove block it is, or -1
};

SampleModel sampleModel(const hand::HandModel& model, const glove::GloveCalibration& glove,
                        const Transform3& T_band_wrist_start, hand::Finger finger, const TouchSample& sample,
                        double before_end_s, Estimate& estimate) {
  SampleModel m;
  m.chain = chainToFingertip(model, finger);
  m.raw = sample.raw;
  m.T_world_band = sample.T_world_band;
  m.T_band_wrist_start = T_band_wrist_start;
  m.before_end_s = before_end_s;
  m.blocks.push_back(estimate.band.data());
  m.block_sizes.push_back(6);
  m.glove_joint_of_block.push_back(-1);
  m.blocks.push_back(estimate.creep.data());
  m.block_sizes.push_back(3);
  m.glove_joint_of_block.push_back(-1);
  const hand::JointVector theta_start = glove.jointAngles(sample.raw);
  std::vector<int> block_of_joint(static_cast<std::size_t>(model.dof()), -1);
  for (const Link& link : m.chain) {
    int bone = -1;
    if (link.t_offset.norm() > kMinBone_m) {
      bone = static_cast<int>(m.blocks.size());
      m.blocks.push_back(&estimate.bone[link.frame]);
      m.block_sizes.push_back(1);
      m.glove_joint_of_block.push_back(-1);
    }
    m.bone_block.push_back(bone);
    JointTerm term;
    int glove_block = -1;
    if (link.joint >= 0) {
      const std::optional<hand::JointMimic>& mimic = model.joints()[link.joint].mimic;
      if (mimic) {
        // A joint the model couples to another turns by its rule, whatever the glove says.
        term = jointTerm(glove.profile(), mimic->joint, theta_start);
        term.theta_start = mimic->multiplier * theta_start[mimic->joint] + mimic->offset_rad;
        term.ratio *= mimic->multiplier;
      } else {
        term = jointTerm(glove.profile(), link.joint, theta_start);
      }
      if (term.source_joint >= 0) {
        int& block = block_of_joint[term.source_joint];
        if (block < 0) {
          block = static_cast<int>(m.blocks.size());
          m.blocks.push_back(estimate.glove[term.source_joint].data());
          m.block_sizes.push_back(static_cast<int>(estimate.glove[term.source_joint].size()));
          m.glove_joint_of_block.push_back(term.source_joint);
        }
        glove_block = block;
      }
    }
    m.joint.push_back(term);
    m.glove_block.push_back(glove_block);
  }
  return m;
}

template <typename T>
using Vec3 = Eigen::Matrix<T, 3, 1>;
template <typename T>
using Mat3 = Eigen::Matrix<T, 3, 3>;

template <typename T>
Mat3<T> rotationOf(const T* rotation_vector) {
  Mat3<T> R;
  ceres::AngleAxisToRotationMatrix(rotation_vector, R.data());  // column-major, as Eigen's
  return R;
}

// The fingertip in the world, for the parameters in `p` (blocks in SampleModel order).
template <typename T>
Vec3<T> predictFingertip(const SampleModel& m, const std::vector<std::vector<int>>& glove_sensors,
                         T const* const* p) {
  Mat3<T> R = Mat3<T>::Identity();
  Vec3<T> t = Vec3<T>::Zero();
  for (std::size_t i = 0; i < m.chain.size(); ++i) {
    const Link& link = m.chain[i];
    const T scale = m.bone_block[i] >= 0 ? T(1.0) + p[m.bone_block[i]][0] : T(1.0);
    t += R * (link.t_offset.cast<T>() * scale);
    R = R * link.R_offset.cast<T>();
    if (link.joint < 0) continue;
    const JointTerm& term = m.joint[i];
    T theta(term.theta_start);
    if (m.glove_block[i] >= 0) {
      const T* block = p[m.glove_block[i]];
      T change = block[0];
      const std::vector<int>& sensors = glove_sensors[term.source_joint];
      for (std::size_t k = 0; k < sensors.size(); ++k) change += block[1 + k] * m.raw[sensors[k]];
      theta += term.ratio * change;
    }
    const Vec3<T> turn = link.axis.cast<T>() * theta;
    R = R * rotationOf(turn.data());
  }
  // T_band_wrist = T_delta * T_start at the end of the touches; the band crept there.
  const Mat3<T> R_delta = rotationOf(p[0]);
  const Vec3<T> t_delta(p[0][3], p[0][4], p[0][5]);
  const Vec3<T> creep(p[1][0], p[1][1], p[1][2]);
  const Vec3<T> p_band =
      R_delta * (m.T_band_wrist_start.linear().cast<T>() * t + m.T_band_wrist_start.translation().cast<T>()) +
      t_delta - creep * T(m.before_end_s);
  return m.T_world_band.linear().cast<T>() * p_band + m.T_world_band.translation().cast<T>();
}

struct TouchCost {
  const SampleModel* model;
  const std::vector<std::vector<int>>* glove_sensors;
  TouchTarget target;
  double weight;  // 1 / (sd * sqrt(samples of the touch))

  template <typename T>
  bool operator()(T const* const* p, T* residual) const {
    const Vec3<T> d = predictFingertip(*model, *glove_sensors, p) - target.p_world.cast<T>();
    if (target.kind == TouchTarget::Kind::kPlane) {
      residual[0] = d.dot(target.n_world.cast<T>()) * weight;
    } else {
      for (int k = 0; k < 3; ++k) residual[k] = d[k] * weight;
    }
    return true;
  }
};

// A Gaussian prior at zero: each parameter divided by its sd.
class PriorCost final : public ceres::CostFunction {
 public:
  explicit PriorCost(std::vector<double> sd) : inverse_sd_(sd.size()) {
    for (std::size_t i = 0; i < sd.size(); ++i) inverse_sd_[i] = 1.0 / sd[i];
    set_num_residuals(static_cast<int>(sd.size()));
    mutable_parameter_block_sizes()->push_back(static_cast<int>(sd.size()));
  }
  bool Evaluate(double const* const* p, double* residuals, double** jacobians) const override {
    const std::size_t n = inverse_sd_.size();
    for (std::size_t i = 0; i < n; ++i) residuals[i] = p[0][i] * inverse_sd_[i];
    if (jacobians && jacobians[0]) {
      std::fill(jacobians[0], jacobians[0] + n * n, 0.0);
      for (std::size_t i = 0; i < n; ++i) jacobians[0][i * n + i] = inverse_sd_[i];
    }
    return true;
  }

 private:
  std::vector<double> inverse_sd_;
};

// The samples a touch contributes: at most `count`, evenly spread over the press.
std::vector<const TouchSample*> spreadSamples(const Touch& touch, int count) {
  std::vector<const TouchSample*> chosen;
  const auto n = static_cast<int>(touch.samples.size());
  const int take = std::min(n, std::max(1, count));
  for (int i = 0; i < take; ++i) {
    const int index = take == 1 ? n / 2 : static_cast<int>(std::lround(i * (n - 1.0) / (take - 1.0)));
    chosen.push_back(&touch.samples[static_cast<std::size_t>(index)]);
  }
  return chosen;
}

// One solve over the touches `use` says to use, from the start; the estimate it ends at.
struct Solve {
  Estimate estimate;
  std::vector<std::unique_ptr<SampleModel>> samples;
  std::set<double*> used_blocks;
  int iterations = 0;
};

void solve(const hand::HandModel& model, const glove::GloveCalibration& glove,
           const Transform3& T_band_wrist_start, const std::vector<Touch>& touches, Timestamp end,
           const std::vector<bool>& use, const TouchCalibrationOptions& options, Solve& result,
           ceres::Problem& problem) {
  result.estimate = startEstimate(model, glove);
  Estimate& estimate = result.estimate;
  for (std::size_t i = 0; i < touches.size(); ++i) {
    if (!use[i]) continue;
    const Touch& touch = touches[i];
    const std::vector<const TouchSample*> chosen = spreadSamples(touch, options.samples_per_touch);
    const double weight = 1.0 / (mmToM(options.touch_sd_mm) * std::sqrt(static_cast<double>(chosen.size())));
    for (const TouchSample* sample : chosen) {
      result.samples.push_back(std::make_unique<SampleModel>(sampleModel(
          model, glove, T_band_wrist_start, touch.finger, *sample, toSeconds(end - sample->time), estimate)));
      const SampleModel& m = *result.samples.back();
      auto* cost = new ceres::DynamicAutoDiffCostFunction<TouchCost, kStride>(
          new TouchCost{&m, &estimate.glove_sensors, touch.target, weight});
      for (int size : m.block_sizes) cost->AddParameterBlock(size);
      cost->SetNumResiduals(touch.target.kind == TouchTarget::Kind::kPlane ? 1 : 3);
      problem.AddResidualBlock(cost, new ceres::HuberLoss(options.robust_scale_sd), m.blocks);
      result.used_blocks.insert(m.blocks.begin(), m.blocks.end());
    }
  }
  // The priors, on the blocks the touches reach.
  const double band_sd_rad = degToRad(options.band_offset_sd_deg);
  const double band_sd_m = mmToM(options.band_offset_sd_mm);
  problem.AddResidualBlock(
      new PriorCost({band_sd_rad, band_sd_rad, band_sd_rad, band_sd_m, band_sd_m, band_sd_m}), nullptr,
      estimate.band.data());
  // A creep in some direction: a third of its square on each axis. A band that holds still
  // (a robot's mount) has none.
  if (options.band_slip_mm_per_min > 0.0) {
    const double creep_sd_m_per_s = mmToM(options.band_slip_mm_per_min) / 60.0 / std::sqrt(3.0);
    problem.AddResidualBlock(new PriorCost({creep_sd_m_per_s, creep_sd_m_per_s, creep_sd_m_per_s}), nullptr,
                             estimate.creep.data());
  } else {
    problem.SetParameterBlockConstant(estimate.creep.data());
  }
  for (double& bone : estimate.bone) {
    if (result.used_blocks.count(&bone))
      problem.AddResidualBlock(new PriorCost({options.bone_scale_sd}), nullptr, &bone);
  }
  for (std::size_t j = 0; j < estimate.glove.size(); ++j) {
    std::vector<double>& block = estimate.glove[j];
    if (block.empty() || !result.used_blocks.count(block.data())) continue;
    std::vector<double> sd{degToRad(options.glove_offset_sd_deg)};
    for (int s : estimate.glove_sensors[j]) {
      const glove::SensorSpec& sensor = glove.profile().sensors()[static_cast<std::size_t>(s)];
      sd.push_back(degToRad(options.glove_gain_sd_deg) / (sensor.raw_max - sensor.raw_min));
    }
    problem.AddResidualBlock(new PriorCost(std::move(sd)), nullptr, block.data());
    if (static_cast<int>(j) == estimate.gauge_joint) {
      problem.SetManifold(block.data(), new ceres::SubsetManifold(static_cast<int>(block.size()), {0}));
    }
  }

  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.max_num_iterations = 100;
  solver.num_threads = 1;
  solver.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  result.iterations = static_cast<int>(summary.iterations.size());
}

// What an estimate makes of the start calibration.
glove::GloveCalibration gloveOf(const glove::GloveCalibration& start, const Estimate& estimate) {
  Eigen::MatrixXd gain = start.gain();
  Eigen::VectorXd offset = start.offset();
  for (std::size_t j = 0; j < estimate.glove.size(); ++j) {
    if (estimate.glove[j].empty()) continue;
    const auto row = static_cast<Eigen::Index>(j);
    offset[row] += estimate.glove[j][0];
    for (std::size_t k = 0; k < estimate.glove_sensors[j].size(); ++k)
      gain(row, estimate.glove_sensors[j][k]) += estimate.glove[j][1 + k];
  }
  glove::GloveCalibration result(start.profile(), start.method(), gain, offset);
  result.date_utc = start.date_utc;
  result.raw_data_hash = start.raw_data_hash;
  result.poses = start.poses;
  result.residuals = start.residuals;
  return result;
}

Transform3 bandOf(const Transform3& T_band_wrist_start, const Estimate& estimate) {
  Transform3 T_delta = Transform3::Identity();
  const Vector3 rotation(estimate.band[0], estimate.band[1], estimate.band[2]);
  if (rotation.norm() > 0.0)
    T_delta.linear() = Eigen::AngleAxisd(rotation.norm(), rotation.normalized()).toRotationMatrix();
  T_delta.translation() = Vector3(estimate.band[3], estimate.band[4], estimate.band[5]);
  return T_delta * T_band_wrist_start;
}

std::vector<double> bonesOf(const Estimate& estimate) {
  std::vector<double> scales(estimate.bone.size());
  for (std::size_t i = 0; i < scales.size(); ++i) scales[i] = 1.0 + estimate.bone[i];
  return scales;
}

Vector3 creepOf(const Estimate& estimate) {
  return {estimate.creep[0], estimate.creep[1], estimate.creep[2]};
}

// The mean distance from its target of a touch's fingertip, over all its samples, with the
// band where it sat at each (`T_band_wrist` at `end`, creeping by `creep_m_per_s`).
double touchResidual_m(const hand::HandModel& scaled_model, const glove::GloveCalibration& glove,
                       const Transform3& T_band_wrist, const Vector3& creep_m_per_s, Timestamp end,
                       const Touch& touch) {
  double sum = 0.0;
  for (const TouchSample& sample : touch.samples) {
    Transform3 T_band_wrist_then = T_band_wrist;
    T_band_wrist_then.translation() -= creep_m_per_s * toSeconds(end - sample.time);
    sum += distanceFromTarget(touch.target,
                              fingertipInWorld(scaled_model, glove, T_band_wrist_then, touch.finger, sample));
  }
  return sum / static_cast<double>(touch.samples.size());
}

double rms(const std::vector<double>& values) {
  double sum = 0.0;
  for (double v : values) sum += v * v;
  return values.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(values.size()));
}

// The finger-specific flexion of one sample: the sum of the flexion joints that only this
// finger's chain has (not the wrist's).
double curl(const hand::HandModel& model, const glove::GloveCalibration& glove, hand::Finger finger,
            const TouchSample& sample) {
  std::set<int> shared;
  for (hand::Finger other : hand::kAllFingers) {
    if (other == finger) continue;
    for (const Link& link : chainToFingertip(model, other)) shared.insert(link.joint);
  }
  const hand::JointVector theta = glove.jointAngles(sample.raw);
  double sum = 0.0;
  for (const Link& link : chainToFingertip(model, finger)) {
    if (link.joint < 0 || shared.count(link.joint) || std::abs(link.axis.y()) < 0.9) continue;
    if (std::isfinite(theta[link.joint])) sum += theta[link.joint];
  }
  return sum;
}

void checkTouches(const hand::HandModel& model, const glove::GloveCalibration& glove,
                  const std::vector<Touch>& touches, const TouchCalibrationOptions& options) {
  if (static_cast<int>(touches.size()) < options.min_touches) {
    throwInvalidArgument(kWhere, expectedGot("at least " + std::to_string(options.min_touches) + " touches",
                                             std::to_string(touches.size())) +
                                     ": touch more dots, with different fingers");
  }
  for (std::size_t i = 0; i < touches.size(); ++i) {
    const Touch& touch = touches[i];
    const std::string which = "touch " + std::to_string(i + 1) + " (" + describeTouch(touch) + ")";
    if (touch.samples.empty()) {
      throwInvalidArgument(kWhere,
                           which + " has no contact: the " + hand::fingerName(touch.finger) +
                               "'s switch never closed while it was prompted; touch it again, pressing until "
                               "the contact registers");
    }
    for (const TouchSample& sample : touch.samples) {
      if (sample.raw.size() != glove.profile().sensorCount()) {
        throwInvalidArgument(kWhere,
                             which + ": " +
                                 expectedGot(std::to_string(glove.profile().sensorCount()) + " sensor values",
                                             std::to_string(sample.raw.size())));
      }
      const Vector3 p = fingertipInWorld(model, glove, Transform3::Identity(), touch.finger, sample);
      if (!p.allFinite() || !sample.T_world_band.matrix().allFinite()) {
        throwInvalidArgument(kWhere, which + " has a sample at " + fixedText(sample.time.seconds(), 3) +
                                         " s whose glove reading or band pose is not a number");
      }
    }
    if (touch.target.kind == TouchTarget::Kind::kPlane && std::abs(touch.target.n_world.norm() - 1.0) > 1e-6)
      throwInvalidArgument(kWhere, which + ": the plane's normal is not a unit vector");
  }
  // One finger in one pose constrains nothing but where that fingertip is.
  std::set<hand::Finger> fingers;
  for (const Touch& touch : touches) fingers.insert(touch.finger);
  if (fingers.size() == 1) {
    double low = 1e9, high = -1e9;
    for (const Touch& touch : touches) {
      const double c = curl(model, glove, touch.finger, touch.samples[touch.samples.size() / 2]);
      low = std::min(low, c);
      high = std::max(high, c);
    }
    if (radToDeg(high - low) < options.min_flexion_span_deg) {
      throwInvalidArgument(kWhere, std::string("a degenerate set of touches: every touch is with the ") +
                                       hand::fingerName(*fingers.begin()) +
                                       " in one pose (its flexion spans " +
                                       fixedText(radToDeg(high - low), 1) +
                                       " deg); touch with the other fingers too, curled and flat");
    }
  }
}

// Every parameter block the solver can have, in the order of ParameterCovariance: the band,
// the bones, the glove blocks; and each one's prior sd, for the blocks no touch reached.
struct Layout {
  std::vector<int> bone_frames, glove_joints;
  std::vector<std::pair<const double*, int>> blocks;  // start, size
  std::vector<double> prior_sd;                       // per parameter
};

Layout layoutOf(const hand::HandModel& model, const glove::GloveCalibration& glove,
                const TouchCalibrationOptions& options, const Estimate& estimate) {
  Layout layout;
  layout.blocks.emplace_back(estimate.band.data(), 6);
  const double band_sd_rad = degToRad(options.band_offset_sd_deg),
               band_sd_m = mmToM(options.band_offset_sd_mm);
  layout.prior_sd = {band_sd_rad, band_sd_rad, band_sd_rad, band_sd_m, band_sd_m, band_sd_m};
  for (std::size_t f = 0; f < model.frames().size(); ++f) {
    if (model.frames()[f].offset.translation().norm() <= kMinBone_m) continue;
    layout.bone_frames.push_back(static_cast<int>(f));
    layout.blocks.emplace_back(&estimate.bone[f], 1);
    layout.prior_sd.push_back(options.bone_scale_sd);
  }
  for (std::size_t j = 0; j < estimate.glove.size(); ++j) {
    if (estimate.glove[j].empty()) continue;
    layout.glove_joints.push_back(static_cast<int>(j));
    layout.blocks.emplace_back(estimate.glove[j].data(), static_cast<int>(estimate.glove[j].size()));
    // The gauge joint's offset is held where the held poses put it; the band's turn carries it.
    layout.prior_sd.push_back(
        static_cast<int>(j) == estimate.gauge_joint ? 0.0 : degToRad(options.glove_offset_sd_deg));
    for (int s : estimate.glove_sensors[j]) {
      const glove::SensorSpec& sensor = glove.profile().sensors()[static_cast<std::size_t>(s)];
      layout.prior_sd.push_back(degToRad(options.glove_gain_sd_deg) / (sensor.raw_max - sensor.raw_min));
    }
  }
  return layout;
}

// The covariance over the layout's blocks, and the band creep's into `creep_covariance`.
HandCalibration::ParameterCovariance parameterCovariance(const hand::HandModel& model,
                                                         const glove::GloveCalibration& glove,
                                                         const TouchCalibrationOptions& options,
                                                         const Solve& all, ceres::Problem& problem,
                                                         Matrix3& creep_covariance) {
  const Layout layout = layoutOf(model, glove, options, all.estimate);
  HandCalibration::ParameterCovariance result{
      layout.bone_frames, layout.glove_joints, {}, {}, Matrix3::Zero()};
  // The blocks the touches reached, jointly from Ceres; the others keep their priors.
  std::vector<const double*> used;
  std::vector<Eigen::Index> used_at;
  Eigen::Index size = 0;
  for (const auto& [block, block_size] : layout.blocks) {
    if (block == all.estimate.band.data() || all.used_blocks.count(const_cast<double*>(block))) {
      used.push_back(block);
      used_at.push_back(size);
    }
    size += block_size;
  }
  // The creep is solved with the band: its share of the band's uncertainty is kept, and its
  // own is returned apart.
  const bool creeps = !problem.IsParameterBlockConstant(all.estimate.creep.data());
  if (creeps) {
    used.push_back(all.estimate.creep.data());
    used_at.push_back(-1);
  }
  // The inverse of the Gauss-Newton information J'J over the used blocks, as Ceres' own
  // covariance gives it (its DENSE_SVD with null_space_rank -1), but with the columns in the
  // order asked for: Ceres orders them by the blocks' addresses, which differ from run to run,
  // and the sums in another order differ in their last digits.
  ceres::Problem::EvaluateOptions evaluate;
  for (const double* block : used) evaluate.parameter_blocks.push_back(const_cast<double*>(block));
  evaluate.num_threads = 1;
  ceres::CRSMatrix crs;
  if (!problem.Evaluate(evaluate, nullptr, nullptr, nullptr, &crs)) return result;
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int r = 0; r < crs.num_rows; ++r)
    for (int k = crs.rows[static_cast<std::size_t>(r)]; k < crs.rows[static_cast<std::size_t>(r) + 1]; ++k)
      jacobian(r, crs.cols[static_cast<std::size_t>(k)]) = crs.values[static_cast<std::size_t>(k)];
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> information(jacobian.transpose() * jacobian);
  const Eigen::VectorXd& lambda = information.eigenvalues();
  constexpr double kMinReciprocalCondition = 1e-14;  // Ceres' default
  Eigen::VectorXd inverse = Eigen::VectorXd::Zero(lambda.size());
  for (Eigen::Index i = 0; i < lambda.size(); ++i)
    if (lambda[i] > kMinReciprocalCondition * lambda.maxCoeff()) inverse[i] = 1.0 / lambda[i];
  const Eigen::MatrixXd tangent =
      information.eigenvectors() * inverse.asDiagonal() * information.eigenvectors().transpose();
  // From each block's tangent space to its own parameters (a held gauge parameter gets none).
  Eigen::Index used_size = 0;
  for (const double* block : used) used_size += problem.ParameterBlockSize(block);
  Eigen::MatrixXd plus = Eigen::MatrixXd::Zero(used_size, tangent.rows());
  Eigen::Index ambient_at = 0, tangent_at = 0;
  for (const double* block : used) {
    const int ambient_size = problem.ParameterBlockSize(block);
    const int tangent_size = problem.ParameterBlockTangentSize(block);
    if (const ceres::Manifold* manifold = problem.GetManifold(block)) {
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jacobian_plus(ambient_size,
                                                                                           tangent_size);
      manifold->PlusJacobian(block, jacobian_plus.data());
      plus.block(ambient_at, tangent_at, ambient_size, tangent_size) = jacobian_plus;
    } else {
      plus.block(ambient_at, tangent_at, ambient_size, tangent_size).setIdentity();
    }
    ambient_at += ambient_size;
    tangent_at += tangent_size;
  }
  const Eigen::MatrixXd joint = plus * tangent * plus.transpose();
  result.matrix = Eigen::MatrixXd::Zero(size, size);
  for (Eigen::Index i = 0; i < size; ++i)
    result.matrix(i, i) = std::pow(layout.prior_sd[static_cast<std::size_t>(i)], 2);
  // Scatter the joint matrix to where its blocks sit.
  std::vector<Eigen::Index> at_of_used_parameter;
  for (std::size_t b = 0; b < used.size(); ++b) {
    for (int k = 0; k < problem.ParameterBlockSize(used[b]); ++k)
      at_of_used_parameter.push_back(used_at[b] < 0 ? -1 : used_at[b] + k);
  }
  for (Eigen::Index r = 0; r < used_size; ++r) {
    for (Eigen::Index q = 0; q < used_size; ++q) {
      const Eigen::Index row = at_of_used_parameter[static_cast<std::size_t>(r)];
      const Eigen::Index column = at_of_used_parameter[static_cast<std::size_t>(q)];
      if (row >= 0 && column >= 0) result.matrix(row, column) = joint(r, q);
    }
  }
  if (creeps) {
    creep_covariance = joint.bottomRightCorner<3, 3>();
    result.creep = creep_covariance;
    result.creep_cross = Eigen::MatrixXd::Zero(size, 3);
    for (Eigen::Index r = 0; r < used_size - 3; ++r) {
      const Eigen::Index row = at_of_used_parameter[static_cast<std::size_t>(r)];
      if (row >= 0) result.creep_cross.row(row) = joint.block(r, used_size - 3, 1, 3);
    }
  }
  return result;
}

}  // namespace

std::string fingerInWords(hand::Finger finger) {
  return std::string(hand::fingerName(finger)) + (finger == hand::Finger::kThumb ? "" : " finger");
}

std::string describeTouch(const Touch& touch) {
  const std::string finger = hand::fingerName(touch.finger);
  if (touch.target.kind == TouchTarget::Kind::kPlane) return "the table, " + finger;
  if (touch.target.dot >= 0) return "dot " + std::to_string(touch.target.dot) + ", " + finger;
  return "a point, " + finger;
}

std::string hashTouches(const std::vector<Touch>& touches) {
  Fnv1a64 hash;
  for (const Touch& touch : touches) {
    const int header[3] = {static_cast<int>(touch.finger), static_cast<int>(touch.target.kind),
                           touch.target.dot};
    hash.add(header, sizeof header);
    hash.add(touch.target.p_world.data(), 3 * sizeof(double));
    hash.add(touch.target.n_world.data(), 3 * sizeof(double));
    for (const TouchSample& sample : touch.samples) {
      const std::int64_t ns = sample.time.nanoseconds();
      hash.add(&ns, sizeof ns);
      hash.add(sample.raw.data(), sizeof(double) * static_cast<std::size_t>(sample.raw.size()));
      hash.add(sample.T_world_band.matrix().data(), 16 * sizeof(double));
    }
  }
  return hash.hex();
}

double distanceFromTarget(const TouchTarget& target, const Vector3& p_world) {
  const Vector3 d = p_world - target.p_world;
  return target.kind == TouchTarget::Kind::kPlane ? std::abs(d.dot(target.n_world)) : d.norm();
}

Vector3 fingertipInWorld(const hand::HandModel& model, const glove::GloveCalibration& glove,
                         const Transform3& T_band_wrist, hand::Finger finger, const TouchSample& sample) {
  Estimate origin = startEstimate(model, glove);
  const SampleModel m = sampleModel(model, glove, T_band_wrist, finger, sample, 0.0, origin);
  return predictFingertip<double>(m, origin.glove_sensors, m.blocks.data());
}

Matrix3 fingertipCovariance(const HandCalibration& calibration, const hand::HandModel& scaled_model,
                            hand::Finger finger, const TouchSample& sample, double before_last_touch_s) {
  const HandCalibration::ParameterCovariance& parameters = calibration.parameter_covariance;
  if (parameters.matrix.size() == 0) return Matrix3::Zero();
  // The Jacobian of the fingertip by the parameters at the calibration itself: the solver's
  // model taken around its result (which moves the glove's, the band's and the bones' origin,
  // not how the fingertip depends on their changes, but for the bones' scale).
  Estimate origin = startEstimate(scaled_model, calibration.glove);
  const SampleModel m = sampleModel(scaled_model, calibration.glove, calibration.T_band_wrist, finger, sample,
                                    before_last_touch_s, origin);
  ceres::DynamicAutoDiffCostFunction<TouchCost, kStride> cost(
      new TouchCost{&m, &origin.glove_sensors, TouchTarget{}, 1.0});
  for (int size : m.block_sizes) cost.AddParameterBlock(size);
  cost.SetNumResiduals(3);
  std::vector<Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>> by_block;
  std::vector<double*> jacobians;
  for (int size : m.block_sizes) {
    by_block.emplace_back(3, size);
    jacobians.push_back(by_block.back().data());
  }
  Vector3 tip;
  if (!cost.Evaluate(m.blocks.data(), tip.data(), jacobians.data())) return Matrix3::Zero();

  // Each block's columns in the parameters' order.
  Eigen::Matrix<double, 3, Eigen::Dynamic> J =
      Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, parameters.matrix.cols());
  const auto bone_column = [&](int frame) -> Eigen::Index {
    const auto it = std::find(parameters.bone_frames.begin(), parameters.bone_frames.end(), frame);
    return it == parameters.bone_frames.end() ? -1 : 6 + (it - parameters.bone_frames.begin());
  };
  Eigen::Index glove_start = 6 + static_cast<Eigen::Index>(parameters.bone_frames.size());
  std::vector<Eigen::Index> glove_column(origin.glove.size(), -1);
  for (int j : parameters.glove_joints) {
    glove_column[static_cast<std::size_t>(j)] = glove_start;
    glove_start += static_cast<Eigen::Index>(origin.glove[static_cast<std::size_t>(j)].size());
  }
  Eigen::Matrix<double, 3, 3> J_creep = Eigen::Matrix<double, 3, 3>::Zero();
  for (std::size_t b = 0; b < m.blocks.size(); ++b) {
    const double* block = m.blocks[b];
    if (block == origin.band.data()) {
      J.leftCols<6>() += by_block[b];
    } else if (block == origin.creep.data()) {
      J_creep = by_block[b];  // zero for a contact at the last touch
    } else if (m.glove_joint_of_block[b] >= 0) {
      const Eigen::Index at = glove_column[static_cast<std::size_t>(m.glove_joint_of_block[b])];
      if (at >= 0) J.middleCols(at, m.block_sizes[b]) += by_block[b];
    } else {
      // A bone: the solver scales the model's own length, here already scaled by the result.
      const auto frame = static_cast<int>(block - origin.bone.data());
      const Eigen::Index at = bone_column(frame);
      if (at >= 0) J.col(at) += by_block[b].col(0) / calibration.bone_scales[static_cast<std::size_t>(frame)];
    }
  }
  Matrix3 covariance = J * parameters.matrix * J.transpose();
  if (before_last_touch_s != 0.0 && parameters.creep_cross.rows() == parameters.matrix.rows()) {
    // Before the last touch the band sat where it crept from: the creep's own share, and its
    // share with the band's and the others' (the band at the last touch and its creep trade).
    const Matrix3 cross = J * parameters.creep_cross * J_creep.transpose();
    covariance += cross + cross.transpose() + J_creep * parameters.creep * J_creep.transpose();
  }
  return covariance;
}

hand::HandModel HandCalibration::scaledModel(const hand::HandModel& model) const {
  return hand::withBoneScales(model, bone_scales);
}

std::string describeCalibration(const HandCalibration& calibration) {
  std::string text = "calibrated by touch: " + std::to_string(calibration.touches) + " touches, residual " +
                     fixedText(calibration.residual_mm, 2) + " mm (before " +
                     fixedText(calibration.residual_before_mm, 2) + " mm), held out " +
                     fixedText(calibration.heldout_residual_mm, 2) + " mm";
  std::string left_out;
  for (const TouchResidual& r : calibration.residuals)
    if (r.left_out)
      left_out += (left_out.empty() ? "" : ", ") + r.touch + " (" + fixedText(r.after_mm, 1) + " mm)";
  if (!left_out.empty()) text += "; left out, far from its target: " + left_out;
  return text;
}

std::vector<std::string> HandCalibration::leftOut() const {
  std::vector<std::string> described;
  for (const TouchResidual& r : residuals)
    if (r.left_out) described.push_back(r.touch);
  return described;
}

HandCalibration calibrateByTouch(const hand::HandModel& model, const glove::GloveCalibration& glove_start,
                                 const Transform3& T_band_wrist_start, const std::vector<Touch>& touches,
                                 const TouchCalibrationOptions& options) {
  checkTouches(model, glove_start, touches, options);
  const std::size_t n = touches.size();

  // The band is estimated where it sat at the last touch, where the session starts.
  Timestamp end = touches.front().samples.front().time;
  for (const Touch& touch : touches)
    for (const TouchSample& sample : touch.samples) end = std::max(end, sample.time);
  std::vector<bool> kept(n, true);
  auto problem = std::make_unique<ceres::Problem>();
  Solve all;
  solve(model, glove_start, T_band_wrist_start, touches, end, kept, options, all, *problem);
  // A touch far off is not a touch of that finger on that target (Huber only bounds its pull):
  // left out, and solved again without it, until every touch kept is near its target.
  const auto allowed_left_out =
      static_cast<std::size_t>(std::floor(options.max_left_out_fraction * static_cast<double>(n)));
  for (;;) {
    const hand::HandModel scaled = hand::withBoneScales(model, bonesOf(all.estimate));
    const glove::GloveCalibration glove = gloveOf(glove_start, all.estimate);
    const Transform3 T_band_wrist = bandOf(T_band_wrist_start, all.estimate);
    bool more = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (kept[i] && mToMm(touchResidual_m(scaled, glove, T_band_wrist, creepOf(all.estimate), end,
                                           touches[i])) > options.gross_outlier_mm) {
        kept[i] = false;
        more = true;
      }
    }
    if (!more) break;
    const auto left_out = static_cast<std::size_t>(std::count(kept.begin(), kept.end(), false));
    if (left_out > allowed_left_out) {
      std::string which;
      for (std::size_t i = 0; i < n; ++i)
        if (!kept[i]) which += (which.empty() ? "" : "; ") + describeTouch(touches[i]);
      throwInvalidArgument(kWhere, "the calibration is refused: " + std::to_string(left_out) + " of " +
                                       std::to_string(n) + " touches land more than " +
                                       fixedText(options.gross_outlier_mm, 1) + " mm from their targets (" +
                                       which +
                                       "), more than the touches can outvote (the band moved, or fingers "
                                       "were named wrongly); repeat the touches");
    }
    problem = std::make_unique<ceres::Problem>();
    all = Solve{};
    solve(model, glove_start, T_band_wrist_start, touches, end, kept, options, all, *problem);
  }
  HandCalibration result{gloveOf(glove_start, all.estimate),
                         bandOf(T_band_wrist_start, all.estimate),
                         bonesOf(all.estimate),
                         std::vector<TouchResidual>(n),
                         0.0,
                         0.0,
                         std::numeric_limits<double>::quiet_NaN(),
                         {},
                         {},
                         {},
                         static_cast<int>(n),
                         all.iterations,
                         {},
                         {},
                         creepOf(all.estimate) * (60.0 / kMetresPerMillimetre),
                         options.band_slip_mm_per_min};
  result.provenance.date_utc = utcNow();
  result.provenance.touches_hash = hashTouches(touches);
  const hand::HandModel scaled = result.scaledModel(model);
  std::vector<double> before, after;
  for (std::size_t i = 0; i < n; ++i) {
    result.residuals[i].touch = describeTouch(touches[i]);
    result.residuals[i].finger = touches[i].finger;
    result.residuals[i].before_mm =
        mToMm(touchResidual_m(model, glove_start, T_band_wrist_start, Vector3::Zero(), end, touches[i]));
    result.residuals[i].after_mm = mToMm(
        touchResidual_m(scaled, result.glove, result.T_band_wrist, creepOf(all.estimate), end, touches[i]));
    result.residuals[i].left_out = !kept[i];
    if (!kept[i]) continue;
    before.push_back(result.residuals[i].before_mm);
    after.push_back(result.residuals[i].after_mm);
  }
  result.residual_before_mm = rms(before);
  result.residual_mm = rms(after);

  // Held out: each fold's touches against the calibration from the others (of those kept).
  const auto folds = static_cast<std::size_t>(std::max(options.folds, 0));
  if (folds >= 2 && static_cast<std::size_t>(std::count(kept.begin(), kept.end(), true)) >= folds) {
    // Each finger's touches are dealt out over the folds in turn, so that every fold leaves
    // out some touches of every finger and none of a finger wholly.
    std::vector<std::size_t> fold_of(n);
    std::array<std::size_t, hand::kFingerCount> dealt{};
    for (std::size_t i = 0; i < n; ++i)
      if (kept[i]) fold_of[i] = dealt[static_cast<int>(touches[i].finger)]++ % folds;
    std::vector<double> heldout;
    for (std::size_t fold = 0; fold < folds; ++fold) {
      std::vector<bool> use(n);
      for (std::size_t i = 0; i < n; ++i) use[i] = kept[i] && fold_of[i] != fold;
      ceres::Problem fold_problem;
      Solve fit;
      solve(model, glove_start, T_band_wrist_start, touches, end, use, options, fit, fold_problem);
      const glove::GloveCalibration fold_glove = gloveOf(glove_start, fit.estimate);
      const Transform3 fold_band = bandOf(T_band_wrist_start, fit.estimate);
      const hand::HandModel fold_model = hand::withBoneScales(model, bonesOf(fit.estimate));
      for (std::size_t i = 0; i < n; ++i) {
        if (use[i] || !kept[i]) continue;
        result.residuals[i].heldout_mm =
            mToMm(touchResidual_m(fold_model, fold_glove, fold_band, creepOf(fit.estimate), end, touches[i]));
        heldout.push_back(result.residuals[i].heldout_mm);
      }
    }
    result.heldout_residual_mm = rms(heldout);
  }

  // Which fingers the touches calibrate, and what they left poorly observed.
  for (hand::Finger finger : hand::kAllFingers) {
    double low = 1e9, high = -1e9;
    int count = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const Touch& touch = touches[i];
      if (touch.finger != finger || !kept[i]) continue;
      const double c = curl(model, glove_start, finger, touch.samples[touch.samples.size() / 2]);
      low = std::min(low, c);
      high = std::max(high, c);
      ++count;
    }
    const std::string name = fingerInWords(finger);
    if (count == 0) {
      result.unobserved.push_back("the " + name +
                                  " was not touched: its bones and glove keep the held-pose "
                                  "calibration; touch a few dots with it");
      continue;
    }
    result.calibrated_fingers.push_back(finger);
    if (radToDeg(high - low) < options.min_flexion_span_deg) {
      const bool flat = radToDeg(0.5 * (low + high)) < 60.0;
      result.unobserved.push_back("the " + name + " was only touched " + (flat ? "flat" : "curled") +
                                  ": touch a dot with it " + (flat ? "curled" : "flat"));
    }
  }

  // The parameters' covariance, from the full solve: the band's and the bones' uncertainties
  // named for the person, and all of it for carrying to contacts.
  Matrix3 creep_covariance = Matrix3::Zero();
  result.parameter_covariance =
      parameterCovariance(model, glove_start, options, all, *problem, creep_covariance);
  const Eigen::MatrixXd& covariance = result.parameter_covariance.matrix;
  if (covariance.size() > 0) {
    const char* axes = "xyz";
    for (int k = 0; k < 3; ++k)
      result.uncertainties.push_back(
          {std::string("band ") + axes[k], mToMm(std::sqrt(covariance(3 + k, 3 + k))), "mm"});
    for (int k = 0; k < 3; ++k)
      result.uncertainties.push_back(
          {std::string("band rotation ") + axes[k], radToDeg(std::sqrt(covariance(k, k))), "deg"});
    if (options.band_slip_mm_per_min > 0.0) {
      for (int k = 0; k < 3; ++k)
        result.uncertainties.push_back({std::string("band creep ") + axes[k],
                                        60.0 * mToMm(std::sqrt(creep_covariance(k, k))), "mm/min"});
    }
    const std::vector<int>& frames = result.parameter_covariance.bone_frames;
    for (std::size_t i = 0; i < frames.size(); ++i) {
      if (!all.used_blocks.count(&all.estimate.bone[static_cast<std::size_t>(frames[i])])) continue;
      const auto at = static_cast<Eigen::Index>(6 + i);
      result.uncertainties.push_back({model.frames()[static_cast<std::size_t>(frames[i])].name + " bone",
                                      100.0 * std::sqrt(covariance(at, at)), "%"});
    }
  }

  if (std::isfinite(result.heldout_residual_mm) &&
      result.heldout_residual_mm > options.max_heldout_residual_mm) {
    throwInvalidArgument(kWhere, "the calibration is refused: its held-out residual is " +
                                     fixedText(result.heldout_residual_mm, 2) + " mm, above " +
                                     fixedText(options.max_heldout_residual_mm, 2) +
                                     " mm (the touches disagree with each other: a finger slipped, the band "
                                     "moved, or a touch named the wrong finger); repeat the touches");
  }
  return result;
}

}  // namespace hx::calibration
