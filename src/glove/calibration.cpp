// SPDX-License-Identifier: MIT
#include "glove/calibration.h"

#include <Eigen/Cholesky>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <ctime>
#include <limits>
#include <sstream>

#include "core/atomic_file.h"
#include "core/clock.h"
#include "core/error.h"
#include "core/fnv_hash.h"
#include "core/number_text.h"
#include "core/units.h"
#include "io/yaml_file.h"

namespace hx::glove {

namespace {

constexpr const char* kCalibrationFormat = "haptic-explorer-glove-calibration 1";
constexpr const char* kCalibrateWhere = "hx::glove::calibrateGlove()";

struct PoseData {
  std::string name;
  hand::JointVector theta;  // the model's angles for the pose
  Eigen::MatrixXd raw;      // samples x sensors
  Eigen::VectorXd mean;     // per sensor
};

std::string formatNumber(double value, int precision = 1) { return fixedText(value, precision); }

std::vector<PoseData> collectPoses(const GloveProfile& profile, const hand::HandModel& model,
                                   const std::vector<PoseRecording>& recordings) {
  std::vector<PoseData> poses;
  for (const PoseRecording& recording : recordings) {
    if (!model.configurations().count(recording.pose)) {
      std::string known;
      for (const auto& [name, theta] : model.configurations()) known += (known.empty() ? "" : ", ") + name;
      throwInvalidArgument(kCalibrateWhere,
                           "the hand model has no pose '" + recording.pose + "' (it has " + known + ")");
    }
    if (recording.raw.empty())
      throwInvalidArgument(kCalibrateWhere, "the recording of '" + recording.pose + "' has no samples");
    PoseData pose{recording.pose,
                  model.configuration(recording.pose),
                  Eigen::MatrixXd(static_cast<Eigen::Index>(recording.raw.size()), profile.sensorCount()),
                  {}};
    for (std::size_t i = 0; i < recording.raw.size(); ++i) {
      if (recording.raw[i].size() != profile.sensorCount()) {
        throwInvalidArgument(kCalibrateWhere,
                             "pose '" + recording.pose + "', sample " + std::to_string(i) + ": " +
                                 expectedGot(std::to_string(profile.sensorCount()) + " sensor values",
                                             std::to_string(recording.raw[i].size())));
      }
      if (!recording.raw[i].allFinite()) {
        throwInvalidArgument(kCalibrateWhere,
                             "pose '" + recording.pose + "', sample " + std::to_string(i) +
                                 ": expected finite sensor values; drop flagged samples before calibrating");
      }
      pose.raw.row(static_cast<Eigen::Index>(i)) = recording.raw[i].transpose();
    }
    pose.mean = pose.raw.colwise().mean().transpose();
    poses.push_back(std::move(pose));
  }
  return poses;
}

int findPose(const std::vector<PoseData>& poses, const std::string& name) {
  for (std::size_t p = 0; p < poses.size(); ++p) {
    if (poses[p].name == name) return static_cast<int>(p);
  }
  return -1;
}

struct TwoPointFit {
  int pose_a = -1, pose_b = -1;
  double gain = 0.0, offset = 0.0;  // radians per raw unit, radians
};

// The paper's rule: two poses with known angles give a gain and an offset.
TwoPointFit fitTwoPoint(const GloveProfile& profile, const hand::HandModel& model,
                        const std::vector<PoseData>& poses, int joint, int sensor,
                        const CalibrationOptions& options) {
  const double min_difference = degToRad(options.min_pose_difference_deg);
  const int flat = findPose(poses, "flat");
  const int fist = findPose(poses, "fist");
  TwoPointFit fit;
  if (flat >= 0 && fist >= 0 &&
      std::abs(poses[fist].theta[joint] - poses[flat].theta[joint]) >= min_difference) {
    fit.pose_a = flat;
    fit.pose_b = fist;
  } else {
    // The recorded pose that moves this joint most, against the flat hand (or any pose).
    double best = 0.0;
    for (std::size_t a = 0; a < poses.size(); ++a) {
      if (flat >= 0 && static_cast<int>(a) != flat) continue;
      for (std::size_t b = 0; b < poses.size(); ++b) {
        const double difference = std::abs(poses[b].theta[joint] - poses[a].theta[joint]);
        if (difference > best + 1e-12) {
          best = difference;
          fit.pose_a = static_cast<int>(a);
          fit.pose_b = static_cast<int>(b);
        }
      }
    }
    if (best < min_difference) {
      // Name the model pose that would calibrate it.
      std::string suggestion;
      double largest = 0.0;
      const hand::JointVector& flat_theta = model.configuration("flat");
      for (const auto& [name, theta] : model.configurations()) {
        if (std::abs(theta[joint] - flat_theta[joint]) > largest) {
          largest = std::abs(theta[joint] - flat_theta[joint]);
          suggestion = name;
        }
      }
      throwInvalidArgument(
          kCalibrateWhere,
          "the joint '" + model.joints()[joint].name +
              "' cannot be calibrated: no two recorded poses differ in it by " +
              formatNumber(options.min_pose_difference_deg) + " deg" +
              (suggestion.empty() ? std::string() : "; record the pose '" + suggestion + "' too"));
    }
  }
  const double x_a = poses[fit.pose_a].mean[sensor];
  const double x_b = poses[fit.pose_b].mean[sensor];
  if (std::abs(x_b - x_a) < options.min_sensor_span_raw) {
    throwInvalidArgument(kCalibrateWhere,
                         "the sensor '" + profile.sensors()[sensor].name + "' reads the same in '" +
                             poses[fit.pose_a].name + "' and '" + poses[fit.pose_b].name + "' (mean " +
                             formatNumber(x_a) + " and " + formatNumber(x_b) +
                             " raw), so it cannot calibrate '" + model.joints()[joint].name +
                             "'; check that the sensor is connected and the poses were held");
  }
  fit.gain = (poses[fit.pose_b].theta[joint] - poses[fit.pose_a].theta[joint]) / (x_b - x_a);
  fit.offset = poses[fit.pose_a].theta[joint] - fit.gain * x_a;
  return fit;
}

// The sensors of the flexion joints that the glove couples into this joint's sensor.
std::vector<int> couplingSensors(const GloveProfile& profile, const hand::HandModel& model, int joint) {
  std::vector<int> sensors;
  const int own = profile.jointSources()[joint].sensor;
  for (int flexion : coupledFlexionJoints(model, joint)) {
    if (profile.jointSources()[flexion].kind != JointSource::Kind::kSensor) continue;
    const int s = profile.jointSources()[flexion].sensor;
    if (s != own && std::find(sensors.begin(), sensors.end(), s) == sensors.end()) sensors.push_back(s);
  }
  return sensors;
}

struct RidgeProblem {
  std::vector<int> sensors;  // own sensor first
  Eigen::VectorXd scale;     // raw -> conditioned feature
  Eigen::VectorXd w_paper;   // in conditioned features, offset last
};

Eigen::VectorXd features(const RidgeProblem& problem, const Eigen::VectorXd& raw) {
  Eigen::VectorXd phi(problem.sensors.size() + 1);
  for (std::size_t k = 0; k < problem.sensors.size(); ++k)
    phi[k] = raw[problem.sensors[k]] * problem.scale[k];
  phi[problem.sensors.size()] = 1.0;
  return phi;
}

// Solves the regularised least squares on every pose except `left_out` (-1: all poses).
Eigen::VectorXd solveRidge(const RidgeProblem& problem, const std::vector<PoseData>& poses, int joint,
                           double weight, int left_out) {
  const Eigen::Index n = static_cast<Eigen::Index>(problem.sensors.size()) + 1;
  Eigen::MatrixXd normal = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
  double count = 0.0;
  for (std::size_t p = 0; p < poses.size(); ++p) {
    if (static_cast<int>(p) == left_out) continue;
    for (Eigen::Index i = 0; i < poses[p].raw.rows(); ++i) {
      const Eigen::VectorXd phi = features(problem, poses[p].raw.row(i).transpose());
      normal += phi * phi.transpose();
      rhs += phi * poses[p].theta[joint];
      count += 1.0;
    }
  }
  // A tiny floor keeps the system solvable when left-out poses make it singular.
  const double lambda = std::max(weight, 1e-9) * count;
  normal.diagonal().array() += lambda;
  rhs += lambda * problem.w_paper;
  return normal.ldlt().solve(rhs);
}

double poseError(const RidgeProblem& problem, const PoseData& pose, int joint, const Eigen::VectorXd& w,
                 int& samples) {
  double sum = 0.0;
  for (Eigen::Index i = 0; i < pose.raw.rows(); ++i) {
    const double error = features(problem, pose.raw.row(i).transpose()).dot(w) - pose.theta[joint];
    sum += error * error;
  }
  samples += static_cast<int>(pose.raw.rows());
  return sum;
}

}  // namespace

GloveCalibration::GloveCalibration(const GloveProfile& profile, Method method,
                                   Eigen::MatrixXd gain_rad_per_raw, Eigen::VectorXd offset_rad)
    : profile_(&profile),
      method_(method),
      gain_(std::move(gain_rad_per_raw)),
      offset_(std::move(offset_rad)) {
  const auto dof = static_cast<Eigen::Index>(profile.jointSources().size());
  if (gain_.rows() != dof || gain_.cols() != profile.sensorCount() || offset_.size() != dof) {
    throwInvalidArgument(
        "hx::glove::GloveCalibration()",
        expectedGot(std::to_string(dof) + " x " + std::to_string(profile.sensorCount()) + " gains",
                    std::to_string(gain_.rows()) + " x " + std::to_string(gain_.cols())));
  }
}

hand::JointVector GloveCalibration::jointAngles(const Eigen::VectorXd& raw) const {
  if (raw.size() != profile_->sensorCount()) {
    throwInvalidArgument(
        "hx::glove::GloveCalibration::jointAngles()",
        expectedGot(std::to_string(profile_->sensorCount()) + " sensor values", std::to_string(raw.size())));
  }
  const std::vector<JointSource>& sources = profile_->jointSources();
  const auto dof = static_cast<Eigen::Index>(sources.size());
  hand::JointVector theta = hand::JointVector::Constant(dof, std::nan(""));
  std::vector<bool> done(sources.size(), false);
  for (Eigen::Index j = 0; j < dof; ++j) {
    if (sources[j].kind == JointSource::Kind::kSensor) {
      // Sum only the sensors this joint uses, so a NaN elsewhere does not leak in.
      double angle = offset_[j];
      for (Eigen::Index s = 0; s < gain_.cols(); ++s) {
        if (gain_(j, s) != 0.0) angle += gain_(j, s) * raw[s];
      }
      theta[j] = angle;
      done[j] = true;
    } else if (sources[j].kind == JointSource::Kind::kFixed) {
      theta[j] = sources[j].fixed_rad;
      done[j] = true;
    }
  }
  // Followers in dependency order; the profile has no cycles.
  for (std::size_t pass = 0; pass < sources.size(); ++pass) {
    bool changed = false;
    for (Eigen::Index j = 0; j < dof; ++j) {
      if (done[j] || !done[sources[j].followed_joint]) continue;
      theta[j] = sources[j].ratio * theta[sources[j].followed_joint];
      done[j] = true;
      changed = true;
    }
    if (!changed) break;
  }
  return theta;
}

GloveCalibration calibrateGlove(const GloveProfile& profile, const hand::HandModel& model,
                                const std::vector<PoseRecording>& recordings,
                                const CalibrationOptions& options) {
  if (static_cast<int>(profile.jointSources().size()) != model.dof()) {
    throwInvalidArgument(kCalibrateWhere,
                         "the profile '" + profile.name() + "' does not belong to this hand model");
  }
  const std::vector<PoseData> poses = collectPoses(profile, model, recordings);
  Eigen::MatrixXd gain = Eigen::MatrixXd::Zero(model.dof(), profile.sensorCount());
  Eigen::VectorXd offset = Eigen::VectorXd::Zero(model.dof());
  std::vector<JointResidual> residuals;

  for (int j = 0; j < model.dof(); ++j) {
    const JointSource& source = profile.jointSources()[j];
    if (source.kind != JointSource::Kind::kSensor) continue;
    const TwoPointFit paper = fitTwoPoint(profile, model, poses, j, source.sensor, options);
    JointResidual residual{model.joints()[j].name, std::nan(""), 0};

    if (options.method == Method::kPaper) {
      gain(j, source.sensor) = paper.gain;
      offset[j] = paper.offset;
      double sum = 0.0;
      int samples = 0;
      for (std::size_t p = 0; p < poses.size(); ++p) {
        if (static_cast<int>(p) == paper.pose_a || static_cast<int>(p) == paper.pose_b) continue;
        for (Eigen::Index i = 0; i < poses[p].raw.rows(); ++i) {
          const double error = paper.gain * poses[p].raw(i, source.sensor) + paper.offset - poses[p].theta[j];
          sum += error * error;
          ++samples;
        }
        ++residual.heldout_poses;
      }
      if (samples > 0) residual.heldout_rms_deg = radToDeg(std::sqrt(sum / samples));
      residuals.push_back(residual);
      continue;
    }

    RidgeProblem problem;
    problem.sensors.push_back(source.sensor);
    for (int s : couplingSensors(profile, model, j)) problem.sensors.push_back(s);
    problem.scale.resize(static_cast<Eigen::Index>(problem.sensors.size()));
    problem.w_paper = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(problem.sensors.size()) + 1);
    for (std::size_t k = 0; k < problem.sensors.size(); ++k) {
      const SensorSpec& spec = profile.sensors()[problem.sensors[k]];
      problem.scale[static_cast<Eigen::Index>(k)] = 1.0 / (spec.raw_max - spec.raw_min);
    }
    problem.w_paper[0] = paper.gain / problem.scale[0];
    problem.w_paper[problem.w_paper.size() - 1] = paper.offset;

    // Leave-one-pose-out error of each candidate; the paper's own solution is the last one.
    double best_error = std::numeric_limits<double>::infinity();
    double best_weight = -1.0;  // -1: the paper's solution
    int best_samples = 0;
    std::vector<double> candidates = options.ridge_weights;
    candidates.push_back(-1.0);
    for (double weight : candidates) {
      double sum = 0.0;
      int samples = 0;
      for (std::size_t p = 0; p < poses.size(); ++p) {
        const Eigen::VectorXd w =
            weight < 0 ? problem.w_paper : solveRidge(problem, poses, j, weight, static_cast<int>(p));
        sum += poseError(problem, poses[p], j, w, samples);
      }
      if (std::isfinite(sum) && sum <= best_error) {
        best_error = sum;
        best_weight = weight;
        best_samples = samples;
      }
    }
    const Eigen::VectorXd w =
        best_weight < 0 ? problem.w_paper : solveRidge(problem, poses, j, best_weight, -1);
    for (std::size_t k = 0; k < problem.sensors.size(); ++k) {
      gain(j, problem.sensors[k]) =
          w[static_cast<Eigen::Index>(k)] * problem.scale[static_cast<Eigen::Index>(k)];
    }
    offset[j] = w[w.size() - 1];
    residual.heldout_poses = static_cast<int>(poses.size());
    if (best_samples > 0) residual.heldout_rms_deg = radToDeg(std::sqrt(best_error / best_samples));
    residuals.push_back(residual);
  }

