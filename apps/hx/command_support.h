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

}  // namespace hx::cli
