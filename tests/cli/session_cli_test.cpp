// SPDX-License-Identifier: MIT
// Recorded sessions through the real hx binary: killed at random moments, every contact it
// acknowledged is in the recovered file; with the file size limited (a full disk), it stops
// acquiring, says so and keeps what it acknowledged; session info and replay keep their
// contracts.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <poll.h>
#include <random>
#include <signal.h>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "record/session_file.h"
#include "support/held_pose_scenario.h"
#include "support/temporary_directory.h"

namespace hx {
namespace {

struct Child {
  pid_t pid = -1;
  int stdout_fd = -1;
};

// hx with these arguments, its stdout on a pipe, stderr discarded; `file_limit_bytes` limits
// the size of any file it writes, as a full disk would.
Child startHx(const std::vector<std::string>& arguments, long file_limit_bytes = 0) {
  int out[2];
  if (::pipe(out) != 0) return {};
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(out[1], STDOUT_FILENO);
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, STDERR_FILENO);
    ::close(out[0]);
    if (file_limit_bytes > 0) {
      ::signal(SIGXFSZ, SIG_IGN);  // a write past the limit then fails with EFBIG, as on a full disk
      const rlimit limit{static_cast<rlim_t>(file_limit_bytes), static_cast<rlim_t>(file_limit_bytes)};
      ::setrlimit(RLIMIT_FSIZE, &limit);
    }
    std::vector<char*> argv{const_cast<char*>(HX_CLI_BINARY)};
    for (const std::string& argument : arguments) argv.push_back(const_cast<char*>(argument.c_str()));
    argv.push_back(nullptr);
    ::execv(HX_CLI_BINARY, argv.data());
    ::_exit(127);
  }
  ::close(out[1]);
  return {pid, out[0]};
}

// Reads the child's "contact N" lines until it ends, `deadline` passes or contact `until`
// is read; returns the largest N.
long long readAcknowledged(const Child& child, std::chrono::steady_clock::time_point deadline,
                           std::string& pending, long long until = -1) {
  long long acknowledged = 0;
  char buffer[4096];
  for (;;) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now())
            .count();
    if (left <= 0) break;
    pollfd fd{child.stdout_fd, POLLIN, 0};
    if (::poll(&fd, 1, static_cast<int>(left)) <= 0) break;
    const ssize_t n = ::read(child.stdout_fd, buffer, sizeof buffer);
    if (n <= 0) break;
    pending.append(buffer, static_cast<std::size_t>(n));
    for (std::size_t end; (end = pending.find('\n')) != std::string::npos; pending.erase(0, end + 1)) {
      const std::string line = pending.substr(0, end);
      if (line.rfind("contact ", 0) == 0) acknowledged = std::max(acknowledged, std::stoll(line.substr(8)));
    }
    if (until > 0 && acknowledged >= until) break;
  }
  return acknowledged;
}

// The number of kills: 12 in the suite; scripts/soak asks for hundreds (HX_SOAK_KILLS), with
// another seed for the moments (HX_SOAK_SEED).
int killsToMake() {
  const char* kills = std::getenv("HX_SOAK_KILLS");
  return kills != nullptr ? std::max(1, std::atoi(kills)) : 12;
}

