// SPDX-License-Identifier: MIT
#include "calibration/hand_calibration_file.h"

#include <Eigen/Geometry>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>

#include "core/atomic_file.h"
#include "core/number_text.h"
#include "core/units.h"
#include "io/yaml_file.h"

namespace hx::calibration {

namespace {

constexpr const char* kHandCalibrationFormat = "haptic-explorer-hand-calibration 1";
// A bone scale outside this is no person's, and no calibration by touch gives it.
constexpr double kMinBoneScale = 0.5, kMaxBoneScale = 1.5;

// Millimetres and degrees to three decimals: finer than any calibration resolves.
double rounded(double value) { return roundTo(value, 0.001); }

void emitVector(YAML::Emitter& out, const Vector3& v) {
  out << YAML::Flow << YAML::BeginSeq << rounded(v.x()) << rounded(v.y()) << rounded(v.z()) << YAML::EndSeq;
}

void emitNumberOrNull(YAML::Emitter& out, double value) {
  if (std::isfinite(value)) {
    out << rounded(value);
  } else {
    out << YAML::Null;
  }
}

hand::Finger fingerOf(const io::YamlNode& node) {
  try {
    return hand::fingerFromName(node.asString());
  } catch (const std::invalid_argument&) {
    node.fail("expected thumb, index, middle, ring or little");
  }
}

double numberOrNaN(const io::YamlNode& node) {
  return node.isNull() ? std::numeric_limits<double>::quiet_NaN() : node.asDouble(0.0, 1e6);
}

}  // namespace

std::string handCalibrationYaml(const HandCalibration& calibration, const hand::HandModel& model) {
  const HandCalibration::Provenance& provenance = calibration.provenance;
  YAML::Emitter out;
  out.SetDoublePrecision(9);  // the rounded values print as written
  out << YAML::Comment(
      "Hand calibration by touch: T_world_tip = T_world_band * band_to_wrist * T_wrist_tip(bones, glove)");
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << kHandCalibrationFormat;
  out << YAML::Key << "date_utc" << YAML::Value << provenance.date_utc;
  out << YAML::Key << "source" << YAML::Value << provenance.source;
  out << YAML::Key << "touches_fnv1a64" << YAML::Value << provenance.touches_hash;
  out << YAML::Key << "hand" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "length_mm" << YAML::Value << rounded(mToMm(provenance.hand_length_m));
  out << YAML::Key << "breadth_mm" << YAML::Value << rounded(mToMm(provenance.hand_breadth_m));
  out << YAML::EndMap;
  out << YAML::Key << "touches" << YAML::Value << calibration.touches;
  out << YAML::Key << "iterations" << YAML::Value << calibration.iterations;
  out << YAML::Key << "residual_mm" << YAML::Value << rounded(calibration.residual_mm);
  out << YAML::Key << "residual_before_mm" << YAML::Value << rounded(calibration.residual_before_mm);
  out << YAML::Key << "heldout_residual_mm" << YAML::Value;
  emitNumberOrNull(out, calibration.heldout_residual_mm);
  out << YAML::Key << "calibrated_fingers" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (hand::Finger finger : calibration.calibrated_fingers) out << hand::fingerName(finger);
  out << YAML::EndSeq;
  out << YAML::Key << "unobserved" << YAML::Value << YAML::BeginSeq;
  for (const std::string& what : calibration.unobserved) out << what;
  out << YAML::EndSeq;

  out << YAML::Key << "band_to_wrist" << YAML::Comment("the wrist in the band's frame") << YAML::Value
      << YAML::BeginMap;
  out << YAML::Key << "translation_mm" << YAML::Value;
  emitVector(out, calibration.T_band_wrist.translation() / kMetresPerMillimetre);
  const Eigen::AngleAxisd turn(calibration.T_band_wrist.rotation());
  out << YAML::Key << "rotation_vector_deg" << YAML::Comment("axis times angle") << YAML::Value;
  emitVector(out, radToDeg(turn.angle()) * turn.axis());
  out << YAML::Key << "creep_mm_per_min" << YAML::Comment("under the touches; the translation is at the last")
      << YAML::Value;
  emitVector(out, calibration.band_creep_mm_per_min);
  out << YAML::Key << "slip_mm_per_min" << YAML::Value << calibration.band_slip_mm_per_min
      << YAML::Comment("how fast it may creep after, in some direction");
  out << YAML::EndMap;

  out << YAML::Key << "bone_scales"
      << YAML::Comment("frames whose offset from their parent is not the model's") << YAML::Value
      << YAML::BeginMap;
  for (std::size_t f = 0; f < calibration.bone_scales.size(); ++f) {
    // The scaled model is the same for every frame the touches left at 1.
    if (calibration.bone_scales[f] == 1.0) continue;
    out << YAML::Key << model.frames()[f].name << YAML::Value << calibration.bone_scales[f];
  }
  out << YAML::EndMap;

  out << YAML::Key << "uncertainties" << YAML::Value << YAML::BeginSeq;
  for (const Uncertainty& u : calibration.uncertainties) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "parameter" << YAML::Value << u.parameter << YAML::Key
        << "sd" << YAML::Value << rounded(u.sd) << YAML::Key << "unit" << YAML::Value << u.unit
        << YAML::EndMap;
  }
  out << YAML::EndSeq;

