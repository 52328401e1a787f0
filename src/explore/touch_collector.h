// SPDX-License-Identifier: MIT
/// @file The touch routine as a session runs it, for any source: the operator is prompted
/// for one touch at a time ("dot 7, ring finger"), and each prompt gets the contacts its finger
/// registers from its first contact until it lifts. The simulated operator and a live one
/// (the window's wizard page, the terminal) go through the same collector.
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "calibration/touch_calibration.h"
#include "explore/exploration_session.h"
#include "vision/calibration_sheet.h"

namespace hx::explore {

/// One prompt: which finger, and where.
struct TouchPromptPlan {
  hand::Finger finger = hand::Finger::kIndex;
  int dot = -1;  ///< the sheet's dot, from 1; -1 for a free touch on the table
};

/// "dot 3, little finger" or "the table beside the sheet, thumb", as the operator is prompted.
std::string describePrompt(const TouchPromptPlan& prompt);

struct TouchPlanOptions {
  int touches = 60;
  int free_touch_every = 6;    ///< every so many touches is a free one on the table
  int touches_per_finger = 3;  ///< a finger's touches in a row, before the next finger's
  /// The fingers prompted: the hand's (a robot's may have fewer than five).
  std::vector<hand::Finger> fingers{hand::kAllFingers.begin(), hand::kAllFingers.end()};
};

/// Every dot in turn in a shuffled order, the fingers in turn (shuffled each round) a few
/// touches each, and every so often a free touch on the table: varied enough that every
/// finger is touched flat and curled, all over the sheet.
std::vector<TouchPromptPlan> planTouches(const vision::CalibrationSheet& sheet,
                                         const TouchPlanOptions& options, std::mt19937_64& rng);
std::vector<TouchPromptPlan> planTouches(const vision::CalibrationSheet& sheet,
                                         const TouchPlanOptions& options, std::uint64_t seed);

/// A prompt's target in the world, with the sheet seen at `T_world_sheet`.
calibration::TouchTarget touchTarget(const TouchPromptPlan& prompt, const vision::CalibrationSheet& sheet,
                                     const Transform3& T_world_sheet);

struct TouchCollectorOptions {
  /// A touch is over once its finger has registered nothing for this long.
  double lift_s = 0.15;
};

class TouchCollector {
 public:
  TouchCollector(std::vector<TouchPromptPlan> plan, std::vector<calibration::TouchTarget> targets,
                 TouchCollectorOptions options = {});

  /// After each frame: the session's contacts from `first_new` on, and the frame's time.
  void addContacts(const std::vector<ContactPoint>& contacts, std::size_t first_new, Timestamp now);
  /// The routine ends: a touch still pressing counts as made.
  void finish();
  /// Whether the current prompt's finger has registered contacts and not yet lifted.
  bool pressing() const { return !pressing_.empty(); }
  /// The operator cannot make this touch (the dot out of reach, the band hidden): on to the next.
  void skip();

  /// The prompt to make now; none when the routine is over.
  const TouchPromptPlan* current() const { return next_ < plan_.size() ? &plan_[next_] : nullptr; }
  std::size_t prompted() const { return next_; }
  std::size_t planned() const { return plan_.size(); }
  /// The touches made, in order; a skipped prompt has none.
  const std::vector<calibration::Touch>& touches() const { return touches_; }
  /// Per touch made: the prompt it answered (an index into plan()), and how far its contacts
  /// were from the target, as the session computed them on the calibration it runs on (m, the
  /// mean over the touch's contacts).
  const std::vector<std::size_t>& promptsMade() const { return prompts_made_; }
  const std::vector<double>& distancesFromTarget_m() const { return distances_m_; }
  const std::vector<TouchPromptPlan>& plan() const { return plan_; }
  /// Contacts of another finger than the one prompted, since the last prompt: "you touched
  /// with the middle finger; the prompt is the ring finger".
  std::optional<hand::Finger> wrongFinger() const { return wrong_finger_; }

 private:
  void finishCurrent();
  std::vector<TouchPromptPlan> plan_;
  std::vector<calibration::TouchTarget> targets_;
  TouchCollectorOptions options_;
  std::size_t next_ = 0;
  std::vector<calibration::Touch> touches_;
  std::vector<calibration::TouchSample> pressing_;  // the current prompt's, so far
  double pressing_distance_sum_m_ = 0.0;            // and their contacts' distances from its target
  std::vector<std::size_t> prompts_made_;
  std::vector<double> distances_m_;
  Timestamp last_contact_;
  // The session's touch (a closing of the switch) the current press is, and the last one a
  // prompt took: the rest of a press whose contacts paused (the band hidden for a moment) is
  // not the next prompt's. 0: not known (sessions recorded before touches were counted).
  long long pressing_touch_ = 0;
  long long taken_touch_ = 0;
  std::optional<hand::Finger> wrong_finger_;
};

}  // namespace hx::explore
