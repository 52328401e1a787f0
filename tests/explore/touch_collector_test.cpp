// SPDX-License-Identifier: MIT
// The touch routine's collector: each prompt gets the contacts of its finger from the first
// until it lifts, whatever else touches meanwhile; and the plan it prompts is varied.
#include "explore/touch_collector.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

namespace hx::explore {
namespace {

using hand::Finger;

ContactPoint contactAt(double t_s, Finger finger) {
  ContactPoint contact;
  contact.time = Timestamp::fromSeconds(t_s);
  contact.finger = finger;
  contact.raw = Eigen::VectorXd::Constant(3, t_s);
  return contact;
}

TouchCollector collectorFor(const std::vector<TouchPromptPlan>& plan) {
  std::vector<calibration::TouchTarget> targets;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    calibration::TouchTarget target;
    target.dot = plan[i].dot;
    target.p_world = Vector3(0.01 * static_cast<double>(i), 0.0, 0.0);
    targets.push_back(target);
  }
  return TouchCollector(plan, targets);
}

TEST(TouchCollector, EachPromptGetsItsFingersContactsUntilItLifts) {
  TouchCollector collector = collectorFor({{Finger::kRing, 7}, {Finger::kRing, 3}, {Finger::kThumb, -1}});
  std::vector<ContactPoint> contacts;
  const auto frame = [&](double t_s, std::vector<ContactPoint> added) {
    const std::size_t first_new = contacts.size();
    contacts.insert(contacts.end(), added.begin(), added.end());
    collector.addContacts(contacts, first_new, Timestamp::fromSeconds(t_s));
  };
  frame(1.00, {contactAt(0.99, Finger::kMiddle)});  // another finger: not this touch, and said
  ASSERT_EQ(collector.wrongFinger(), Finger::kMiddle);
  frame(1.03, {contactAt(1.01, Finger::kRing), contactAt(1.02, Finger::kRing)});
  EXPECT_TRUE(collector.pressing());
  EXPECT_EQ(collector.prompted(), 0u);
  frame(1.06, {contactAt(1.04, Finger::kRing), contactAt(1.05, Finger::kMiddle)});
  frame(1.30, {});  // lifted for longer than lift_s: the touch is made
  ASSERT_EQ(collector.touches().size(), 1u);
  EXPECT_EQ(collector.touches()[0].samples.size(), 3u);
  EXPECT_EQ(collector.touches()[0].target.dot, 7);
  EXPECT_EQ(collector.current()->dot, 3);
  EXPECT_FALSE(collector.wrongFinger()) << "a new prompt starts afresh";
  // The same finger again, straight after: a lift between the two separates them.
  frame(1.50, {contactAt(1.49, Finger::kRing)});
  frame(1.80, {contactAt(1.79, Finger::kThumb)});
  ASSERT_EQ(collector.touches().size(), 2u);
  EXPECT_EQ(collector.touches()[1].samples.size(), 1u);
  EXPECT_TRUE(collector.pressing()) << "the thumb's contact went to the free touch";
  collector.finish();
  ASSERT_EQ(collector.touches().size(), 3u);
  EXPECT_EQ(collector.touches()[2].finger, Finger::kThumb);
  EXPECT_EQ(collector.promptsMade(), (std::vector<std::size_t>{0, 1, 2}));
  // The first touch's three contacts lie at the origin, its target 0 m away; the second's 1 cm.
  ASSERT_EQ(collector.distancesFromTarget_m().size(), 3u);
  EXPECT_DOUBLE_EQ(collector.distancesFromTarget_m()[0], 0.0);
  EXPECT_DOUBLE_EQ(collector.distancesFromTarget_m()[1], 0.01);
  EXPECT_EQ(collector.current(), nullptr);
  frame(2.0, {contactAt(1.99, Finger::kIndex)});  // after the routine: nothing changes
  EXPECT_EQ(collector.touches().size(), 3u);
}

ContactPoint contactOfTouch(double t_s, Finger finger, long long touch) {
  ContactPoint contact = contactAt(t_s, finger);
  contact.touch = touch;
  return contact;
}

TEST(TouchCollector, APressIsOneClosingOfTheSwitchThoughItsContactsPause) {
  TouchCollector collector = collectorFor({{Finger::kThumb, 17}, {Finger::kThumb, 7}, {Finger::kThumb, 2}});
  std::vector<ContactPoint> contacts;
  const auto frame = [&](double t_s, std::vector<ContactPoint> added) {
    const std::size_t first_new = contacts.size();
    contacts.insert(contacts.end(), added.begin(), added.end());
    collector.addContacts(contacts, first_new, Timestamp::fromSeconds(t_s));
  };
  frame(1.00, {contactOfTouch(0.99, Finger::kThumb, 5), contactOfTouch(1.00, Finger::kThumb, 5)});
  frame(1.30, {});  // the band hidden, the switch still closed: no contacts for longer than lift_s
  ASSERT_EQ(collector.touches().size(), 1u);
  frame(1.40, {contactOfTouch(1.35, Finger::kThumb, 5), contactOfTouch(1.36, Finger::kThumb, 5)});
  EXPECT_FALSE(collector.pressing()) << "the rest of dot 17's press is not dot 7's";
  EXPECT_EQ(collector.touches()[0].samples.size(), 2u);
  // Dot 7's own press, and straight after it, within lift_s, dot 2's: another closing.
  frame(1.60, {contactOfTouch(1.58, Finger::kThumb, 6), contactOfTouch(1.60, Finger::kThumb, 7)});
  ASSERT_EQ(collector.touches().size(), 2u);
  EXPECT_EQ(collector.touches()[1].target.dot, 7);
  EXPECT_EQ(collector.touches()[1].samples.size(), 1u);
  collector.finish();
  ASSERT_EQ(collector.touches().size(), 3u);
  EXPECT_EQ(collector.touches()[2].target.dot, 2);
}

TEST(TouchCollector, ASkippedPromptGetsNoTouchAndTheNextTakesOver) {
  TouchCollector collector = collectorFor({{Finger::kLittle, 1}, {Finger::kIndex, 2}});
  collector.skip();
  std::vector<ContactPoint> contacts{contactAt(0.5, Finger::kIndex)};
  collector.addContacts(contacts, 0, Timestamp::fromSeconds(1.0));
  ASSERT_EQ(collector.touches().size(), 1u);
  EXPECT_EQ(collector.touches()[0].target.dot, 2);
  EXPECT_EQ(collector.touches()[0].finger, Finger::kIndex);
  EXPECT_EQ(collector.promptsMade(), std::vector<std::size_t>{1}) << "the first prompt was skipped";
}

TEST(TouchPlan, EveryFingerAndEveryDotIsPromptedWithFreeTouchesBetween) {
  vision::CalibrationSheet sheet;
  for (int d = 0; d < 15; ++d) sheet.dots_m.push_back(vision::Vector2(0.01 * d, 0.02 * (d % 4)));
  TouchPlanOptions options;
  const std::vector<TouchPromptPlan> plan = planTouches(sheet, options, 3);
  ASSERT_EQ(plan.size(), 60u);
  std::map<Finger, int> per_finger;
  std::set<int> dots;
  int free = 0;
  for (const TouchPromptPlan& prompt : plan) {
    ++per_finger[prompt.finger];
    if (prompt.dot < 0) {
      ++free;
    } else {
      EXPECT_LE(prompt.dot, 15);
      dots.insert(prompt.dot);
    }
  }
  EXPECT_EQ(free, 10);
  EXPECT_EQ(per_finger.size(), 5u);
  for (const auto& [finger, count] : per_finger) EXPECT_EQ(count, 12) << hand::fingerName(finger);
  EXPECT_GE(dots.size(), 14u) << "the dots are dealt in shuffled rounds";
  // Another seed, another order; the same seed, the same plan.
  const std::vector<TouchPromptPlan> again = planTouches(sheet, options, 3);
  const std::vector<TouchPromptPlan> other = planTouches(sheet, options, 4);
  bool same = true, differs = false;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    same = same && again[i].dot == plan[i].dot && again[i].finger == plan[i].finger;
    differs = differs || other[i].dot != plan[i].dot || other[i].finger != plan[i].finger;
  }
  EXPECT_TRUE(same);
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace hx::explore