  GloveCalibration calibration(profile, options.method, gain, offset);
  calibration.date_utc = utcNow();
  calibration.raw_data_hash = hashRecordings(recordings);
  for (const PoseData& pose : poses) calibration.poses.push_back(pose.name);
  calibration.residuals = std::move(residuals);
  return calibration;
}

std::string hashRecordings(const std::vector<PoseRecording>& recordings) {
  Fnv1a64 hash;
  for (const PoseRecording& recording : recordings) {
    hash.add(recording.pose.data(), recording.pose.size());
    for (const Eigen::VectorXd& sample : recording.raw)
      hash.add(sample.data(), sizeof(double) * sample.size());
  }
  return hash.hex();
}

void emitCalibration(YAML::Emitter& out, const GloveCalibration& calibration) {
  const GloveProfile& profile = calibration.profile();
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << kCalibrationFormat;
  out << YAML::Key << "profile" << YAML::Value << profile.name();
  out << YAML::Key << "method" << YAML::Value << methodName(calibration.method());
  out << YAML::Key << "date_utc" << YAML::Value << calibration.date_utc;
  out << YAML::Key << "raw_data_fnv1a64" << YAML::Value << calibration.raw_data_hash;
  out << YAML::Key << "poses" << YAML::Value << YAML::Flow << calibration.poses;
  out << YAML::Key << "joints" << YAML::Value << YAML::BeginMap;
  out.SetDoublePrecision(12);
  for (int j = 0; j < static_cast<int>(profile.jointSources().size()); ++j) {
    if (profile.jointSources()[j].kind != JointSource::Kind::kSensor) continue;
    out << YAML::Key << profile.jointNames()[j] << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "offset_deg" << YAML::Value << radToDeg(calibration.offset()[j]);
    out << YAML::Key << "gain_deg_per_raw" << YAML::Value << YAML::Flow << YAML::BeginMap;
    for (int s = 0; s < profile.sensorCount(); ++s) {
      if (calibration.gain()(j, s) != 0.0) {
        out << YAML::Key << profile.sensors()[s].name << YAML::Value << radToDeg(calibration.gain()(j, s));
      }
    }
    out << YAML::EndMap;
    for (const JointResidual& residual : calibration.residuals) {
      if (residual.joint == profile.jointNames()[j] && std::isfinite(residual.heldout_rms_deg)) {
        out << YAML::Key << "heldout_rms_deg" << YAML::Value
            << std::round(residual.heldout_rms_deg * 1000) / 1000;
      }
    }
    out << YAML::EndMap;
  }
  out << YAML::EndMap << YAML::EndMap;
}