TEST(SessionCli, KilledAtRandomMomentsEveryAcknowledgedContactIsInTheRecoveredSession) {
  const testing::TemporaryDirectory folder;
  const char* seed = std::getenv("HX_SOAK_SEED");
  std::mt19937 rng(seed != nullptr ? static_cast<unsigned>(std::strtoul(seed, nullptr, 10)) : 12345u);
  std::uniform_int_distribution<int> delay_ms(0, 1500);
  const int kKills = killsToMake();
  long long acknowledged_total = 0, lost = 0;
  for (int kill = 0; kill < kKills; ++kill) {
    const std::string file = (folder / ("killed" + std::to_string(kill) + ".hxs")).string();
    const Child child = startHx({"explore", "--scenario", testing::heldPoseScenario("grid").string(),
                                 "--seconds", "30", "--session", file});
    ASSERT_GT(child.pid, 0);
    std::string pending;
    // Kill at a random moment after the first contact (however long the calibration takes on
    // this build), or, every third time, before it.
    long long acknowledged = 0;
    if (kill % 3 != 0)
      acknowledged =
          readAcknowledged(child, std::chrono::steady_clock::now() + std::chrono::seconds(60), pending, 1);
    acknowledged = std::max(
        acknowledged,
        readAcknowledged(child, std::chrono::steady_clock::now() + std::chrono::milliseconds(delay_ms(rng)),
                         pending));
    ::kill(child.pid, SIGKILL);
    int status = 0;
    ::waitpid(child.pid, &status, 0);
    ::close(child.stdout_fd);
    // A line written just before the kill may still be in the pipe: it was acknowledged too,
    // but we cannot read it any more, so the check is for what we read.
    if (acknowledged == 0) {
      // Killed before the first contact, perhaps before or while the file was being set up
      // (a slow start, as under the sanitizers): nothing was acknowledged, so nothing can be
      // lost; a file, if there is one, either opens or is refused with a clear error.
      if (std::filesystem::exists(file)) {
        try {
          EXPECT_EQ(record::readSessionInfo(file).contacts,
                    static_cast<long long>(record::readContacts(file).size()));
        } catch (const FileError& error) {
          EXPECT_NE(std::string(error.what()).find(file), std::string::npos);
        }
      }
      std::filesystem::remove(file);
      continue;
    }
    const record::SessionInfo info = record::readSessionInfo(file);
    EXPECT_FALSE(info.complete);
    const long long recovered = static_cast<long long>(record::readContacts(file).size());
    EXPECT_GE(recovered, acknowledged) << "kill " << kill;
    EXPECT_EQ(info.contacts, recovered);
    lost += std::max(0LL, acknowledged - recovered);
    acknowledged_total += acknowledged;
    std::filesystem::remove(file);  // hundreds of kills would fill the disk
  }
  EXPECT_EQ(lost, 0);
  EXPECT_GT(acknowledged_total, 8) << "the kills should come after the first contacts";
  std::cout << kKills << " kills, " << acknowledged_total << " contacts acknowledged, " << lost << " lost\n";
}

TEST(SessionCli, ADiskThatFillsStopsTheAcquisitionSaysSoAndKeepsWhatWasAcknowledged) {
  const testing::TemporaryDirectory folder;
  const std::string file = (folder / "full.hxs").string();
  // Frames kept as PNG, so that the file grows into the limit.
  const Child child = startHx({"explore", "--scenario", testing::heldPoseScenario("grid").string(),
                               "--seconds", "20", "--session", file, "--session-frames", "png"},
                              12'000'000);
  std::string pending;
  const long long acknowledged =
      readAcknowledged(child, std::chrono::steady_clock::now() + std::chrono::seconds(120), pending);
  int status = 0;
  ::waitpid(child.pid, &status, 0);
  ::close(child.stdout_fd);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1) << "hx should fail with a message, not crash";
  ASSERT_GT(acknowledged, 0);
  EXPECT_GE(static_cast<long long>(record::readContacts(file).size()), acknowledged);
  EXPECT_FALSE(record::readSessionInfo(file).complete);
}

