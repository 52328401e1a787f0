// SPDX-License-Identifier: MIT
#include "explore/touch_collector.h"

#include <algorithm>
#include <stdexcept>

namespace hx::explore {

std::string describePrompt(const TouchPromptPlan& prompt) {
  return (prompt.dot > 0 ? "dot " + std::to_string(prompt.dot) : std::string("the table beside the sheet")) +
         ", " + calibration::fingerInWords(prompt.finger);
}

std::vector<TouchPromptPlan> planTouches(const vision::CalibrationSheet& sheet,
                                         const TouchPlanOptions& options, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  return planTouches(sheet, options, rng);
}

std::vector<TouchPromptPlan> planTouches(const vision::CalibrationSheet& sheet,
                                         const TouchPlanOptions& options, std::mt19937_64& rng) {
  if (options.fingers.empty()) throw std::invalid_argument("hx::explore::planTouches(): no finger to prompt");
  std::vector<hand::Finger> fingers;
  while (static_cast<int>(fingers.size()) < options.touches) {
    std::vector<hand::Finger> round = options.fingers;
    std::shuffle(round.begin(), round.end(), rng);
    for (hand::Finger finger : round) fingers.insert(fingers.end(), options.touches_per_finger, finger);
  }
  std::vector<int> dots;
  while (static_cast<int>(dots.size()) < options.touches) {
    std::vector<int> round(sheet.dots_m.size());
    for (std::size_t d = 0; d < round.size(); ++d) round[d] = static_cast<int>(d) + 1;
    std::shuffle(round.begin(), round.end(), rng);
    dots.insert(dots.end(), round.begin(), round.end());
  }
  std::vector<TouchPromptPlan> plan;
  for (int i = 0; i < options.touches; ++i) {
    const bool free = options.free_touch_every > 0 && (i + 1) % options.free_touch_every == 0;
    plan.push_back({fingers[static_cast<std::size_t>(i)], free ? -1 : dots[static_cast<std::size_t>(i)]});
  }
  return plan;
}

calibration::TouchTarget touchTarget(const TouchPromptPlan& prompt, const vision::CalibrationSheet& sheet,
                                     const Transform3& T_world_sheet) {
  calibration::TouchTarget target;
  target.dot = prompt.dot;
  if (prompt.dot > 0) {
    target.p_world = T_world_sheet * sheet.dot(prompt.dot);
  } else {
    target.kind = calibration::TouchTarget::Kind::kPlane;
    target.p_world = T_world_sheet.translation();
    target.n_world = T_world_sheet.linear().col(2);
  }
  return target;
}

TouchCollector::TouchCollector(std::vector<TouchPromptPlan> plan,
                               std::vector<calibration::TouchTarget> targets, TouchCollectorOptions options)
    : plan_(std::move(plan)), targets_(std::move(targets)), options_(options) {
  if (targets_.size() != plan_.size())
    throw std::invalid_argument("hx::explore::TouchCollector: one target per prompt expected");
}

void TouchCollector::addContacts(const std::vector<ContactPoint>& contacts, std::size_t first_new,
                                 Timestamp now) {
  for (std::size_t i = first_new; i < contacts.size(); ++i) {
    const ContactPoint& contact = contacts[i];
    if (contact.touch != 0 && contact.touch == taken_touch_) continue;
    // The first contact of another closing of the switch (or, not known, after a lift) is the
    // next prompt's.
    if (!pressing_.empty() &&
        (contact.touch != 0 ? contact.touch != pressing_touch_
                            : toSeconds(contact.time - last_contact_) >= options_.lift_s))
      finishCurrent();
    if (current() == nullptr) return;
    if (contact.finger != current()->finger) {
      wrong_finger_ = contact.finger;
      continue;
    }
    pressing_.push_back({contact.time, contact.raw, contact.T_world_band});
    pressing_touch_ = contact.touch;
    pressing_distance_sum_m_ += calibration::distanceFromTarget(targets_[next_], contact.p_world);
    last_contact_ = contact.time;
  }
  if (!pressing_.empty() && toSeconds(now - last_contact_) >= options_.lift_s) finishCurrent();
}

void TouchCollector::finish() {
  if (!pressing_.empty()) finishCurrent();
}

void TouchCollector::skip() {
  if (current() == nullptr) return;
  if (!pressing_.empty()) taken_touch_ = pressing_touch_;
  pressing_.clear();
  pressing_distance_sum_m_ = 0.0;
  wrong_finger_.reset();
  ++next_;
}

void TouchCollector::finishCurrent() {
  calibration::Touch touch;
  touch.finger = plan_[next_].finger;
  touch.target = targets_[next_];
  prompts_made_.push_back(next_);
  distances_m_.push_back(pressing_distance_sum_m_ / static_cast<double>(pressing_.size()));
  touch.samples = std::move(pressing_);
  touches_.push_back(std::move(touch));
  taken_touch_ = pressing_touch_;
  pressing_.clear();
  pressing_distance_sum_m_ = 0.0;
  wrong_finger_.reset();
  ++next_;
}

}  // namespace hx::explore