void writeCalibration(const GloveCalibration& calibration, const std::filesystem::path& file) {
  YAML::Emitter out;
  out << YAML::Comment(
      "Glove calibration: theta_deg = offset_deg + sum(gain_deg_per_raw * raw) per sensed joint");
  emitCalibration(out, calibration);
  writeFileAtomically(file, std::string(out.c_str()) + "\n");
}

GloveCalibration parseCalibration(const io::YamlNode& root, const GloveProfile& profile) {
  if (root["format"].asString() != kCalibrationFormat)
    root["format"].fail(std::string("expected '") + kCalibrationFormat + "'");
  if (root["profile"].asString() != profile.name()) {
    root["profile"].fail("this calibration is for the glove profile '" + root["profile"].asString() +
                         "', not '" + profile.name() + "'");
  }
  Method method{};
  try {
    method = methodFromName(root["method"].asString());
  } catch (const std::invalid_argument&) {
    root["method"].fail("expected 'paper' or 'best'");
  }
  const auto dof = static_cast<Eigen::Index>(profile.jointSources().size());
  Eigen::MatrixXd gain = Eigen::MatrixXd::Zero(dof, profile.sensorCount());
  Eigen::VectorXd offset = Eigen::VectorXd::Zero(dof);
  std::vector<bool> seen(static_cast<std::size_t>(dof), false);
  std::vector<JointResidual> residuals;
  const io::YamlNode joints = root["joints"];
  for (const auto& [name, entry] : joints.entries()) {
    const auto found = std::find(profile.jointNames().begin(), profile.jointNames().end(), name);
    if (found == profile.jointNames().end()) entry.fail("names no joint of the hand model");
    const auto j = static_cast<Eigen::Index>(found - profile.jointNames().begin());
    if (profile.jointSources()[j].kind != JointSource::Kind::kSensor) {
      entry.fail("the profile '" + profile.name() + "' drives this joint from no sensor");
    }
    seen[j] = true;
    offset[j] = degToRad(entry["offset_deg"].asDouble());
    for (const auto& [sensor, value] : entry["gain_deg_per_raw"].entries()) {
      const auto s = profile.findSensor(sensor);
      if (!s) value.fail("names no sensor of the profile '" + profile.name() + "'");
      gain(j, *s) = degToRad(value.asDouble());
    }
    if (const auto rms = entry.find("heldout_rms_deg")) residuals.push_back({name, rms->asDouble(), 0});
  }
  for (Eigen::Index j = 0; j < dof; ++j) {
    if (profile.jointSources()[j].kind == JointSource::Kind::kSensor && !seen[j]) {
      joints.fail("missing the joint '" + profile.jointNames()[j] + "'");
    }
  }
  GloveCalibration calibration(profile, method, gain, offset);
  calibration.date_utc = root["date_utc"].asString();
  calibration.raw_data_hash = root["raw_data_fnv1a64"].asString();
  for (const io::YamlNode& pose : root["poses"].elements()) calibration.poses.push_back(pose.asString());
  calibration.residuals = std::move(residuals);
  return calibration;
}

