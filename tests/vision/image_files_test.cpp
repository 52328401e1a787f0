// SPDX-License-Identifier: MIT
// Image sequences as people have them: numbering from anywhere with gaps, globs sorted by
// number, list files, pairing by number, and a clear word for each kind of bad input.
#include "vision/image_files.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <fstream>

#include "core/error.h"
#include "support/temporary_directory.h"
#include "vision/frame_source.h"

namespace hx::vision {
namespace {

void writeImage(const std::filesystem::path& file) {
  cv::imwrite(file.string(), cv::Mat(24, 32, CV_8UC3, cv::Scalar(10, 20, 30)));
}

std::vector<long long> numbersOf(const ImageFiles& files) {
  std::vector<long long> numbers;
  for (const NumberedImage& image : files.images) numbers.push_back(image.number);
  return numbers;
}

template <typename Error, typename F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const Error& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(ImageFiles, APatternStartsAtItsFirstImageAndSkipsGaps) {
  const hx::testing::TemporaryDirectory folder;
  // As OpenCV ships its stereo photographs: left01 ... left14 without 10.
  for (int i = 1; i <= 14; ++i) {
    if (i == 10) continue;
    char name[32];
    std::snprintf(name, sizeof name, "left%02d.jpg", i);
    writeImage(folder / name);
  }
  writeImage(folder / "left7.jpg");     // not what %02d writes
  writeImage(folder / "left_b03.jpg");  // another sequence
  const ImageFiles files = findImages((folder / "left%02d.jpg").string());
  EXPECT_EQ(numbersOf(files), (std::vector<long long>{1, 2, 3, 4, 5, 6, 7, 8, 9, 11, 12, 13, 14}));
  EXPECT_EQ(files.gaps, 1);
  EXPECT_EQ(files.images[6].file.filename(), "left07.jpg");
  EXPECT_EQ(imageSpecKind((folder / "left%02d.jpg").string()), ImageSpecKind::kPattern);
}

TEST(ImageFiles, AGlobIsInTheOrderOfTheNumbersNotOfTheLetters) {
  const hx::testing::TemporaryDirectory folder;
  for (const char* name : {"left10.png", "left2.png", "left1.png", "right1.png"}) writeImage(folder / name);
  const ImageFiles files = findImages((folder / "left*.png").string());
  EXPECT_EQ(numbersOf(files), (std::vector<long long>{1, 2, 10}));
  EXPECT_EQ(files.images[2].file.filename(), "left10.png");
  EXPECT_EQ(files.gaps, 7);
}

TEST(ImageFiles, AListNamesImagesRelativeToItselfWithCommentsAndBlankLines) {
  const hx::testing::TemporaryDirectory folder;
  std::filesystem::create_directories(folder / "shots");
  for (const char* name : {"shots/img_0003_L.png", "shots/img_0005_L.png"}) writeImage(folder / name);
  {
    std::ofstream list(folder / "left.txt");
    list << "# the left camera\nshots/img_0005_L.png\n\n  shots/img_0003_L.png  \n";
  }
  const ImageFiles files = findImages((folder / "left.txt").string());
  EXPECT_EQ(numbersOf(files), (std::vector<long long>{3, 5}));
  EXPECT_EQ(files.gaps, 1);

  {
    std::ofstream list(folder / "broken.txt");
    list << "shots/img_0003_L.png\nshots/img_0004_L.png\n";
  }
  const std::string missing = errorOf<FileError>([&] { findImages((folder / "broken.txt").string()); });
  EXPECT_NE(missing.find("broken.txt:2:"), std::string::npos) << missing;
  EXPECT_NE(missing.find("img_0004_L.png' does not exist"), std::string::npos) << missing;
}

TEST(ImageFiles, LeftAndRightPairByNumberAndWhatDoesNotPairIsNamed) {
  const hx::testing::TemporaryDirectory folder;
  for (int i = 1; i <= 5; ++i) writeImage(folder / ("L" + std::to_string(i) + ".png"));
  for (int i = 2; i <= 6; ++i) writeImage(folder / ("R" + std::to_string(i) + ".png"));
  const PairedImages paired =
      pairImages(findImages((folder / "L*.png").string()), findImages((folder / "R*.png").string()));
  EXPECT_EQ(paired.complete, 4);
  EXPECT_EQ(paired.pairs.size(), 6u);
  EXPECT_NE(paired.summary.find("4 pairs numbered 2 to 5"), std::string::npos) << paired.summary;
  EXPECT_NE(paired.summary.find("left 1 has no right image"), std::string::npos) << paired.summary;
  EXPECT_NE(paired.summary.find("right 6 has no left image"), std::string::npos) << paired.summary;

  // Through the frame source: each frame is its number, timed from the first number.
  auto source = openImageSequence((folder / "L*.png").string(), (folder / "R%d.png").string(), 10.0);
  std::vector<long long> indices;
  while (auto frame = source->next()) {
    indices.push_back(frame->index);
    EXPECT_NEAR(frame->time.seconds(), (frame->index - 1) / 10.0, 1e-9);
  }
  EXPECT_EQ(indices, (std::vector<long long>{2, 3, 4, 5}));
  EXPECT_EQ(source->counters().dropped, 2);
  EXPECT_NE(source->description().find("left 1 has no right image"), std::string::npos);
}

TEST(ImageFiles, SidesThatShareNoNumberAreRefusedWithBothRanges) {
  const hx::testing::TemporaryDirectory folder;
  for (int i = 1; i <= 3; ++i) writeImage(folder / ("left" + std::to_string(i) + ".png"));
  for (int i = 101; i <= 103; ++i) writeImage(folder / ("right" + std::to_string(i) + ".png"));
  const std::string message = errorOf<std::invalid_argument>(
      [&] { openImageSequence((folder / "left*.png").string(), (folder / "right*.png").string()); });
  EXPECT_NE(message.find("do not pair by number"), std::string::npos) << message;
  EXPECT_NE(message.find("numbered 1 to 3"), std::string::npos) << message;
  EXPECT_NE(message.find("101 to 103"), std::string::npos) << message;
}

TEST(ImageFiles, BadSpecsSayWhatWasWrong) {
  const hx::testing::TemporaryDirectory folder;
  const std::string nothing =
      errorOf<std::invalid_argument>([&] { findImages((folder / "left*.jpg").string()); });
  EXPECT_NE(nothing.find("no image matches the glob"), std::string::npos) << nothing;
  EXPECT_NE(nothing.find(folder.path().filename().string()), std::string::npos)
      << "names the folder: " << nothing;

  writeImage(folder / "left1.png");
  writeImage(folder / "left01.png");
  const std::string twice = errorOf<FileError>([&] { findImages((folder / "left*.png").string()); });
  EXPECT_NE(twice.find("has the number 1"), std::string::npos) << twice;

  writeImage(folder / "cover.png");
  const std::string unnumbered = errorOf<FileError>([&] { findImages((folder / "c*.png").string()); });
  EXPECT_NE(unnumbered.find("no number in its name"), std::string::npos) << unnumbered;

  EXPECT_NE(errorOf<std::invalid_argument>([&] { findImages("video.avi"); }).find("printf pattern"),
            std::string::npos);
  EXPECT_NE(errorOf<std::invalid_argument>([&] {
              findImages((folder / "L_%04d.png").string());
            }).find("no image matches the pattern"),
            std::string::npos);
  EXPECT_NE(
      errorOf<std::invalid_argument>([] { findImages("/no/such/folder/L_%04d.png"); }).find("no folder"),
      std::string::npos);
}

}  // namespace
}  // namespace hx::vision
