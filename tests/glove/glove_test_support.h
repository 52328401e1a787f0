// SPDX-License-Identifier: MIT
// Shared fixtures of the glove tests: the default hand and the shipped profiles.
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "core/atomic_file.h"
#include "glove/glove_profile.h"
#include "hand/human_hand.h"

namespace hx::glove::testing {

inline const hand::HumanHand& defaultHand() {
  static const hand::HumanHand hand = hand::makeHumanHand();
  return hand;
}

inline std::filesystem::path shippedProfile(const std::string& name) {
  return std::filesystem::path(HX_SOURCE_DIR) / "models/glove" / (name + ".yaml");
}

inline const GloveProfile& profile(const std::string& name) {
  static std::map<std::string, GloveProfile> profiles;
  auto found = profiles.find(name);
  if (found == profiles.end())
    found = profiles.emplace(name, readGloveProfile(shippedProfile(name), defaultHand().model)).first;
  return found->second;
}

}  // namespace hx::glove::testing
