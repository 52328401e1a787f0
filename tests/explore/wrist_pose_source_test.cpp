// SPDX-License-Identifier: MIT
#include "explore/wrist_pose_source.h"

#include <gtest/gtest.h>

#include <random>

#include "core/atomic_file.h"
#include "core/error.h"
#include "support/temporary_directory.h"
#include "support/udp_datagram.h"

namespace hx::explore {
namespace {

Transform3 randomPose(std::mt19937& random) {
  std::normal_distribution<double> normal;
  const Quaternion q =
      Quaternion(normal(random), normal(random), normal(random), normal(random)).normalized();
  return makeTransform(q, Vector3(normal(random), normal(random), normal(random)) * 0.3);
}

std::string errorOf(const std::function<void()>& run) {
  try {
    run();
  } catch (const std::exception& error) {
    return error.what();
  }
  return "no error";
}

// Every pose of a recording, for its errors.
void readAll(const std::filesystem::path& file) {
  CsvWristPoseSource source(file);
  while (source.next(Duration::zero())) {
  }
}

// What the writer writes the reader reads back, to the writer's decimals.
TEST(WristPoses, ARowWrittenReadsBackToItsDecimals) {
  std::mt19937 random(7);
  for (int i = 0; i < 200; ++i) {
    const Transform3 T_world_wrist = randomPose(random);
    const ParsedWristPose parsed = parseWristPoseRow(wristPoseRow(0.01 * i, T_world_wrist));
    ASSERT_TRUE(parsed.pose) << parsed.problem;
    EXPECT_NEAR(parsed.pose->time.seconds(), 0.01 * i, 1e-9);
    EXPECT_LT((parsed.pose->T_world_wrist.translation() - T_world_wrist.translation()).norm(), 1e-7);
    EXPECT_LT(
        Eigen::AngleAxisd(parsed.pose->T_world_wrist.linear().transpose() * T_world_wrist.linear()).angle(),
        1e-7);
  }
}

TEST(WristPoses, ARowThatIsNoPoseSaysWhatWasExpected) {
  EXPECT_NE(parseWristPoseRow("0,1,2,3,1,0,0").problem.find("expected 8 values, got 7"), std::string::npos);
  EXPECT_NE(parseWristPoseRow("0,1,2,3,1,0,0,0,9").problem.find("expected 8 values"), std::string::npos);
  EXPECT_NE(parseWristPoseRow("0,1,nan,3,1,0,0,0").problem.find("y_mm: expected a finite number, got 'nan'"),
            std::string::npos);
  EXPECT_NE(parseWristPoseRow("0,1,2,3,1,0,0,1,5").problem.find("expected 8 values"), std::string::npos);
  EXPECT_NE(parseWristPoseRow("0,1,2,3,1,0,0,0.5")
                .problem.find("expected a unit quaternion, got one of norm 1.11803"),
            std::string::npos);
  EXPECT_NE(parseWristPoseRow("0;1;2;3;1;0;0;0").problem.find("time_s: expected a finite number"),
            std::string::npos);
  // A quaternion rounded on the way is normalised.
  const ParsedWristPose rounded = parseWristPoseRow("0,1,2,3,0.7071,0.7071,0,0");
  ASSERT_TRUE(rounded.pose) << rounded.problem;
  EXPECT_NEAR(Quaternion(rounded.pose->T_world_wrist.linear()).norm(), 1.0, 1e-12);
}

TEST(WristPoses, ARecordingReadsInOrderAndNamesTheLineOfABadRow) {
  const testing::TemporaryDirectory folder;
  const Transform3 T_world_wrist = makeTransform(Quaternion::Identity(), Vector3(0.1, 0.2, 0.3));
  writeFileAtomically(folder / "good.csv", "# from an arm\n" + std::string(kWristPoseHeader) + "\n" +
                                               wristPoseRow(0.0, T_world_wrist) + "\n\n" +
                                               wristPoseRow(0.04, T_world_wrist) + "\r\n");
  CsvWristPoseSource good(folder / "good.csv");
  ASSERT_TRUE(good.next(Duration::zero()));
  const std::optional<WristPose> second = good.next(Duration::zero());
  ASSERT_TRUE(second);
  EXPECT_NEAR(second->time.seconds(), 0.04, 1e-9);
  EXPECT_NEAR(second->T_world_wrist.translation().z(), 0.3, 1e-9);
  EXPECT_FALSE(good.next(Duration::zero()));
  EXPECT_TRUE(good.finished());
  EXPECT_EQ(good.counters().poses, 2);

  writeFileAtomically(folder / "header.csv", "time,x,y,z\n");
  EXPECT_NE(
      errorOf([&] {
        CsvWristPoseSource source(folder / "header.csv");
      }).find("header.csv:1: expected the header 'time_s,x_mm,y_mm,z_mm,qw,qx,qy,qz', got 'time,x,y,z'"),
      std::string::npos);
  writeFileAtomically(folder / "nan.csv",
                      std::string(kWristPoseHeader) + "\n0,1,2,3,1,0,0,0\n1,1,2,nan,1,0,0,0\n");
  EXPECT_NE(errorOf([&] {
              readAll(folder / "nan.csv");
            }).find("nan.csv:3: z_mm: expected a finite number, got 'nan'"),
            std::string::npos);
  writeFileAtomically(folder / "back.csv",
                      std::string(kWristPoseHeader) + "\n1,1,2,3,1,0,0,0\n0.5,1,2,3,1,0,0,0\n");
  EXPECT_NE(errorOf([&] {
              readAll(folder / "back.csv");
            }).find("back.csv:3: the time runs backwards (0.500000 s after 1.000000 s)"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              CsvWristPoseSource source(folder / "none.csv");
            }).find("none.csv: cannot open the wrist pose recording"),
            std::string::npos);
}

// Over UDP each line is a pose stamped on arrival; a bad line is dropped, counted and said.
TEST(WristPoses, LinesOverUdpAreStampedOnArrivalAndABadOneIsDropped) {
  const int port = 46000 + static_cast<int>(::getpid() % 1000);
  SessionClock clock;
  const std::unique_ptr<WristPoseSource> source = openWristPoseSource("udp:" + std::to_string(port), clock);
  const Transform3 T_world_wrist = makeTransform(Quaternion(0.5, 0.5, 0.5, 0.5), Vector3(-0.1, 0.0, 0.25));
  ASSERT_TRUE(testing::sendUdpDatagram(port, "99,1,2,3,2,0,0,0\n" + wristPoseRow(1234.5, T_world_wrist)));
  std::optional<WristPose> pose;
  for (int i = 0; i < 20 && !pose; ++i) pose = source->next(std::chrono::milliseconds(50));
  ASSERT_TRUE(pose);
  EXPECT_LT(pose->time.seconds(), 60.0) << "the session's clock, not the sender's";
  EXPECT_LT((pose->T_world_wrist.translation() - T_world_wrist.translation()).norm(), 1e-7);
  EXPECT_EQ(source->counters().poses, 1);
  EXPECT_EQ(source->counters().malformed, 1);
  EXPECT_NE(source->counters().last_problem.find("unit quaternion"), std::string::npos)
      << source->counters().last_problem;
  EXPECT_FALSE(source->finished());
  EXPECT_NE(errorOf([&] {
              openWristPoseSource("tcp:9", clock);
            }).find("expected csv:FILE or udp:[ADDRESS:]PORT[,from=HOST], got 'tcp:9'"),
            std::string::npos);
}

}  // namespace
}  // namespace hx::explore