TEST(SessionCli, SessionInfoAndReplayKeepTheirContracts) {
  const testing::TemporaryDirectory folder;
  const std::string file = (folder / "s.hxs").string();
  const std::string hx = HX_CLI_BINARY;
  const std::string out = (folder / "recorded").string(), replayed = (folder / "replayed").string();
  ASSERT_EQ(std::system((hx + " explore --scenario " + testing::heldPoseScenario("circle").string() +
                         " --seconds 2 --session " + file + " --out " + out + " > " +
                         (folder / "stdout.txt").string() + " 2>/dev/null")
                            .c_str()),
            0);
  const std::string printed = readFile(folder / "stdout.txt");
  EXPECT_EQ(printed.rfind("contact 1\ncontact 2\n", 0), 0u) << printed.substr(0, 200);

  ASSERT_EQ(
      std::system((hx + " session info " + file + " --json > " + (folder / "info.json").string()).c_str()),
      0);
  const nlohmann::json info = nlohmann::json::parse(readFile(folder / "info.json"));
  for (const char* key : {"contacts", "complete", "duration_s", "frames"})
    EXPECT_TRUE(info.contains(key)) << key;
  EXPECT_TRUE(info["complete"].get<bool>());
  EXPECT_GT(info["contacts"].get<int>(), 10);

  ASSERT_EQ(std::system((hx + " replay " + file + " --out " + replayed + " > /dev/null 2>&1").c_str()), 0);
  for (const char* name : {"cloud.ply", "report.json", "plot.png"})
    EXPECT_TRUE(std::filesystem::exists(folder / "replayed" / name)) << name;
  EXPECT_EQ(readFile(folder / "recorded" / "cloud.ply"), readFile(folder / "replayed" / "cloud.ply"))
      << "replay is not bit-identical";
  const nlohmann::json report = nlohmann::json::parse(readFile(folder / "replayed" / "report.json"));
  EXPECT_EQ(report["points"].get<int>(), info["contacts"].get<int>());

  EXPECT_NE(
      std::system((hx + " session info " + (folder / "stdout.txt").string() + " > /dev/null 2>&1").c_str()),
      0);
}

TEST(SessionCli, RoiFramesReplayToTheSameCloudAndAnotherMethodIsToldWhereItReadBeyondThem) {
  const testing::TemporaryDirectory folder;
  const std::string file = (folder / "roi.hxs").string(), hx = HX_CLI_BINARY;
  const std::string quiet = " > /dev/null 2>&1";
  ASSERT_EQ(std::system((hx + " explore --scenario " + testing::heldPoseScenario("circle").string() +
                         " --seconds 3 --session " + file + " --session-frames roi --out " +
                         (folder / "recorded").string() + quiet)
                            .c_str()),
            0);
  ASSERT_EQ(
      std::system((hx + " session info " + file + " --json > " + (folder / "info.json").string()).c_str()),
      0);
  EXPECT_EQ(nlohmann::json::parse(readFile(folder / "info.json"))["frames_stored_as"], "roi");

  ASSERT_EQ(std::system((hx + " replay " + file + " --out " + (folder / "best").string() + quiet).c_str()),
            0);
  EXPECT_EQ(readFile(folder / "recorded" / "cloud.ply"), readFile(folder / "best" / "cloud.ply"))
      << "the recorded method does not replay a roi session bit for bit";
  const nlohmann::json best = nlohmann::json::parse(readFile(folder / "best" / "report.json"));
  EXPECT_TRUE(best["camera_frames"]["beyond_kept"].empty());

  ASSERT_EQ(std::system((hx + " replay " + file + " --method paper --out " + (folder / "paper").string() +
                         " > /dev/null 2> " + (folder / "paper.txt").string())
                            .c_str()),
            0);
  const std::string said = readFile(folder / "paper.txt");
  EXPECT_NE(said.find("they were tracked from the kept region"), std::string::npos) << said;
  const nlohmann::json paper = nlohmann::json::parse(readFile(folder / "paper" / "report.json"));
  EXPECT_FALSE(paper["camera_frames"]["beyond_kept"].empty());

  // A live session cannot keep its frames as rendered: the flag says what to use instead.
  const std::string calibration = (folder / "calibration.yaml").string();
  std::ofstream(calibration) << "%YAML:1.0\n";
  ASSERT_NE(
      std::system((hx + " explore --live --glove csv:none.csv --cameras a.png,b.png --stereo " + calibration +
                   " --glove-calibration " + calibration + " --session " + (folder / "live.hxs").string() +
                   " --session-frames rendered > /dev/null 2> " + (folder / "live.txt").string())
                      .c_str()),
      0);
  const std::string refused = readFile(folder / "live.txt");
  EXPECT_NE(refused.find("--session-frames rendered is for simulated sessions"), std::string::npos)
      << refused;
  EXPECT_FALSE(std::filesystem::exists(folder / "live.hxs"));
}

}  // namespace
}  // namespace hx
