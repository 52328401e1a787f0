// SPDX-License-Identifier: MIT
/// @file What several hx subcommands share: the hand model option and glove sources.
#pragma once

#include <array>
#include <memory>
#include <string>

#include "core/clock.h"
#include "glove/glove_source.h"
#include "inventor/hand_graph.h"

namespace hx::cli {

/// The hand model at `file`, or the shipped default when `file` is empty.
inventor::LoadedHand loadHand(const std::string& file);

/// A glove source from its command-line spelling:
///   sim                       the simulated glove (the operator cycles through the poses)
///   sim:POSE                  the simulated operator holding one pose of the model
///   csv:FILE                  a recording
///   cyberglove:DEVICE[@BAUD]  CyberGlove streaming protocol on a serial device
///   cyberglove-poll:DEVICE[@BAUD]  the same, polled with 'G'
///   ascii:DEVICE[@BAUD]       ASCII lines on a serial device
///   udp:PORT                  ASCII lines as UDP datagrams
/// @throws std::invalid_argument for another spelling, std::runtime_error when a device
///   cannot be opened.
std::unique_ptr<glove::GloveSource> openGloveSource(const std::string& spec,
                                                    const glove::GloveProfile& profile,
                                                    const hand::HandModel& model, std::uint64_t seed,
                                                    double seconds, const SessionClock& clock);

/// A progress line on stderr. On a terminal it is redrawn in place. Where stderr is a file or a
/// pipe (a log, a CI job), a carriage return would glue every update into one line, so each
/// update that crosses a quarter of the work gets a line of its own (every tenth update
/// when the length is unknown).
class ProgressLine {
 public:
  ProgressLine();
  /// Shows `text`, `fraction` (0 to 1) of the way through; a negative fraction: length unknown.
  void show(const std::string& text, double fraction);
  /// Ends the line on a terminal, so that what follows starts a line of its own.
  void finish();

 private:
  bool terminal_;
  bool shown_ = false;
  int last_quarter_ = -1;
  long long updates_ = 0;
};

}  // namespace hx::cli
