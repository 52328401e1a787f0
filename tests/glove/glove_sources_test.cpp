// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <fcntl.h>
#include <filesystem>
#include <pty.h>
#include <unistd.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "glove/csv_glove.h"
#include "glove/glove_protocols.h"
#include "glove_test_support.h"
#include "support/temporary_directory.h"
#include "support/udp_datagram.h"

namespace hx::glove {
namespace {

using testing::defaultHand;

std::vector<std::uint8_t> bytesOf(const std::string& text) { return {text.begin(), text.end()}; }

std::vector<std::uint8_t> rampValues(int count, int start) {
  std::vector<std::uint8_t> values;
  for (int s = 0; s < count; ++s) values.push_back(static_cast<std::uint8_t>(start + s));
  return values;
}

TEST(CyberGloveParser, DecodesRecordsAndResynchronisesAfterGarbage) {
  auto parser = makeCyberGloveParser(22, true);
  std::string stream = encodeCyberGloveRecord('S', rampValues(22, 10), 0b00010);
  stream += std::string("\x13\x37 garbage GS\0\xff", 15);
  stream += encodeCyberGloveRecord('S', rampValues(22, 100), 0b10001);
  stream += encodeCyberGloveRecord('S', rampValues(22, 50), 0).substr(0, 10);  // torn by a dropout
  stream += encodeCyberGloveRecord('S', rampValues(22, 200), 0b00100);
  std::vector<GloveRecord> records;
  // Byte by byte, as a slow serial line delivers them.
  for (char byte : stream) parser->feed({static_cast<std::uint8_t>(byte)}, records);
  ASSERT_EQ(records.size(), 3u);
  EXPECT_EQ(records[0].raw[0], 10);
  EXPECT_EQ(records[0].raw[21], 31);
  EXPECT_EQ(records[0].switch_bits, 0b00010);
  EXPECT_EQ(records[1].raw[0], 100);
  EXPECT_EQ(records[1].switch_bits, 0b10001);
  EXPECT_EQ(records[2].raw[0], 200);
  EXPECT_GT(parser->resyncs() + parser->malformed(), 0);
}

TEST(CyberGloveParser, ASensorByteThatLooksLikeAHeaderDoesNotConfuseIt) {
  auto parser = makeCyberGloveParser(18, false);
  std::vector<std::uint8_t> values(18, 'S');
  values[3] = 'G';
  std::vector<GloveRecord> records;
  parser->feed(bytesOf(encodeCyberGloveRecord('G', values, std::nullopt) +
                       encodeCyberGloveRecord('G', values, std::nullopt)),
               records);
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[1].raw[3], 'G');
}

TEST(AsciiLineParser, ReadsValuesAndSwitchBitsAndCountsBadLines) {
  auto parser = makeAsciiLineParser(3);
  std::vector<GloveRecord> records;
  parser->feed(bytesOf("# a DIY glove\n512,498,301 S2\n1 2\n1,2,3,4\n7 8 9\r\nabc\n10, 20, 30\n"), records);
  ASSERT_EQ(records.size(), 3u);
  EXPECT_EQ(records[0].raw, Eigen::Vector3d(512, 498, 301));
  EXPECT_EQ(records[0].switch_bits, 2);
  EXPECT_EQ(records[1].raw, Eigen::Vector3d(7, 8, 9));
  EXPECT_FALSE(records[1].switch_bits.has_value());
  EXPECT_EQ(records[2].raw, Eigen::Vector3d(10, 20, 30));
  EXPECT_EQ(parser->malformed(), 3);
}

// A pseudo-terminal pair stands in for the glove's serial port: we write to the master as
// the glove would, the source reads the slave device.
class Pty {
 public:
  Pty() {
    char name[256];
    EXPECT_EQ(::openpty(&master_, &slave_, name, nullptr, nullptr), 0);
    name_ = name;
  }
  ~Pty() {
    closeMaster();
    if (slave_ >= 0) ::close(slave_);
  }
  void send(const std::string& bytes) {
    ASSERT_EQ(::write(master_, bytes.data(), bytes.size()), static_cast<ssize_t>(bytes.size()));
  }
  std::string received() {
    char buffer[256];
    const ssize_t n = ::read(master_, buffer, sizeof buffer);
    return n > 0 ? std::string(buffer, static_cast<std::size_t>(n)) : std::string();
  }
  void closeMaster() {
    if (master_ >= 0) ::close(master_);
    master_ = -1;
    if (slave_ >= 0) ::close(slave_);
    slave_ = -1;
  }
  const std::string& name() const { return name_; }

