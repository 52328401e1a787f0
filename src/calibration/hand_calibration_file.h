// SPDX-License-Identifier: MIT
/// @file The hand calibration file: one person's calibration by touch, as YAML a person can
/// read. It holds the glove calibration (as the glove calibration file writes it), the band's
/// offset from the wrist, the bone scales, the residuals and where it came from.
/// `hx explore --live --calibration`, `hx replay --calibration` and the window's live dialog
/// load it; a session records its text (docs/calibration-by-touch.md shows one).
#pragma once

#include <filesystem>
#include <string>

#include "calibration/touch_calibration.h"

namespace hx::calibration {

/// The file's text; `model` is the hand model the calibration is for (it names the bones).
std::string handCalibrationYaml(const HandCalibration& calibration, const hand::HandModel& model);
/// Writes it atomically. @throws hx::FileError naming the file.
void writeHandCalibration(const HandCalibration& calibration, const hand::HandModel& model,
                          const std::filesystem::path& file);

/// Reads a hand calibration for a glove of `profile` on the hand `model` (the hand the bone
/// scales apply to). @throws hx::FileError naming the file, the line and what was expected:
/// another format, another glove profile, a frame the model has not, a scale outside 0.5 to
/// 1.5, a non-finite number, an unknown key.
HandCalibration readHandCalibration(const std::filesystem::path& file, const glove::GloveProfile& profile,
                                    const hand::HandModel& model);
/// The same from the file's text; `name` stands for the file in errors.
HandCalibration parseHandCalibration(const std::string& text, const std::filesystem::path& name,
                                     const glove::GloveProfile& profile, const hand::HandModel& model);

/// Whether a calibration file is a hand calibration (its format line), not a glove calibration.
bool isHandCalibration(const std::filesystem::path& file);

}  // namespace hx::calibration
