// SPDX-License-Identifier: MIT
// The roi frames' image format: every image comes back bit for bit, noise costs what it carries,
// and bytes that are not such an image are named as such.
#include "record/frame_codec.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <stdexcept>
#include <string>

namespace hx::record {
namespace {

cv::Mat noisyGradient(int width, int height, double noise_sd, std::uint64_t seed) {
  cv::Mat image(height, width, CV_8UC3);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) image.at<cv::Vec3b>(y, x) = cv::Vec3b(x % 256, y % 256, (x + y) % 256);
  }
  cv::Mat noise(height, width, CV_16SC3);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, noise_sd);
  cv::Mat sum;
  cv::add(image, noise, sum, cv::noArray(), CV_8UC3);
  return sum;
}

TEST(FrameCodec, EveryImageComesBackBitForBit) {
  const cv::Mat saturated(7, 5, CV_8UC3, cv::Scalar(255, 0, 255));
  const cv::Mat random = [] {
    cv::Mat m(33, 61, CV_8UC3);
    cv::randu(m, 0, 256);
    return m;
  }();
  const cv::Mat noisy = noisyGradient(320, 240, 6.0, 3);
  const cv::Mat region = noisy(cv::Rect(17, 9, 101, 77));  // not continuous in memory
  ASSERT_FALSE(region.isContinuous());
  for (const cv::Mat* image : {&saturated, &random, &noisy, &region}) {
    const std::vector<unsigned char> bytes = encodeFrameImage(*image);
    ASSERT_TRUE(isFrameImage(bytes));
    const cv::Mat back = decodeFrameImage(bytes);
    ASSERT_EQ(back.size(), image->size());
    ASSERT_EQ(back.type(), CV_8UC3);
    EXPECT_EQ(cv::norm(back, *image, cv::NORM_INF), 0.0);
  }
  const cv::Mat one_pixel(1, 1, CV_8UC3, cv::Scalar(1, 2, 3));
  EXPECT_EQ(cv::norm(decodeFrameImage(encodeFrameImage(one_pixel)), one_pixel, cv::NORM_INF), 0.0);
}

TEST(FrameCodec, NoiseCostsAboutWhatItCarriesAndAFlatImageAlmostNothing) {
  // Gaussian noise of sd 6 carries log2(6 sqrt(2 pi e)) = 4.63 bits a byte, which no lossless
  // coder gets below; predicted from the mean of two noisy neighbours, the residual's sd is
  // sqrt(1.5) times that, 4.92 bits, and the coder should come within a few percent of it.
  const cv::Mat noisy = noisyGradient(320, 240, 6.0, 5);
  const double raw = static_cast<double>(noisy.total() * 3);
  const double bits_per_byte = 8.0 * static_cast<double>(encodeFrameImage(noisy).size()) / raw;
  EXPECT_GT(bits_per_byte, 4.63);
  EXPECT_LT(bits_per_byte, 4.92 * 1.05);
  const cv::Mat flat(240, 320, CV_8UC3, cv::Scalar(40, 90, 200));
  EXPECT_LT(static_cast<double>(encodeFrameImage(flat).size()), raw / 100.0);
}

TEST(FrameCodec, BytesThatAreNotSuchAnImageAreNamed) {
  const std::vector<unsigned char> bytes = encodeFrameImage(noisyGradient(64, 48, 3.0, 7));
  const auto message = [](const std::vector<unsigned char>& b) {
    try {
      decodeFrameImage(b);
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  std::vector<unsigned char> png_like = bytes;
  png_like[0] = 0x89;
  EXPECT_FALSE(isFrameImage(png_like));
  EXPECT_NE(message(png_like).find("expected an image beginning 'HXZ1'"), std::string::npos);

  std::vector<unsigned char> torn(bytes.begin(), bytes.begin() + static_cast<long>(bytes.size() / 2));
  EXPECT_NE(message(torn).find("torn"), std::string::npos) << message(torn);

  std::vector<unsigned char> resized = bytes;
  resized[4] = 65;  // the width says 65 where the data holds 64
  EXPECT_NE(message(resized).find("expected 9360 bytes of 65 x 48 pixels"), std::string::npos)
      << message(resized);

  std::vector<unsigned char> huge = bytes;
  huge[7] = 0x7f;
  EXPECT_NE(message(huge).find("1 to 32768 pixels a side"), std::string::npos) << message(huge);
  EXPECT_THROW(encodeFrameImage(cv::Mat(4, 4, CV_8UC1)), std::invalid_argument);
}

}  // namespace
}  // namespace hx::record