 private:
  int master_ = -1, slave_ = -1;
  std::string name_;
};

TEST(LiveGloveSource, ReadsTheCyberGloveProtocolFromASerialDevice) {
  const GloveProfile& profile = testing::profile("cyberglove-22");
  Pty pty;
  SessionClock clock;
  LiveGloveSource source(profile, openSerialPort(pty.name(), 115200), LiveProtocol::kCyberGloveStream, clock);
  EXPECT_FALSE(source.next(std::chrono::milliseconds(50)).has_value());
  EXPECT_EQ(pty.received(), "S") << "the source starts streaming";
  pty.send("\x01\x02" + encodeCyberGloveRecord('S', rampValues(22, 30), 0b00010));
  std::optional<GloveSample> sample;
  for (int i = 0; i < 20 && !sample; ++i) sample = source.next(std::chrono::milliseconds(50));
  ASSERT_TRUE(sample.has_value());
  EXPECT_EQ(sample->raw[5], 35);
  EXPECT_TRUE(sample->contact[static_cast<int>(hand::Finger::kIndex)].value_or(false));
  EXPECT_FALSE(sample->contact[static_cast<int>(hand::Finger::kThumb)].value_or(true));
}

TEST(LiveGloveSource, AGloveThatDisconnectsAndReconnectsKeepsTheSessionGoing) {
  const GloveProfile& profile = testing::profile("cyberglove-18");
  const hx::testing::TemporaryDirectory folder;
  const auto device = folder / "glove";  // a stable name, as udev gives a glove
  auto first = std::make_unique<Pty>();
  std::filesystem::create_symlink(first->name(), device);
  SessionClock clock;
  LiveGloveSource source(profile, openSerialPort(device, 115200), LiveProtocol::kCyberGloveStream, clock);
  first->send(encodeCyberGloveRecord('S', rampValues(18, 40), 1));
  std::optional<GloveSample> sample;
  for (int i = 0; i < 20 && !sample; ++i) sample = source.next(std::chrono::milliseconds(20));
  ASSERT_TRUE(sample.has_value());

  first->closeMaster();  // unplugged
  for (int i = 0; i < 5; ++i) EXPECT_FALSE(source.next(std::chrono::milliseconds(20)).has_value());
  EXPECT_GE(source.counters().disconnects, 1);

  Pty second;  // plugged in again
  std::filesystem::remove(device);
  std::filesystem::create_symlink(second.name(), device);
  sample.reset();
  for (int i = 0; i < 100 && !sample; ++i) {
    sample = source.next(std::chrono::milliseconds(20));
    second.send(encodeCyberGloveRecord('S', rampValues(18, 60), 1));
  }
  ASSERT_TRUE(sample.has_value()) << "no sample after the glove came back";
  EXPECT_EQ(sample->raw[0], 60);
}

TEST(UdpEndpoint, ListensOnLoopbackUnlessToldAndNamesWhatIsWrong) {
  EXPECT_EQ(parseUdpEndpoint("udp:5005").address, "127.0.0.1") << "nobody else on the network by default";
  const UdpEndpoint every = parseUdpEndpoint("udp:0.0.0.0:5005,from=192.168.1.20");
  EXPECT_EQ(every.address, "0.0.0.0");
  EXPECT_EQ(every.port, 5005);
  EXPECT_EQ(every.from, "192.168.1.20");
  for (const char* bad : {"udp:0", "udp:70000", "udp:x", "udp:5005,form=1.2.3.4", "udp:5005,from="}) {
    EXPECT_THROW(parseUdpEndpoint(bad), std::invalid_argument) << bad;
  }
  try {
    openUdpPort(parseUdpEndpoint("udp:localhost:5005"));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("expected an IPv4 address in 'udp:localhost:5005', got 'localhost'"),
              std::string::npos)
        << e.what();
  }
}

// A sender filter: the glove named is heard; a datagram from 127.0.0.2 is dropped and counted.
TEST(LiveGloveSource, RefusesDatagramsFromASenderThatWasNotNamed) {
  const GloveProfile& profile = testing::profile("cyberglove-18");
  const int port = 48000 + static_cast<int>(::getpid() % 1000);
  SessionClock clock;
  LiveGloveSource source(
      profile, openUdpPort(parseUdpEndpoint("udp:0.0.0.0:" + std::to_string(port) + ",from=127.0.0.1")),
      LiveProtocol::kAscii, clock);
  const auto send = [port](const char* from, int first) {
    std::string line;
    for (int s = 0; s < 18; ++s) line += (s ? "," : "") + std::to_string(first + s);
    EXPECT_TRUE(hx::testing::sendUdpDatagram(port, line, from)) << from;
  };
  send("127.0.0.2", 500);  // another machine, as far as the filter knows
  send("127.0.0.1", 100);
  std::optional<GloveSample> sample;
  for (int i = 0; i < 20 && !sample; ++i) sample = source.next(std::chrono::milliseconds(50));
  ASSERT_TRUE(sample.has_value());
  EXPECT_EQ(sample->raw[0], 100) << "the sample of the sender named, not the other's";
  EXPECT_EQ(source.counters().refused, 1);
  EXPECT_NE(source.description().find("from 127.0.0.1"), std::string::npos) << source.description();
}