  out << YAML::Key << "residuals" << YAML::Value << YAML::BeginSeq;
  for (const TouchResidual& r : calibration.residuals) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "touch" << YAML::Value << r.touch;
    out << YAML::Key << "finger" << YAML::Value << hand::fingerName(r.finger);
    out << YAML::Key << "before_mm" << YAML::Value << rounded(r.before_mm);
    out << YAML::Key << "after_mm" << YAML::Value << rounded(r.after_mm);
    out << YAML::Key << "heldout_mm" << YAML::Value;
    emitNumberOrNull(out, r.heldout_mm);
    out << YAML::Key << "left_out" << YAML::Value << r.left_out;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;

  const HandCalibration::ParameterCovariance& parameters = calibration.parameter_covariance;
  if (parameters.matrix.size() > 0) {
    out << YAML::Key << "parameter_covariance"
        << YAML::Comment(
               "of the solver's parameters: the band's turn (rad) and shift (m), each bone's "
               "scale change, each glove joint's offset (rad) and gains (rad per raw unit)")
        << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "bone_frames" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (int f : parameters.bone_frames) out << model.frames()[static_cast<std::size_t>(f)].name;
    out << YAML::EndSeq;
    out << YAML::Key << "glove_joints" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (int j : parameters.glove_joints) out << model.joints()[static_cast<std::size_t>(j)].name;
    out << YAML::EndSeq;
    // Every digit: a variance of a gain is some 1e-9, which rounding to a thousandth would zero.
    out << YAML::Key << "matrix" << YAML::Value << YAML::BeginSeq;
    for (Eigen::Index r = 0; r < parameters.matrix.rows(); ++r) {
      out << YAML::Flow << YAML::BeginSeq;
      for (Eigen::Index q = 0; q < parameters.matrix.cols(); ++q)
        out << YAML::Node(exactText(parameters.matrix(r, q)));
      out << YAML::EndSeq;
    }
    out << YAML::EndSeq << YAML::EndMap;
  }

