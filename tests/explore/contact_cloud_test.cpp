// SPDX-License-Identifier: MIT
#include "explore/contact_cloud.h"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/units.h"
#include "io/point_cloud_io.h"
#include "support/temporary_directory.h"

namespace hx::explore {
namespace {

// Points on the plane z = 0.01 with a known scatter, every third one by the thumb.
ContactCloud planarCloud(int count, double sd_m) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, sd_m);
  std::uniform_real_distribution<double> spread(-0.1, 0.1);
  ContactCloud cloud;
  for (int i = 0; i < count; ++i) {
    cloud.append({Vector3(spread(rng), spread(rng), 0.01 + noise(rng)), i % 3 == 0 ? 0 : 1, 0.1 * i, 0.9});
  }
  return cloud;
}

TEST(ContactCloud, DeletionsAreUndoneExactly) {
  ContactCloud cloud = planarCloud(100, 0.002);
  const PointCloud before = cloud.exportCloud();
  const std::vector<std::size_t> removed = cloud.remove({3, 5, 5, 99, 1000});
  EXPECT_EQ(removed, (std::vector<std::size_t>{3, 5, 99}))
      << "a repeated or unknown index is not deleted twice";
  EXPECT_EQ(cloud.keptCount(), 97u);
  EXPECT_EQ(cloud.size(), 100u) << "indices stay valid";
  EXPECT_TRUE(cloud.isDeleted(5));
  EXPECT_EQ(cloud.exportCloud().size(), 97u);
  EXPECT_TRUE(cloud.remove({3}).empty()) << "already deleted";
  cloud.restore(removed);
  const PointCloud after = cloud.exportCloud();
  ASSERT_EQ(after.size(), before.size());
  for (std::size_t i = 0; i < after.size(); ++i) EXPECT_EQ(after.positions[i], before.positions[i]);
  EXPECT_EQ(after.scalars, before.scalars);
}

TEST(ContactCloud, TheExportCarriesTheAttributesAndTheFitOfTheKeptPoints) {
  ContactCloud cloud = planarCloud(400, 0.002);
  // An outlier far above the plane: deleting it must bring sigma back to the scatter.
  cloud.append({Vector3(0.0, 0.0, 0.2), 1, 99.0, 0.5});
  const PointCloud with_outlier = cloud.exportCloud();
  cloud.remove({400});
  const PointCloud exported = cloud.exportCloud();
  ASSERT_EQ(exported.size(), 400u);
  for (const char* name : {"finger", "time_s", "quality", "signed_distance_mm"}) {
    ASSERT_TRUE(exported.scalars.count(name)) << name;
    EXPECT_EQ(exported.scalars.at(name).size(), 400u) << name;
  }
  double sum_squares = 0.0;
  for (double d : exported.scalars.at("signed_distance_mm")) sum_squares += d * d;
  EXPECT_NEAR(std::sqrt(sum_squares / 400.0), 2.0, 0.25) << "sigma of the kept points, in mm";
  double max_with_outlier = 0.0;
  for (double d : with_outlier.scalars.at("signed_distance_mm"))
    max_with_outlier = std::max(max_with_outlier, d);
  EXPECT_GT(max_with_outlier, 150.0);
  EXPECT_EQ(exported.scalars.at("finger")[0], 0.0);
  EXPECT_EQ(exported.scalars.at("finger")[1], 1.0);
  EXPECT_FALSE(exported.scalars.count("truth_error_mm")) << "no truth given";
  const PointCloud with_truth = cloud.exportCloud({{Vector3(-1, 0, 0.01), Vector3(1, 0, 0.01)}});
  ASSERT_TRUE(with_truth.scalars.count("truth_error_mm"));
}

TEST(ContactCloud, AFileWithoutAttributesKeepsOnlyWhatItSays) {
  PointCloud file;
  file.positions = {Vector3(0, 0, 0), Vector3(0.1, 0, 0), Vector3(0, 0.1, 0)};
  file.scalars["finger"] = {1, 7, -1};  // out of range: unknown
  const ContactCloud cloud = ContactCloud::fromPointCloud(file);
  ASSERT_EQ(cloud.size(), 3u);
  EXPECT_EQ(cloud.point(0).finger, 1);
  EXPECT_EQ(cloud.point(1).finger, -1);
  EXPECT_EQ(cloud.point(2).finger, -1);
  EXPECT_TRUE(std::isnan(cloud.point(0).time_s));
  const PointCloud exported = cloud.exportCloud();
  EXPECT_TRUE(exported.scalars.count("finger"));
  EXPECT_FALSE(exported.scalars.count("time_s")) << "no time is invented";
  EXPECT_FALSE(exported.scalars.count("quality"));
}

TEST(ContactCloud, CovariancesGoIntoTheFilesAndComeBackAsTheyWere) {
  ContactCloud cloud;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal(0.0, 0.002);
  for (int i = 0; i < 20; ++i) {
    Eigen::Matrix3d root;
    for (int k = 0; k < 9; ++k) root(k / 3, k % 3) = normal(rng);
    cloud.append({Vector3(0.01 * i, 0.02, 0.03), i % 5, 0.1 * i, 0.9, root * root.transpose()});
  }
  const PointCloud exported = cloud.exportCloud();
  for (const char* name :
       {"cov_xx_mm2", "cov_xy_mm2", "cov_xz_mm2", "cov_yy_mm2", "cov_yz_mm2", "cov_zz_mm2", "sd_max_mm"})
    ASSERT_TRUE(exported.scalars.count(name)) << name;
  // The largest axis's sd, in mm, is what the covariance says along its longest direction.
  const Eigen::SelfAdjointEigenSolver<Matrix3> first(*cloud.point(0).covariance);
  EXPECT_NEAR(exported.scalars.at("sd_max_mm")[0], mToMm(std::sqrt(first.eigenvalues()[2])), 1e-9);

  const testing::TemporaryDirectory folder;
  for (const char* name : {"c.ply", "c.pcd", "c.csv"}) {
    for (bool ascii : {false, true}) {
      io::writePointCloud(exported, folder / name, {.ascii = ascii});
      const ContactCloud read = ContactCloud::fromPointCloud(io::readPointCloud(folder / name));
      ASSERT_EQ(read.size(), cloud.size()) << name;
      for (std::size_t i = 0; i < read.size(); ++i) {
        ASSERT_TRUE(read.point(i).covariance) << name << " point " << i;
        const Matrix3& expected = *cloud.point(i).covariance;
        EXPECT_LT((*read.point(i).covariance - expected).norm(), 1e-8 * expected.norm())
            << name << " point " << i;
      }
    }
  }
  // One point without: no file gets a covariance it would have to invent for it.
  cloud.append({Vector3(0.5, 0.0, 0.0), 1});
  EXPECT_FALSE(cloud.exportCloud().scalars.count("cov_xx_mm2"));
  cloud.remove({20});
  EXPECT_TRUE(cloud.exportCloud().scalars.count("cov_xx_mm2")) << "once it is deleted, the rest have theirs";
}

}  // namespace
}  // namespace hx::explore
