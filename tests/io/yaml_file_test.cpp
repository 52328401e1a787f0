// SPDX-License-Identifier: MIT
#include "io/yaml_file.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace hx::io {
namespace {

std::string messageOf(const std::function<void()>& read) {
  try {
    read();
  } catch (const FileError& e) {
    return e.what();
  }
  return "no error";
}

TEST(YamlFile, ReadsNumbersListsAndMaps) {
  const YamlNode root = parseYaml("radius_mm: 40\naxis: [0, 1, 0]\nname: band\nflag: true\n", "band.yaml");
  EXPECT_DOUBLE_EQ(root["radius_mm"].asDouble(), 40.0);
  EXPECT_TRUE(root["axis"].asVector3().isApprox(Vector3::UnitY()));
  EXPECT_EQ(root["name"].asString(), "band");
  EXPECT_TRUE(root["flag"].asBool());
  EXPECT_EQ(root.entries().size(), 4u);
  EXPECT_FALSE(root.find("missing").has_value());
}

TEST(YamlFile, AMissingKeyNamesTheFileTheLineAndTheKey) {
  const YamlNode root = parseYaml("band:\n  radius_mm: 40\n", "band.yaml");
  EXPECT_EQ(messageOf([&] { root["band"]["ring_spacing_mm"]; }),
            "band.yaml:2: band: missing the key 'ring_spacing_mm'");
}

TEST(YamlFile, AWrongValueSaysWhatWasExpectedAndWhatCame) {
  const YamlNode root = parseYaml("a: 1\nb: nan\nc: [1, 2]\nd: 7\n", "x.yaml");
  EXPECT_EQ(messageOf([&] { root["b"].asDouble(); }), "x.yaml:2: b: expected a finite number, got 'nan'");
  EXPECT_EQ(messageOf([&] { root["c"].asVector3(); }),
            "x.yaml:3: c: expected a list of 3 numbers, got a list of 2");
  EXPECT_EQ(messageOf([&] { root["d"].asDouble(0, 5); }),
            "x.yaml:4: d: expected a number from 0 to 5, got '7'");
  EXPECT_EQ(messageOf([&] { root["a"].asInteger(2, 3); }),
            "x.yaml:1: a: expected a whole number from 2 to 3, got '1'");
}

TEST(YamlFile, SyntaxErrorsNameTheLine) {
  EXPECT_EQ(messageOf([] { parseYaml("a: 1\nb: [1, 2\nc: 3\n", "broken.yaml"); }).rfind("broken.yaml:", 0),
            0u);
  try {
    parseYaml("a: 1\nb: [1, 2\nc: 3\n", "broken.yaml");
  } catch (const FileError& e) {
    ASSERT_TRUE(e.location().line.has_value());
    EXPECT_GE(*e.location().line, 2);
  }
}

TEST(YamlFile, AKeyTheReaderNeverAskedForIsNamedWithTheNearestItKnows) {
  const YamlNode root = parseYaml(
      "pace_mm_s: 25\nlines:\n  - {width_mm: 2, colour: black}\n  - {width_mm: 3, colour: red, widht_mm: "
      "4}\nnote: hi\n",
      "scenario.yaml");
  root["pace_mm_s"].asDouble();
  root.find("seed");  // asked for, though absent: a key the reader knows
  for (const YamlNode& line : root["lines"].elements()) {
    line["width_mm"].asDouble();
    line["colour"].asString();
  }
  EXPECT_EQ(messageOf([&] { root.rejectUnknownKeys(); }),
            "scenario.yaml:4: lines[1]: unknown key 'widht_mm' (did you mean 'width_mm'?)");
  const YamlNode typo = parseYaml("pace_mm_sec: 25\n", "circle.yaml");
  typo.find("pace_mm_s");
  typo.find("seed");
  EXPECT_EQ(messageOf([&] { typo.rejectUnknownKeys(); }),
            "circle.yaml:1: unknown key 'pace_mm_sec' (did you mean 'pace_mm_s'?)");
  const YamlNode far = parseYaml("seed: 1\ncolour: red\n", "x.yaml");
  far["seed"].asDouble();
  EXPECT_EQ(messageOf([&] { far.rejectUnknownKeys(); }),
            "x.yaml:2: unknown key 'colour'; expected one of seed");
  // A map read whole (entries()) has no unknown keys; nothing else asked is fine.
  const YamlNode whole = parseYaml("poses:\n  flat: {a: 1}\n  fist: {b: 2}\n", "y.yaml");
  for (const auto& [name, pose] : whole["poses"].entries()) pose.entries();
  EXPECT_NO_THROW(whole.rejectUnknownKeys());
}

TEST(YamlFile, AMissingFileIsAFileError) {
  EXPECT_THROW(loadYamlFile("/nonexistent/profile.yaml"), FileError);
}

}  // namespace
}  // namespace hx::io
