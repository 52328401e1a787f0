// SPDX-License-Identifier: MIT
#include "hand/human_hand.h"

#include <cmath>
#include <string>

#include "core/error.h"
#include "core/units.h"

namespace hx::hand {

namespace {

// Buchholz, Armstrong and Goldstein (1992): kinematic segment lengths as fractions of hand
// length. Fingers: metacarpal, proximal, middle, distal; thumb: metacarpal, proximal, distal.
struct FingerProportions {
  const char* name;
  double metacarpal, proximal, middle, distal;
  // Our estimates: metacarpal head (MCP) placement relative to the middle finger's, and the
  // carpometacarpal (CMC) base across the carpus, as fractions of length (x) and breadth (y).
  double mcp_dx_of_length, mcp_y_of_breadth, cmc_y_of_breadth;
};
constexpr FingerProportions kFingers[] = {
    {"index", 0.374, 0.265, 0.143, 0.097, -0.020, 0.24, 0.12},
    {"middle", 0.373, 0.277, 0.170, 0.108, 0.000, 0.00, 0.00},
    {"ring", 0.336, 0.259, 0.165, 0.107, -0.025, -0.21, -0.10},
    {"little", 0.295, 0.206, 0.117, 0.093, -0.070, -0.40, -0.20},
};
constexpr double kThumbMetacarpal = 0.251, kThumbProximal = 0.196, kThumbDistal = 0.158;

// Display radii (fractions of breadth) and where the tactile sensor sits on the distal pad.
constexpr double kProximalRadius = 0.105, kMiddleRadius = 0.095, kDistalRadius = 0.085, kThumbRadius = 0.12;
constexpr double kSensorAlongDistal = 0.75;  // of the distal segment, from the DIP (IP) joint
constexpr double kSensorDepth = 0.85;        // of the distal radius, towards the pad (-z)

struct JointSpec {
  const char* suffix;
  Vector3 axis;
  double lower_deg, upper_deg, fist_deg;
};

class Builder {
 public:
  int addFrame(const std::string& name, int parent, const Transform3& offset) {
    frames_.push_back({name, parent, offset, -1});
    return static_cast<int>(frames_.size()) - 1;
  }
  int addJoint(const std::string& name, int parent, const Transform3& offset, const Vector3& axis,
               double lower_deg, double upper_deg, double fist_deg) {
    joints_.push_back({name, axis, degToRad(lower_deg), degToRad(upper_deg)});
    fist_.push_back(degToRad(fist_deg));
    const int frame = addFrame(name, parent, offset);
    frames_.back().joint = static_cast<int>(joints_.size()) - 1;
    return frame;
  }
  std::vector<Frame> frames_;
  std::vector<Joint> joints_;
  std::vector<double> fist_;
};

Transform3 translation(const Vector3& p) {
  Transform3 T = Transform3::Identity();
  T.translation() = p;
  return T;
}

Transform3 pose(const Matrix3& R, const Vector3& p) {
  Transform3 T = Transform3::Identity();
  T.linear() = R;
  T.translation() = p;
  return T;
}

Matrix3 rotationZ(double angle) { return Eigen::AngleAxisd(angle, Vector3::UnitZ()).toRotationMatrix(); }

}  // namespace

Transform3 defaultT_band_wrist() {
  // Band axes in the wrist frame: x along wrist x; y (green) halfway between the back of the
  // wrist (z) and its thumb side (y), where cameras in front of a pointing hand see it.
  const Vector3 y = (Vector3::UnitY() + Vector3::UnitZ()).normalized();
  Matrix3 R_wrist_band;
  R_wrist_band << Vector3::UnitX(), y, Vector3::UnitX().cross(y);
  const Transform3 T_wrist_band = pose(R_wrist_band, Vector3(-0.045, 0.0, 0.0));
  return T_wrist_band.inverse();
}

HumanHand makeHumanHand(const HandDimensions& dimensions) {
  const double L = dimensions.length_m;
  const double B = dimensions.breadth_m;
  if (!(L >= 0.10 && L <= 0.30) || !(B / L >= 0.30 && B / L <= 0.65)) {
    throwInvalidArgument("hx::hand::makeHumanHand()",
                         "expected a hand length of 100 to 300 mm and a breadth of 0.30 to 0.65 of it, got " +
                             std::to_string(mToMm(L)) + " mm by " + std::to_string(mToMm(B)) + " mm");
  }
  Builder b;
  std::vector<SegmentShape> segments;
  const Vector3 kFlexion = Vector3::UnitY();
  const Vector3 kAbduction = Vector3::UnitZ();

  const int wrist = b.addFrame("wrist", -1, Transform3::Identity());
  const int wrist_flexion = b.addJoint("wrist_flexion", wrist, Transform3::Identity(), kFlexion, -70, 80, 0);
  const int palm =
      b.addJoint("wrist_deviation", wrist_flexion, Transform3::Identity(), kAbduction, -30, 20, 0);

  // The middle finger's metacarpal head lies where its three phalanges end at hand length.
  const FingerProportions& middle = kFingers[1];
  const double middle_mcp_x = L * (1.0 - middle.proximal - middle.middle - middle.distal);
  std::array<int, kFingerCount> tips{};
  for (const FingerProportions& finger : kFingers) {
    const std::string name = finger.name;
    const Vector3 p_palm_mcp(middle_mcp_x + finger.mcp_dx_of_length * L, finger.mcp_y_of_breadth * B, 0.0);
    const double metacarpal = finger.metacarpal * L;
    const double dy = (finger.mcp_y_of_breadth - finger.cmc_y_of_breadth) * B;
    const double spread = std::asin(dy / metacarpal);  // the metacarpal fans out from the carpus
    const Vector3 p_palm_cmc = p_palm_mcp - metacarpal * Vector3(std::cos(spread), std::sin(spread), 0.0);
    const Transform3 base = pose(rotationZ(spread), p_palm_cmc);
    int metacarpal_frame = 0;
    if (name == "ring" || name == "little") {
      // The palm's two DoFs: the 4th and 5th metacarpals flex at their CMC joints, cupping the palm.
      metacarpal_frame = b.addJoint(name + "_cmc", palm, base, kFlexion, 0, name == "ring" ? 15 : 25,
                                    name == "ring" ? 8 : 16);
    } else {
      metacarpal_frame = b.addFrame(name + "_metacarpal", palm, base);
    }
    // Undo the fan so that the flat hand's fingers point along the wrist's x axis.
    const int abduction =
        b.addJoint(name + "_mcp_abduction", metacarpal_frame,
                   pose(rotationZ(-spread), Vector3(metacarpal, 0, 0)), kAbduction, -20, 20, 0);
    const int mcp =
        b.addJoint(name + "_mcp_flexion", abduction, Transform3::Identity(), kFlexion, -20, 90, 85);
    const int pip =
        b.addJoint(name + "_pip", mcp, translation({finger.proximal * L, 0, 0}), kFlexion, 0, 110, 100);
    const int dip =
        b.addJoint(name + "_dip", pip, translation({finger.middle * L, 0, 0}), kFlexion, -5, 90, 65);
    tips[static_cast<int>(fingerFromName(name))] = b.addFrame(
        name + "_tip", dip,
        translation({kSensorAlongDistal * finger.distal * L, 0, -kSensorDepth * kDistalRadius * B}));
    segments.push_back({mcp, finger.proximal * L, kProximalRadius * B});
    segments.push_back({pip, finger.middle * L, kMiddleRadius * B});
    segments.push_back({dip, finger.distal * L, kDistalRadius * B});
  }

  // The thumb's base frame: x along the first metacarpal (distal, radial, a little palmar),
  // and its pad (-z) facing the palm and the index finger, so that flexion curls it across.
  const Vector3 x_thumb = Vector3(std::cos(degToRad(40)), std::sin(degToRad(40)), -0.15).normalized();
  const Vector3 z_hint = Vector3(0.0, 0.9, 0.45).normalized();
  const Vector3 z_thumb = (z_hint - z_hint.dot(x_thumb) * x_thumb).normalized();
  Matrix3 R_palm_thumb;
  R_palm_thumb << x_thumb, z_thumb.cross(x_thumb), z_thumb;
  const Vector3 p_palm_thumb_cmc(0.06 * L, 0.20 * B, -0.08 * B);
  const int cmc_flexion =
      b.addJoint("thumb_cmc_flexion", palm, pose(R_palm_thumb, p_palm_thumb_cmc), kFlexion, -20, 50, 25);
  const int cmc_abduction =
      b.addJoint("thumb_cmc_abduction", cmc_flexion, Transform3::Identity(), kAbduction, -20, 40, 10);
  const int cmc_rotation =
      b.addJoint("thumb_cmc_rotation", cmc_abduction, Transform3::Identity(), Vector3::UnitX(), -10, 40, 20);
  const int thumb_mcp_flexion = b.addJoint("thumb_mcp_flexion", cmc_rotation,
                                           translation({kThumbMetacarpal * L, 0, 0}), kFlexion, -10, 60, 45);
  const int thumb_mcp_abduction =
      b.addJoint("thumb_mcp_abduction", thumb_mcp_flexion, Transform3::Identity(), kAbduction, -10, 15, 0);
  const int thumb_ip = b.addJoint("thumb_ip", thumb_mcp_abduction, translation({kThumbProximal * L, 0, 0}),
                                  kFlexion, -15, 80, 50);
  tips[static_cast<int>(Finger::kThumb)] =
      b.addFrame("thumb_tip", thumb_ip,
                 translation({kSensorAlongDistal * kThumbDistal * L, 0, -kSensorDepth * kDistalRadius * B}));
  segments.push_back({cmc_rotation, kThumbMetacarpal * L, kThumbRadius * B});
  segments.push_back({thumb_mcp_abduction, kThumbProximal * L, 0.9 * kThumbRadius * B});
  segments.push_back({thumb_ip, kThumbDistal * L, 0.8 * kThumbRadius * B});

  const int dof = static_cast<int>(b.joints_.size());
  JointVector fist(dof);
  for (int j = 0; j < dof; ++j) fist[j] = b.fist_[j];
  std::map<std::string, JointVector> configurations{{"flat", JointVector::Zero(dof)}, {"fist", fist}};
  // Further calibration poses: each moves joints that the flat hand and the fist leave alike
  // (abduction, the wrist, the thumb on its own) or decouples MCP from PIP/DIP flexion.
  const auto pose = [&](std::initializer_list<std::pair<const char*, double>> angles_deg) {
    JointVector theta = JointVector::Zero(dof);
    for (const auto& [joint, angle_deg] : angles_deg) {
      for (int j = 0; j < dof; ++j) {
        if (b.joints_[j].name == joint) theta[j] = degToRad(angle_deg);
      }
    }
    return theta;
  };
  configurations["spread"] = pose({{"index_mcp_abduction", 15},
                                   {"ring_mcp_abduction", -12},
                                   {"little_mcp_abduction", -20},
                                   {"thumb_cmc_abduction", 35}});
  configurations["fingers_radial"] = pose({{"index_mcp_abduction", 15},
                                           {"middle_mcp_abduction", 15},
                                           {"ring_mcp_abduction", 15},
                                           {"little_mcp_abduction", 15}});
  // Pointing with the index, the other fingers curled: it decouples each finger's flexion from
  // its neighbours', as the abduction sensors need, and it is the pose of exploration.
  configurations["point"] = pose({{"middle_mcp_flexion", 80},
                                  {"middle_pip", 95},
                                  {"middle_dip", 55},
                                  {"ring_mcp_flexion", 80},
                                  {"ring_pip", 95},
                                  {"ring_dip", 55},
                                  {"little_mcp_flexion", 80},
                                  {"little_pip", 95},
                                  {"little_dip", 55},
                                  {"thumb_cmc_flexion", 35},
                                  {"thumb_cmc_rotation", 17.5},
                                  {"thumb_mcp_flexion", 30},
                                  {"thumb_ip", 30}});
  configurations["hook"] = pose({{"index_pip", 90},
                                 {"index_dip", 60},
                                 {"middle_pip", 90},
                                 {"middle_dip", 60},
                                 {"ring_pip", 90},
                                 {"ring_dip", 60},
                                 {"little_pip", 90},
                                 {"little_dip", 60}});
  configurations["table"] = pose({{"index_mcp_flexion", 80},
                                  {"middle_mcp_flexion", 80},
                                  {"ring_mcp_flexion", 80},
                                  {"little_mcp_flexion", 80},
                                  {"little_cmc", 10},
                                  {"ring_cmc", 5}});
  configurations["thumb_in"] = pose({{"thumb_cmc_flexion", 45},
                                     {"thumb_cmc_abduction", 20},
                                     {"thumb_cmc_rotation", 22.5},
                                     {"thumb_mcp_flexion", 40},
                                     {"thumb_ip", 60}});
  configurations["wrist_flexed"] = pose({{"wrist_flexion", 50}});
  configurations["wrist_ulnar"] = pose({{"wrist_deviation", -25}});

  PalmShape palm_shape{palm, Vector3(0.03 * L, -0.48 * B, -0.28 * B),
                       Vector3(middle_mcp_x, 0.34 * B, 0.10 * B)};
  return HumanHand{HandModel(std::move(b.frames_), std::move(b.joints_), tips, std::move(configurations)),
                   dimensions, std::move(segments), palm_shape};
}

}  // namespace hx::hand
