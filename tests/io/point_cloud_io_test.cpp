// SPDX-License-Identifier: MIT
#include "io/point_cloud_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <random>

#include "core/atomic_file.h"
#include "core/error.h"
#include "support/temporary_directory.h"

namespace hx::io {
namespace {

PointCloud randomCloud(int n) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(-0.2, 0.2);
  PointCloud cloud;
  for (int i = 0; i < n; ++i) {
    cloud.positions.emplace_back(unit(rng), unit(rng), unit(rng) + 0.3);
    cloud.scalars["finger"].push_back(i % 5);
    cloud.scalars["time_s"].push_back(i * 0.01);
  }
  return cloud;
}

std::string messageOf(const std::filesystem::path& file) {
  try {
    readPointCloud(file);
  } catch (const FileError& e) {
    return e.what();
  }
  return "no error";
}

TEST(PointCloudFiles, BinaryPlyAndPcdRoundTripExactly) {
  const hx::testing::TemporaryDirectory folder;
  const PointCloud cloud = randomCloud(500);
  for (const char* name : {"cloud.ply", "cloud.pcd"}) {
    writePointCloud(cloud, folder / name);
    const PointCloud back = readPointCloud(folder / name);
    ASSERT_EQ(back.size(), cloud.size()) << name;
    EXPECT_EQ(back.scalars.at("finger"), cloud.scalars.at("finger")) << name;
    for (std::size_t i = 0; i < cloud.size(); ++i)
      EXPECT_LT((back.positions[i] - cloud.positions[i]).norm(), 1e-15) << name;
    // Written again, the bytes are the same.
    writePointCloud(back, folder / (std::string("again-") + name));
    EXPECT_EQ(readFile(folder / name), readFile(folder / (std::string("again-") + name))) << name;
  }
}

TEST(PointCloudFiles, CompressedPcdRoundTripsExactlyAndShrinksARegularCloud) {
  const hx::testing::TemporaryDirectory folder;
  const PointCloud cloud = randomCloud(500);
  writePointCloud(cloud, folder / "compressed.pcd", {.compressed = true});
  EXPECT_NE(readFile(folder / "compressed.pcd").find("\nDATA binary_compressed\n"), std::string::npos);
  const PointCloud back = readPointCloud(folder / "compressed.pcd");
  ASSERT_EQ(back.size(), cloud.size());
  EXPECT_EQ(back.scalars.at("finger"), cloud.scalars.at("finger"));
  EXPECT_EQ(back.scalars.at("time_s"), cloud.scalars.at("time_s"));
  // Exact in millimetres, as the binary files: metres differ by the rounding of the conversion.
  for (std::size_t i = 0; i < cloud.size(); ++i)
    EXPECT_LT((back.positions[i] - cloud.positions[i]).norm(), 1e-15) << i;
  // A traced line (contacts on a plane, fingers and times in steps) is what compression is for.
  PointCloud line;
  for (int i = 0; i < 2000; ++i) {
    const int millimetre = i / 10;  // ten contacts a millimetre
    line.positions.emplace_back(0.001 * millimetre, 0.05, 0.0);
    line.scalars["finger"].push_back(1);
  }
  writePointCloud(line, folder / "line.pcd");
  writePointCloud(line, folder / "line-compressed.pcd", {.compressed = true});
  EXPECT_LT(readFile(folder / "line-compressed.pcd").size(), readFile(folder / "line.pcd").size() / 4);
  const PointCloud line_back = readPointCloud(folder / "line-compressed.pcd");
  ASSERT_EQ(line_back.size(), line.size());
  for (std::size_t i = 0; i < line.size(); ++i)
    EXPECT_LT((line_back.positions[i] - line.positions[i]).norm(), 1e-15);
  EXPECT_THROW(writePointCloud(line, folder / "line.ply", {.compressed = true}), std::invalid_argument);
  EXPECT_THROW(writePointCloud(line, folder / "line.pcd", {.ascii = true, .compressed = true}),
               std::invalid_argument);
}

TEST(PointCloudFiles, AsciiFormatsRoundTripToTheNanometre) {
  const hx::testing::TemporaryDirectory folder;
  const PointCloud cloud = randomCloud(50);
  for (const char* name : {"a.ply", "a.pcd", "a.xyz", "a.csv"}) {
    writePointCloud(cloud, folder / name, {.ascii = true});
    const PointCloud back = readPointCloud(folder / name);
    ASSERT_EQ(back.size(), cloud.size()) << name;
    for (std::size_t i = 0; i < cloud.size(); ++i)
      EXPECT_LT((back.positions[i] - cloud.positions[i]).norm(), 1e-9) << name;
  }
  EXPECT_EQ(readFile(folder / "a.ply").rfind("ply\nformat ascii 1.0\ncomment Haptic Explorer", 0), 0u);
  EXPECT_NE(readFile(folder / "a.csv").find("x_mm,y_mm,z_mm,finger,time_s\n"), std::string::npos)
      << "units in the header";
}

TEST(PointCloudFiles, NonFinitePointsAreNeverWrittenAndAnEmptyCloudIsAnError) {
  const hx::testing::TemporaryDirectory folder;
  PointCloud cloud = randomCloud(3);
  cloud.positions[1].x() = std::nan("");
  writePointCloud(cloud, folder / "c.ply");
  EXPECT_EQ(readPointCloud(folder / "c.ply").size(), 2u);
  PointCloud empty;
  EXPECT_THROW(writePointCloud(empty, folder / "empty.ply"), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(folder / "empty.ply"));
}

// A depth camera's organized cloud: 3 x 2 pixels, two without depth (NaN), as PCL writes it.
TEST(PointCloudFiles, PointsWithoutCoordinatesAreLeftOutAndCounted) {
  const hx::testing::TemporaryDirectory folder;
  writeFileAtomically(folder / "depth.pcd",
                      "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z intensity\n"
                      "SIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\nWIDTH 3\nHEIGHT 2\n"
                      "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 6\nDATA ascii\n"
                      "1 2 3 10\nnan nan nan 11\n4 5 6 12\n7 8 9 13\nnan nan nan 14\n1 5 9 15\n");
  CloudReadReport report;
  const PointCloud cloud = readPointCloud(folder / "depth.pcd", &report);
  ASSERT_EQ(cloud.size(), 4u);
  EXPECT_EQ(report.points_in_file, 6u);
  EXPECT_EQ(report.without_coordinates, 2u);
  EXPECT_EQ(report.summary(), "4 of 6 points kept: 2 had no coordinates");
  EXPECT_EQ(cloud.scalars.at("intensity"), (std::vector<double>{10, 12, 13, 15}))
      << "scalars stay with their points";
  EXPECT_LT((cloud.positions[1] - Vector3(0.004, 0.005, 0.006)).norm(), 1e-12);
  for (const Vector3& p : cloud.positions) EXPECT_TRUE(p.allFinite());

  // The same in a PLY with an infinite coordinate; a file with every point kept says nothing.
  writeFileAtomically(folder / "holes.ply",
                      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                      "property float z\nend_header\n1 2 3\ninf 0 0\n4 5 6\n");
  CloudReadReport ply_report;
  EXPECT_EQ(readPointCloud(folder / "holes.ply", &ply_report).size(), 2u);
  EXPECT_EQ(ply_report.summary(), "2 of 3 points kept: 1 had no coordinates");
  writePointCloud(cloud, folder / "kept.ply");
  CloudReadReport kept_report;
  EXPECT_EQ(readPointCloud(folder / "kept.ply", &kept_report).size(), 4u);
  EXPECT_TRUE(kept_report.summary().empty());
}

TEST(PointCloudFiles, ReadsWhatOtherToolsWrite) {
  // A float PLY with colours and a face element, as MeshLab and CloudCompare write them.
  const hx::testing::TemporaryDirectory folder;
  std::string ply =
      "ply\nformat binary_little_endian 1.0\ncomment made elsewhere\nelement vertex 2\nproperty float "
      "x\nproperty float y\n"
      "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nelement face 0\n"
      "property list uchar int vertex_indices\nend_header\n";
  for (const float v : {1.0f, 2.0f, 3.0f}) ply.append(reinterpret_cast<const char*>(&v), 4);
  ply += std::string("\x0a\x14\x1e", 3);
  for (const float v : {4.0f, 5.0f, 6.0f}) ply.append(reinterpret_cast<const char*>(&v), 4);
  ply += std::string("\x01\x02\x03", 3);
  writeFileAtomically(folder / "other.ply", ply);
  const PointCloud cloud = readPointCloud(folder / "other.ply");
  ASSERT_EQ(cloud.size(), 2u);
  EXPECT_NEAR(cloud.positions[1].z(), 0.006, 1e-12);
  EXPECT_EQ(cloud.scalars.at("red")[0], 10.0);
  // PCL's ASCII PCD with float fields.
  writeFileAtomically(folder / "pcl.pcd",
                      "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 "
                      "4\nTYPE F F F\nCOUNT 1 1 1\n"
                      "WIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n1 2 3\n4 5 6\n");
  EXPECT_EQ(readPointCloud(folder / "pcl.pcd").size(), 2u);
}

TEST(PointCloudFiles, MalformedFilesNameTheLineOrByteAndWhatWasExpected) {
  const hx::testing::TemporaryDirectory folder;
  writePointCloud(randomCloud(10), folder / "good.ply");
  const std::string good = readFile(folder / "good.ply");
  writeFileAtomically(folder / "truncated.ply", good.substr(0, good.size() - 20));
  EXPECT_NE(messageOf(folder / "truncated.ply").find("byte"), std::string::npos);
  EXPECT_NE(messageOf(folder / "truncated.ply").find("the file ends inside the vertex data"),
            std::string::npos);

  std::string absurd = good;
  absurd.replace(absurd.find("element vertex 10"), 17, "element vertex 999999999999");
  writeFileAtomically(folder / "absurd.ply", absurd);
  EXPECT_NE(messageOf(folder / "absurd.ply").find("the file ends inside the vertex data"), std::string::npos)
      << messageOf(folder / "absurd.ply");

  writeFileAtomically(folder / "noxyz.ply",
                      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float u\nend_header\n1\n");
  EXPECT_NE(messageOf(folder / "noxyz.ply").find("expected vertex properties x, y and z"), std::string::npos);

  writeFileAtomically(folder / "bad.ply",
                      "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
                      "property float z\nend_header\n1 2 3\n4 five 6\n");
  EXPECT_NE(messageOf(folder / "bad.ply").find("bad.ply:9: expected a number, got 'five'"), std::string::npos)
      << messageOf(folder / "bad.ply");

  writeFileAtomically(folder / "notply.ply", "hello\n");
  EXPECT_NE(messageOf(folder / "notply.ply").find("notply.ply:1: expected 'ply'"), std::string::npos);

  const std::string compressed_header =
      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nHEIGHT 1\nPOINTS 1\n"
      "DATA binary_compressed\n";
  writeFileAtomically(folder / "no-sizes.pcd", compressed_header);
  EXPECT_NE(messageOf(folder / "no-sizes.pcd")
                .find("no-sizes.pcd: byte " + std::to_string(compressed_header.size()) +
                      ": expected the compressed and uncompressed sizes"),
            std::string::npos)
      << messageOf(folder / "no-sizes.pcd");
  const auto sizes = [](std::uint32_t compressed, std::uint32_t uncompressed) {
    std::string bytes(8, '\0');
    std::memcpy(bytes.data(), &compressed, 4);
    std::memcpy(bytes.data() + 4, &uncompressed, 4);
    return bytes;
  };
  writeFileAtomically(folder / "cut.pcd", compressed_header + sizes(40, 12) + "abc");
  EXPECT_NE(messageOf(folder / "cut.pcd").find("the compressed data should be 40 bytes, but the file has 3"),
            std::string::npos)
      << messageOf(folder / "cut.pcd");
  writeFileAtomically(folder / "wrong-size.pcd", compressed_header + sizes(3, 16) + "abc");
  EXPECT_NE(
      messageOf(folder / "wrong-size.pcd").find("the uncompressed size is 16 bytes, but 1 points of 12"),
      std::string::npos)
      << messageOf(folder / "wrong-size.pcd");
  // A back reference before the start of the output: not LZF of 12 bytes.
  writeFileAtomically(folder / "damaged.pcd",
                      compressed_header + sizes(3, 12) + std::string("\xe0\xff\x00", 3));
  EXPECT_NE(messageOf(folder / "damaged.pcd").find("does not decompress to the 12 bytes"), std::string::npos)
      << messageOf(folder / "damaged.pcd");

  // Found by fuzz-pcd: a COUNT line shorter than FIELDS was read past its end.
  writeFileAtomically(folder / "short-count.pcd",
                      "VERSION 0.7\nFIELDS x y z\nSIZE 8 8 8\nTYPE F F F\nCOUNT 2 1\nWIDTH 1\n"
                      "HEIGHT 1\nPOINTS 1\nDATA ascii\n1 2 3\n");
  EXPECT_NE(messageOf(folder / "short-count.pcd")
                .find("expected FIELDS, SIZE, TYPE (and COUNT) lines of the same length"),
            std::string::npos)
      << messageOf(folder / "short-count.pcd");
  // Found by fuzz-pcd: a COUNT of billions made a property per value, out of memory.
  writeFileAtomically(folder / "huge-count.pcd",
                      "VERSION 0.7\nFIELDS x y z\nSIZE 8 8 8\nTYPE F F F\nCOUNT 6666666661 1 1\nWIDTH 1\n"
                      "HEIGHT 1\nPOINTS 1\nDATA ascii\n1 2 3\n");
  EXPECT_NE(messageOf(folder / "huge-count.pcd")
                .find("huge-count.pcd:5: COUNT of 'x' is 6666666661; expected 1 to 4096 values per field"),
            std::string::npos)
      << messageOf(folder / "huge-count.pcd");
}

TEST(PointCloudFiles, PclToolsConvertOurFiles) {
  if (std::system("command -v pcl_ply2pcd > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "pcl-tools is not installed";
  const hx::testing::TemporaryDirectory folder;
  writePointCloud(randomCloud(100), folder / "ours.ply");
  const std::string command = "pcl_ply2pcd " + (folder / "ours.ply").string() + " " +
                              (folder / "pcl.pcd").string() + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0);
  EXPECT_EQ(readPointCloud(folder / "pcl.pcd").size(), 100u);

  // PCL's binary_compressed, written by PCL from its own binary file, and ours read by PCL.
  const auto convert = [&](const std::string& in, const std::string& out, int data) {
    const std::string line = "pcl_convert_pcd_ascii_binary " + (folder / in).string() + " " +
                             (folder / out).string() + " " + std::to_string(data) + " > /dev/null 2>&1";
    return std::system(line.c_str());
  };
  ASSERT_EQ(convert("pcl.pcd", "pcl-compressed.pcd", 2), 0);
  EXPECT_NE(readFile(folder / "pcl-compressed.pcd").find("DATA binary_compressed"), std::string::npos);
  const PointCloud from_pcl = readPointCloud(folder / "pcl-compressed.pcd");
  const PointCloud original = randomCloud(100);
  ASSERT_EQ(from_pcl.size(), 100u);
  for (std::size_t i = 0; i < from_pcl.size(); ++i)
    EXPECT_LT((from_pcl.positions[i] - original.positions[i]).norm(), 1e-7) << "float precision, point " << i;
  writePointCloud(original, folder / "ours-compressed.pcd", {.compressed = true});
  ASSERT_EQ(convert("ours-compressed.pcd", "ours-by-pcl.pcd", 0), 0);
  const PointCloud through_pcl = readPointCloud(folder / "ours-by-pcl.pcd");
  ASSERT_EQ(through_pcl.size(), 100u);
  EXPECT_EQ(through_pcl.scalars.at("finger"), original.scalars.at("finger"));
  for (std::size_t i = 0; i < through_pcl.size(); ++i)
    EXPECT_LT((through_pcl.positions[i] - original.positions[i]).norm(), 1e-6)
        << "PCL's ASCII precision, point " << i;

  // An organized depth image with holes, compressed by PCL: the holes are left out and counted.
  writeFileAtomically(folder / "depth.pcd",
                      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 2\n"
                      "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 6\nDATA ascii\n1 2 3\nnan nan nan\n4 5 6\n7 8 9\n"
                      "nan nan nan\n10 11 12\n");
  ASSERT_EQ(convert("depth.pcd", "depth-compressed.pcd", 2), 0);
  CloudReadReport report;
  EXPECT_EQ(readPointCloud(folder / "depth-compressed.pcd", &report).size(), 4u);
  EXPECT_EQ(report.summary(), "4 of 6 points kept: 2 had no coordinates");
}

}  // namespace
}  // namespace hx::io