  out << YAML::Key << "glove" << YAML::Value;
  glove::emitCalibration(out, calibration.glove);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void writeHandCalibration(const HandCalibration& calibration, const hand::HandModel& model,
                          const std::filesystem::path& file) {
  writeFileAtomically(file, handCalibrationYaml(calibration, model));
}

namespace {

HandCalibration::ParameterCovariance parseParameterCovariance(const io::YamlNode& node,
                                                              const glove::GloveCalibration& glove,
                                                              const hand::HandModel& model) {
  HandCalibration::ParameterCovariance parameters;
  Eigen::Index size = 6;
  for (const io::YamlNode& name : node["bone_frames"].elements()) {
    const std::optional<int> frame = model.findFrame(name.asString());
    if (!frame) name.fail("names no frame of the hand model");
    parameters.bone_frames.push_back(*frame);
    ++size;
  }
  for (const io::YamlNode& name : node["glove_joints"].elements()) {
    const std::optional<int> joint = model.findJoint(name.asString());
    if (!joint) name.fail("names no joint of the hand model");
    parameters.glove_joints.push_back(*joint);
    // An offset, and a gain for each sensor the joint's row of the calibration uses.
    size += 1 + (glove.gain().row(*joint).array() != 0.0).count();
  }
  const io::YamlNode rows = node["matrix"];
  if (static_cast<Eigen::Index>(rows.size()) != size) {
    rows.fail("expected " + std::to_string(size) +
              " rows (6 for the band, one per bone frame, and an offset "
              "and a gain per sensor for each glove joint), got " +
              std::to_string(rows.size()));
  }
  parameters.matrix.resize(size, size);
  for (Eigen::Index r = 0; r < size; ++r) {
    const io::YamlNode row = rows.at(static_cast<std::size_t>(r));
    const std::vector<double> values = row.asDoubles(static_cast<std::size_t>(size));
    for (Eigen::Index q = 0; q < size; ++q) parameters.matrix(r, q) = values[static_cast<std::size_t>(q)];
    if (parameters.matrix(r, r) < 0.0) row.fail("expected a variance of at least 0 on the diagonal");
  }
  if (!parameters.matrix.isApprox(parameters.matrix.transpose(), 1e-9))
    rows.fail("expected a symmetric matrix (a covariance)");
  return parameters;
}

HandCalibration parseRoot(const io::YamlNode& root, const glove::GloveProfile& profile,
                          const hand::HandModel& model) {
  if (root["format"].asString() != kHandCalibrationFormat) {
    root["format"].fail(std::string("expected '") + kHandCalibrationFormat +
                        "' (a glove calibration from hx glove calibrate goes to --glove-calibration)");
  }
  const io::YamlNode band = root["band_to_wrist"];
  const Vector3 t_mm = band["translation_mm"].asVector3();
  const Vector3 turn_deg = band["rotation_vector_deg"].asVector3();
  if (t_mm.norm() > 500.0) band["translation_mm"].fail("expected a band within 500 mm of the wrist");
  if (turn_deg.norm() > 360.0) band["rotation_vector_deg"].fail("expected a turn of at most 360 degrees");
  Transform3 T_band_wrist = Transform3::Identity();
  T_band_wrist.translation() = kMetresPerMillimetre * t_mm;
  if (turn_deg.norm() > 0.0) {
    T_band_wrist.linear() =
        Eigen::AngleAxisd(degToRad(turn_deg.norm()), turn_deg.normalized()).toRotationMatrix();
  }

  // Files from before the creep was estimated have none.
  Vector3 creep_mm_per_min = Vector3::Zero();
  if (const std::optional<io::YamlNode> creep = band.find("creep_mm_per_min")) {
    creep_mm_per_min = creep->asVector3();
    if (creep_mm_per_min.norm() > 100.0) creep->fail("expected a creep of at most 100 mm per minute");
  }
  // Files from before it was kept were solved, and their sessions run, with 1 mm a minute.
  const std::optional<io::YamlNode> slip = band.find("slip_mm_per_min");
  const double slip_mm_per_min = slip ? slip->asDouble(0.0, 100.0) : 1.0;

  std::vector<double> bone_scales(model.frames().size(), 1.0);
  for (const auto& [name, value] : root["bone_scales"].entries()) {
    const std::optional<int> frame = model.findFrame(name);
    if (!frame) value.fail("names no frame of the hand model");
    bone_scales[static_cast<std::size_t>(*frame)] = value.asDouble(kMinBoneScale, kMaxBoneScale);
  }

  HandCalibration calibration{glove::parseCalibration(root["glove"], profile),
                              T_band_wrist,
                              std::move(bone_scales),
                              {},
                              root["residual_mm"].asDouble(0.0, 1e6),
                              root["residual_before_mm"].asDouble(0.0, 1e6),
                              numberOrNaN(root["heldout_residual_mm"]),
                              {},
                              {},
                              {},
                              static_cast<int>(root["touches"].asInteger(0, 1000000)),
                              static_cast<int>(root["iterations"].asInteger(0, 1000000)),
                              {},
                              {},
                              creep_mm_per_min,
                              slip_mm_per_min};
  for (const io::YamlNode& r : root["residuals"].elements()) {
    const std::optional<io::YamlNode> left_out = r.find("left_out");  // none in files from before
    calibration.residuals.push_back({r["touch"].asString(), fingerOf(r["finger"]),
                                     r["before_mm"].asDouble(0.0, 1e6), r["after_mm"].asDouble(0.0, 1e6),
                                     numberOrNaN(r["heldout_mm"]), left_out && left_out->asBool()});
  }
  for (const io::YamlNode& u : root["uncertainties"].elements())
    calibration.uncertainties.push_back(
        {u["parameter"].asString(), u["sd"].asDouble(0.0, 1e9), u["unit"].asString()});
  for (const io::YamlNode& what : root["unobserved"].elements())
    calibration.unobserved.push_back(what.asString());
  for (const io::YamlNode& finger : root["calibrated_fingers"].elements())
    calibration.calibrated_fingers.push_back(fingerOf(finger));
  if (const std::optional<io::YamlNode> parameters = root.find("parameter_covariance"))
    calibration.parameter_covariance = parseParameterCovariance(*parameters, calibration.glove, model);
  HandCalibration::Provenance& provenance = calibration.provenance;
  provenance.date_utc = root["date_utc"].asString();
  provenance.source = root["source"].asString();
  provenance.touches_hash = root["touches_fnv1a64"].asString();
  provenance.hand_length_m = mmToM(root["hand"]["length_mm"].asDouble(0.0, 1000.0));
  provenance.hand_breadth_m = mmToM(root["hand"]["breadth_mm"].asDouble(0.0, 1000.0));
  root.rejectUnknownKeys();
  return calibration;
}

}  // namespace

HandCalibration readHandCalibration(const std::filesystem::path& file, const glove::GloveProfile& profile,
                                    const hand::HandModel& model) {
  return parseRoot(io::loadYamlFile(file), profile, model);
}

HandCalibration parseHandCalibration(const std::string& text, const std::filesystem::path& name,
                                     const glove::GloveProfile& profile, const hand::HandModel& model) {
  return parseRoot(io::parseYaml(text, name), profile, model);
}

bool isHandCalibration(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("format:", 0) == 0) return line.find(kHandCalibrationFormat) != std::string::npos;
  }
  return false;
}

}  // namespace hx::calibration
