// SPDX-License-Identifier: MIT
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>

#include "command_support.h"
#include "commands.h"
#include "core/error.h"
#include "glove/calibration.h"
#include "glove/csv_glove.h"
#include "glove/sample_validator.h"
#include "session/sessions.h"

namespace hx::cli {

namespace {

struct GloveOptions {
  std::string profile = "paper-23";
  std::string model;
  std::string source = "sim";
  std::string out;
  double seconds = 10.0;
  std::uint64_t seed = 1;
  std::vector<std::string> poses;  // NAME=FILE
  std::string method = "best";
  bool simulate = false;
};

int runRecord(const GloveOptions& options) {
  const hand::HumanHand hand = inventor::openSessionHand(options.model);
  const glove::GloveProfile profile =
      glove::readGloveProfile(glove::gloveProfilePath(options.profile), hand.model);
  SessionClock clock;
  auto source = openGloveSource(options.source, profile, hand.model, options.seed, options.seconds, clock);
  glove::SampleValidator validator(profile, hand.model);
  glove::CsvGloveWriter writer(options.out, profile);
  std::cerr << "recording " << source->description() << " to " << options.out << "\n";
  int last_second = -1;
  Timestamp first_time;
  bool have_first = false;
  while (!source->finished()) {
    const auto sample = source->next(std::chrono::milliseconds(100));
    if (sample && !have_first) {
      first_time = sample->time;
      have_first = true;
    }
    if (sample) {
      validator.validate(*sample);
      writer.write(*sample);
    }
    const double elapsed =
        have_first && sample ? toSeconds(sample->time - first_time) : toSeconds(clock.now().sinceStart());
    if (static_cast<int>(elapsed) != last_second) {
      last_second = static_cast<int>(elapsed);
      std::cerr << "\r  " << last_second << " / " << options.seconds << " s, " << source->counters().samples
                << " samples" << std::flush;
    }
    if (elapsed >= options.seconds) break;
  }
  writer.close();
  const glove::FaultCounts& faults = validator.counts();
  const glove::SourceCounters& counters = source->counters();
  std::cerr << "\n";
  std::cout << "wrote " << counters.samples << " samples to " << options.out << "\n"
            << "  flagged samples: " << faults.samples_with_faults << " (NaN " << faults.not_a_number
            << ", out of range " << faults.out_of_range << ", stuck " << faults.stuck << ", jumps "
            << faults.jump << ")\n"
            << "  malformed records dropped: " << counters.malformed << ", resyncs: " << counters.resyncs
            << ", disconnects: " << counters.disconnects << ", datagrams refused: " << counters.refused
            << "\n";
  return 0;
}

int runCalibrate(const GloveOptions& options) {
  const hand::HumanHand hand = inventor::openSessionHand(options.model);
  const glove::GloveProfile profile =
      glove::readGloveProfile(glove::gloveProfilePath(options.profile), hand.model);
  std::vector<glove::PoseRecording> recordings;
  if (options.simulate) {
    // The simulated operator takes every pose of the model when asked.
    recordings = session::simulatedCalibrationPoses(profile, hand.model, options.seed);
  }
  for (const std::string& entry : options.poses) {
    const auto equals = entry.find('=');
    if (equals == std::string::npos || equals == 0) {
      throwInvalidArgument("--pose", "expected NAME=FILE.csv, got '" + entry + "'");
    }
    int dropped = 0;
    recordings.push_back(
        glove::readPoseRecording(entry.substr(equals + 1), profile, entry.substr(0, equals), &dropped));
    if (dropped > 0) std::cerr << "note: " << dropped << " flagged samples of " << entry << " left out\n";
  }
  if (recordings.empty())
    throwInvalidArgument("hx glove calibrate",
                         "expected --pose NAME=FILE.csv (at least flat and fist) or --simulate");
  glove::CalibrationOptions calibration_options;
  calibration_options.method = methodFromName(options.method);
  const glove::GloveCalibration calibration =
      glove::calibrateGlove(profile, hand.model, recordings, calibration_options);
  glove::writeCalibration(calibration, options.out);

  std::cout << "calibrated " << profile.name() << " with the " << options.method << " method from "
            << calibration.poses.size() << " poses; wrote " << options.out << "\n"
            << "held-out residual per joint (poses not used to fit it):\n";
  double sum = 0.0;
  int count = 0;
  for (const glove::JointResidual& residual : calibration.residuals) {
    std::cout << "  " << std::left << std::setw(22) << residual.joint << std::right;
    if (std::isfinite(residual.heldout_rms_deg)) {
      std::cout << std::fixed << std::setprecision(2) << std::setw(7) << residual.heldout_rms_deg << " deg\n";
      sum += residual.heldout_rms_deg * residual.heldout_rms_deg;
      ++count;
    } else {
      std::cout << "      - (no held-out pose)\n";
    }
  }
  if (count > 0)
    std::cout << "  overall RMS " << std::fixed << std::setprecision(2) << std::sqrt(sum / count) << " deg\n";
  return 0;
}

}  // namespace

std::vector<Command> addGloveCommands(CLI::App& app) {
  auto options = std::make_shared<GloveOptions>();
  CLI::App* glove = app.add_subcommand("glove", "Data glove: record samples, calibrate");
  glove->require_subcommand(1);
  const auto common = [&](CLI::App* command) {
    command
        ->add_option("--glove-profile,--profile", options->profile,
                     "Glove profile: paper-23, cyberglove-22, cyberglove-18 or a file")
        ->capture_default_str();
    command->add_option(
        "--model", options->model,
        "Inventor hand model of a size, as hx hand scale writes it (default: the shipped hand)");
    command->add_option("--seed", options->seed, "Seed of the simulated glove")->capture_default_str();
  };

  CLI::App* record = glove->add_subcommand("record", "Record glove samples from any glove source to CSV");
  common(record);
  record
      ->add_option(
          "--source", options->source,
          "sim, sim:POSE, csv:FILE, cyberglove:DEVICE[@BAUD], cyberglove-poll:DEVICE, ascii:DEVICE, udp:PORT")
      ->capture_default_str();
  record->add_option("--seconds", options->seconds, "How long to record")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  record->add_option("--out", options->out, "CSV file to write")->required();

  CLI::App* calibrate = glove->add_subcommand(
      "calibrate", "Calibrate the glove from recorded poses and print the quality report");
  common(calibrate);
  calibrate->add_option("--pose", options->poses,
                        "A recorded pose: NAME=FILE.csv (NAME from the model: flat, fist, spread, ...)");
  calibrate->add_flag("--simulate", options->simulate,
                      "Let the simulated operator take every pose of the model");
  calibrate
      ->add_option("--method", options->method,
                   "paper (two-point, as the paper) or best (least squares with coupling)")
      ->capture_default_str()
      ->check(CLI::IsMember({"paper", "best"}));
  calibrate->add_option("--out", options->out, "Calibration file to write (YAML)")->required();

  return {{record, [options] { return runRecord(*options); }},
          {calibrate, [options] { return runCalibrate(*options); }}};
}

}  // namespace hx::cli
