// SPDX-License-Identifier: MIT
#include "vision/band_spec.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/atomic_file.h"
#include "core/error.h"
#include "support/replaced_text.h"
#include "support/temporary_directory.h"
#include "vision/colour_learning.h"
#include "vision_test_support.h"

namespace hx::vision {
namespace {

TEST(BandSpec, TheShippedBandHasTwelveRedMarkersAndTheGreenOneAtZero) {
  const BandSpec& spec = testing::shippedBand();
  EXPECT_EQ(spec.redMarkers().size(), 12u);
  const BandMarker green = spec.greenMarker();
  EXPECT_TRUE(green.p_band.isApprox(Vector3(0.0, 0.04, 0.0)));
  EXPECT_TRUE(bandSpecProblems(spec).empty());
}

TEST(BandSpec, TheGreensClosestRedIsOnRingBAndTheNextTwoAreItsRingANeighbours) {
  const BandSpec& spec = testing::shippedBand();
  std::vector<BandMarker> red = spec.redMarkers();
  const Vector3 green = spec.greenMarker().p_band;
  std::sort(red.begin(), red.end(), [&](const BandMarker& a, const BandMarker& b) {
    return (a.p_band - green).norm() < (b.p_band - green).norm();
  });
  EXPECT_EQ(red[0].ring, 'b');
  EXPECT_EQ(red[1].ring, 'a');
  EXPECT_EQ(red[2].ring, 'a');
  EXPECT_NEAR(std::abs(red[1].angle_rad - red[2].angle_rad), 5.235987755982988, 1e-9)
      << "at +-30 deg (330 and 30)";
}

class BadBand : public ::testing::Test {
 protected:
  std::string messageFor(const std::string& from, const std::string& to) {
    const std::string good = readFile(std::filesystem::path(HX_SOURCE_DIR) / "models/wristband/band.yaml");
    writeFileAtomically(folder_ / "band.yaml", hx::testing::replacedText(good, from, to));
    try {
      readBandSpec(folder_ / "band.yaml");
    } catch (const FileError& e) {
      return e.what();
    }
    return "no error";
  }
  hx::testing::TemporaryDirectory folder_;
};

TEST_F(BadBand, ARingSpacingThatBreaksTheInitializationIsAContradiction) {
  const std::string message = messageFor("ring_spacing_mm: 18", "ring_spacing_mm: 30");
  EXPECT_NE(message.find("contradicts itself"), std::string::npos) << message;
  EXPECT_NE(message.find("2nd and 3rd closest"), std::string::npos) << message;
}

TEST_F(BadBand, OverlappingMarkersAreAContradiction) {
  EXPECT_NE(messageFor("marker_size_mm: 10", "marker_size_mm: 25").find("overlap"), std::string::npos);
}

TEST_F(BadBand, AGreenMarkerNotAtZeroIsRejected) {
  EXPECT_NE(messageFor("green: { ring: a, deg: 0 }", "green: { ring: a, deg: 15 }").find("expected 0"),
            std::string::npos);
}

TEST_F(BadBand, AMisspeltKeyIsNamedWithTheKeyMeant) {
  const std::string message = messageFor("band_width_mm", "band_widht_mm");
  EXPECT_NE(message.find("band.yaml:"), std::string::npos) << message;
  EXPECT_NE(message.find("unknown key 'band_widht_mm' (did you mean 'band_width_mm'?)"), std::string::npos)
      << message;
}

TEST_F(BadBand, AMissingKeyIsNamedWithItsLine) {
  const std::string message = messageFor("radius_mm: 40", "radius: 40");
  EXPECT_NE(message.find("missing the key 'radius_mm'"), std::string::npos) << message;
}

// A colours file as hx band learn-colours writes it reads back to the colours it holds; colours
// that contradict the band spec, or a file that is not one, are named with their line.
using testing::shippedBand;

class BandColoursFile : public ::testing::Test {
 protected:
  std::filesystem::path written() {
    LearnedColours learned;
    learned.found = true;
    learned.colours = shippedBand().colours;
    learned.colours.yellow.hue_deg = 41.7;
    learned.colours.yellow.s_min = 171;
    learned.correction = cv::Vec3d(2.46, 1.43, 1.0);
    writeBandColours(folder_ / "colours.yaml", learned, "pair 0 of \"L.png\" and R.png");
    return folder_ / "colours.yaml";
  }
  std::string messageFor(const std::string& from, const std::string& to) {
    const std::filesystem::path file = written();
    writeFileAtomically(file, hx::testing::replacedText(readFile(file), from, to));
    try {
      readBandColours(file, shippedBand());
    } catch (const FileError& e) {
      return e.what();
    }
    return "no error";
  }
  hx::testing::TemporaryDirectory folder_;
};

TEST_F(BandColoursFile, ReadsBackWhatWasWritten) {
  const BandColours read = readBandColours(written(), shippedBand());
  EXPECT_DOUBLE_EQ(read.yellow.hue_deg, 41.7);
  EXPECT_EQ(read.yellow.s_min, 171);
  EXPECT_EQ(read.red.hue_deg, shippedBand().colours.red.hue_deg);
  EXPECT_EQ(read.green.v_min, shippedBand().colours.green.v_min);
}

TEST_F(BandColoursFile, HueRangesThatMeetContradictTheSpec) {
  const std::string message =
      messageFor("hue_deg: 41.7, hue_tolerance_deg: 14.0", "hue_deg: 20.0, hue_tolerance_deg: 14.0");
  EXPECT_NE(message.find("colours.yaml:"), std::string::npos) << message;
  EXPECT_NE(message.find("contradict the band spec: the yellow and red hue ranges meet"), std::string::npos)
      << message;
  EXPECT_NE(message.find("hx band learn-colours"), std::string::npos) << message;
}

TEST_F(BandColoursFile, AnotherBandsColoursContradictTheSpec) {
  const std::string message = messageFor("hue_deg: 130.0", "hue_deg: 220.0");
  EXPECT_NE(message.find("the green hue is further than 60 degrees"), std::string::npos) << message;
}

TEST_F(BandColoursFile, ABandSpecIsNotAColoursFile) {
  const std::string message = messageFor("haptic-explorer-band-colours 1", "haptic-explorer-band 1");
  EXPECT_NE(message.find("expected 'haptic-explorer-band-colours 1'"), std::string::npos) << message;
}

}  // namespace
}  // namespace hx::vision