TEST(LiveGloveSource, ReadsAsciiLinesFromUdp) {
  const GloveProfile& profile = testing::profile("cyberglove-18");
  const int port = 47000 + static_cast<int>(::getpid() % 1000);
  SessionClock clock;
  LiveGloveSource source(profile, openUdpPort(parseUdpEndpoint("udp:" + std::to_string(port))),
                         LiveProtocol::kAscii, clock);
  std::string line;
  for (int s = 0; s < 18; ++s) line += (s ? "," : "") + std::to_string(100 + s);
  line += " S16";
  ASSERT_TRUE(hx::testing::sendUdpDatagram(port, line));
  std::optional<GloveSample> sample;
  for (int i = 0; i < 20 && !sample; ++i) sample = source.next(std::chrono::milliseconds(50));
  ASSERT_TRUE(sample.has_value());
  EXPECT_EQ(sample->raw[17], 117);
  EXPECT_TRUE(sample->contact[static_cast<int>(hand::Finger::kLittle)].value_or(false));
}

TEST(CsvGlove, RoundTripsSamples) {
  const GloveProfile& profile = testing::profile("paper-23");
  const hx::testing::TemporaryDirectory folder;
  SimulatedGlove glove(profile, defaultHand().model, {});
  std::vector<GloveSample> written;
  {
    CsvGloveWriter writer(folder / "rec.csv", profile);
    for (int i = 0; i < 50; ++i) {
      std::array<double, hand::kFingerCount> force{};
      force[1] = i > 25 ? 2.0 : 0.0;
      written.push_back(
          glove.sample(Timestamp::fromSeconds(i * 0.01), defaultHand().model.configuration("fist"), force));
      writer.write(written.back());
    }
    writer.close();
  }
  CsvGloveSource source(folder / "rec.csv", profile);
  for (const GloveSample& expected : written) {
    const auto sample = source.next(Duration::zero());
    ASSERT_TRUE(sample.has_value());
    EXPECT_EQ(sample->raw, expected.raw);
    EXPECT_NEAR(sample->time.seconds(), expected.time.seconds(), 1e-6);
    EXPECT_EQ(sample->contact[1], expected.contact[1]);
  }
  EXPECT_FALSE(source.next(Duration::zero()).has_value());
  EXPECT_TRUE(source.finished());
}

class CsvErrors : public ::testing::Test {
 protected:
  std::string messageFor(const std::string& text) {
    writeFileAtomically(folder_ / "bad.csv", text);
    try {
      CsvGloveSource source(folder_ / "bad.csv", testing::profile("cyberglove-18"));
      while (source.next(Duration::zero())) {
      }
    } catch (const FileError& e) {
      return e.what();
    }
    return "no error";
  }
  std::string header() const {
    std::string text = "time_s";
    for (const SensorSpec& sensor : testing::profile("cyberglove-18").sensors()) text += "," + sensor.name;
    return text;
  }
  std::string row(double time, const std::string& first = "100") const {
    std::string text = std::to_string(time) + "," + first;
    for (int s = 1; s < 18; ++s) text += ",100";
    return text;
  }
  hx::testing::TemporaryDirectory folder_;
};

TEST_F(CsvErrors, ABadNumberNamesTheLineAndTheColumn) {
  const std::string message = messageFor(header() + "\n" + row(0.0) + "\n" + row(0.01, "1O0") + "\n");
  EXPECT_NE(message.find("bad.csv:3: column 2: expected a number, got '1O0'"), std::string::npos) << message;
}

TEST_F(CsvErrors, AMissingSensorColumnIsNamed) {
  std::string text = header();
  text = text.substr(0, text.rfind(','));
  EXPECT_NE(messageFor(text + "\n").find("missing the column of the sensor 'wrist_abduction'"),
            std::string::npos);
}

TEST_F(CsvErrors, AnotherGlovesColumnIsNamed) {
  const std::string message = messageFor(header() + ",index_dij\n");
  EXPECT_NE(message.find("the column 'index_dij' is no sensor or switch"), std::string::npos) << message;
}

TEST_F(CsvErrors, TimeRunningBackwardsIsAnError) {
  const std::string message = messageFor(header() + "\n" + row(1.0) + "\n" + row(0.5) + "\n");
  EXPECT_NE(message.find("bad.csv:3: the time runs backwards"), std::string::npos) << message;
}

TEST_F(CsvErrors, AShortRowSaysHowManyCellsWereExpected) {
  const std::string message = messageFor(header() + "\n0.0,1,2\n");
  EXPECT_NE(message.find("bad.csv:2: expected 19 cells, got 3"), std::string::npos) << message;
}

TEST_F(CsvErrors, EmptyCellsReadAsNanAndArePassedOnForTheValidator) {
  writeFileAtomically(folder_ / "gaps.csv", header() + "\n" + row(0.0, "") + "\n");
  CsvGloveSource source(folder_ / "gaps.csv", testing::profile("cyberglove-18"));
  const auto sample = source.next(Duration::zero());
  ASSERT_TRUE(sample.has_value());
  EXPECT_TRUE(std::isnan(sample->raw[0]));
  int dropped = 0;
  EXPECT_THROW(readPoseRecording(folder_ / "gaps.csv", testing::profile("cyberglove-18"), "flat", &dropped),
               FileError);
  EXPECT_EQ(dropped, 1);
}

}  // namespace
}  // namespace hx::glove