GloveCalibration readCalibration(const std::filesystem::path& file, const GloveProfile& profile) {
  const io::YamlNode root = io::loadYamlFile(file);
  GloveCalibration calibration = parseCalibration(root, profile);
  root.rejectUnknownKeys();
  return calibration;
}

HoldCheck checkHold(const PoseRecording& recording, const GloveProfile& profile, double max_sd_fraction) {
  HoldCheck check;
  double worst_ratio = 0.0;
  for (int sensor = 0; sensor < profile.sensorCount(); ++sensor) {
    double sum = 0.0, sum_squares = 0.0;
    long long count = 0;
    for (const Eigen::VectorXd& raw : recording.raw) {
      if (sensor >= raw.size() || !std::isfinite(raw[sensor])) continue;
      sum += raw[sensor];
      sum_squares += raw[sensor] * raw[sensor];
      ++count;
    }
    if (count < 2) continue;
    const double mean = sum / static_cast<double>(count);
    const double sd = std::sqrt(std::max(0.0, sum_squares / static_cast<double>(count) - mean * mean));
    const SensorSpec& spec = profile.sensors()[static_cast<std::size_t>(sensor)];
    const double limit = max_sd_fraction * (spec.raw_max - spec.raw_min);
    if (limit > 0.0 && sd / limit > worst_ratio) {
      worst_ratio = sd / limit;
      check.sensor = spec.name;
      check.sd_raw = sd;
      check.limit_raw = limit;
    }
  }
  check.still = worst_ratio <= 1.0;
  return check;
}

}  // namespace hx::glove
