// SPDX-License-Identifier: MIT
/// @file A robot hand's joint encoders as a joint source, so that a robot's exploration takes
/// the same path as a glove's: the same samples, validation, sessions, recordings and replays.
///
/// The encoders' profile has one channel per independent joint of the hand model, named after
/// the joint, reading its angle in degrees within the joint's limits; a mimic joint follows
/// the joint it mimics, as the kinematics turn it; each finger has a contact channel
/// `<finger>_contact` (a switch, or a threshold on its effort). Its calibration is exact:
/// degrees to radians. A recording is then the glove CSV with joint names for columns
/// (`time_s,ff_j4,ff_j3,...,index_contact`), read by CsvGloveSource, which names any column
/// that is not a joint of the hand.
#pragma once

#include <string>

#include "glove/calibration.h"
#include "glove/glove_profile.h"
#include "hand/hand_model.h"

namespace hx::glove {

/// `resolution_deg` is the encoders' step (the simulator quantises to it). With a
/// `contact_threshold`, each finger's contact channel is `<finger>_effort`, a force or effort
/// that touches at or above the threshold, instead of the switch `<finger>_contact`.
GloveProfile encoderProfile(const hand::HandModel& model, const std::string& name,
                            double resolution_deg = 0.1,
                            std::optional<double> contact_threshold = std::nullopt);

/// Degrees to radians for every independent joint of `profile` (made by encoderProfile()).
/// `profile` must outlive the calibration.
GloveCalibration encoderCalibration(const GloveProfile& profile);

/// The encoders' readings (degrees, profile channel order) of joint angles `theta`, each
/// rounded to the profile's resolution as a real encoder counts.
Eigen::VectorXd encoderReadings(const GloveProfile& profile, const hand::HandModel& model,
                                const hand::JointVector& theta, double resolution_deg);

}  // namespace hx::glove
