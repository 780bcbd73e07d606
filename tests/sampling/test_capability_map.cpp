// Capability map (thesis section 3.3): the rotational grid, O(1) queries against brute force, and
// generation on an arm whose reachable set is known exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "igmp/core/random.hpp"
#include "igmp/sampling/capability_map.hpp"
#include "sampling/test_capability_arm.hpp"

namespace {

using igmp::CapabilityMap;
using igmp::CapabilityMapSettings;
using igmp::detail::CapmapSphere;

TEST(CapabilitySphere, SpiralPointsAreUnitAndSpreadEvenly) {
  const CapmapSphere sphere(200, 12);
  for (std::size_t k = 0; k < 200; ++k) {
    EXPECT_NEAR(sphere.direction(k).norm(), 1.0, 1e-12);
    EXPECT_NEAR(sphere.roll_reference(k).norm(), 1.0, 1e-12);
    EXPECT_NEAR(sphere.direction(k).dot(sphere.roll_reference(k)), 0.0, 1e-12);
  }
  // Each point's Voronoi cell gets ~1/200 of uniform random directions.
  igmp::Rng rng(7);
  std::vector<int> hits(200, 0);
  const int samples = 200000;
  for (int i = 0; i < samples; ++i)
    ++hits[sphere.nearest_direction_linear(igmp::random_unit_vector(rng))];
  const auto [lo, hi] = std::minmax_element(hits.begin(), hits.end());
  EXPECT_GT(*lo, 0.5 * samples / 200);
  EXPECT_LT(*hi, 1.6 * samples / 200);
  // Covering radius: no direction is far from a spiral point (a uniform 200-point set has
  // a mean spacing of about sqrt(4 pi / 200) = 0.25 rad).
  double worst = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d u = igmp::random_unit_vector(rng);
    worst = std::max(worst, std::acos(std::min(
                                1.0, sphere.direction(sphere.nearest_direction_linear(u)).dot(u))));
  }
  EXPECT_LT(worst, 0.25);
}

TEST(CapabilitySphere, CubeMapLookupEqualsLinearScan) {
  for (const std::size_t n : {2u, 7u, 50u, 200u, 600u}) {
    const CapmapSphere sphere(n, 12);
    igmp::Rng rng(11 + n);
    for (int i = 0; i < 50000; ++i) {
      Eigen::Vector3d u = igmp::random_unit_vector(rng);
      if (i % 4 == 1) u *= igmp::uniform(rng, 0.1, 10.0);  // scale must not matter
      if (i % 4 == 2) {
        // Near cube edges and cell borders, where a lookup by cell is most fragile.
        u[i % 3] = std::copysign(1.0, u[i % 3]);
        u[(i + 1) % 3] = std::copysign(1.0, u[(i + 1) % 3]) * (1.0 - 1e-12 * igmp::uniform01(rng));
      }
      if (i % 4 == 3) u = sphere.direction(igmp::uniform_index(rng, n));
      ASSERT_EQ(sphere.nearest_direction(u), sphere.nearest_direction_linear(u))
          << "n " << n << " u " << u.transpose();
    }
    EXPECT_LT(sphere.mean_candidates_per_cell(), n >= 50 ? 4.0 : 8.0);
  }
}

// Roll bin by brute force: atan2 and the bin intervals [2 pi r / R, 2 pi (r + 1) / R).
std::size_t roll_bin_brute(const CapmapSphere& s, std::size_t k, const Eigen::Vector3d& x) {
  double angle = std::atan2(x.dot(s.roll_binormal(k)), x.dot(s.roll_reference(k)));
  if (angle < 0) angle += 2 * std::numbers::pi;
  const double width = 2 * std::numbers::pi / static_cast<double>(s.roll_bin_count());
  std::size_t bin = 0;
  while (bin + 1 < s.roll_bin_count() && angle >= width * static_cast<double>(bin + 1)) ++bin;
  return bin;
}

TEST(CapabilitySphere, RollBinEqualsAtan2Binning) {
  for (const std::size_t bins : {1u, 2u, 5u, 12u, 36u}) {
    const CapmapSphere sphere(100, bins);
    igmp::Rng rng(3 + bins);
    for (int i = 0; i < 20000; ++i) {
      const std::size_t k = igmp::uniform_index(rng, 100);
      const Eigen::Vector3d x = igmp::random_unit_vector(rng);
      ASSERT_EQ(sphere.roll_bin(k, x), roll_bin_brute(sphere, k, x));
    }
    for (std::size_t r = 0; r < bins; ++r)  // bin centres map to their own bin
      EXPECT_EQ(sphere.roll_bin(5, sphere.x_axis_at(5, sphere.roll_bin_center(r))), r);
  }
}

TEST(CapabilitySphere, RejectsBadSizes) {
  EXPECT_THROW(CapmapSphere(1, 12), igmp::InvalidArgumentError);
  EXPECT_THROW(CapmapSphere(200, 0), igmp::InvalidArgumentError);
  EXPECT_THROW(CapmapSphere(70000, 12), igmp::InvalidArgumentError);
}

using capmap_test::small_map;
using capmap_test::small_settings;

TEST(CapabilityMap, QueriesEqualALinearScanOfTheStoredData) {
  const CapabilityMap& map = small_map();
  const auto& grid = map.grid();
  const auto& sphere = map.sphere();
  igmp::Rng rng(21);
  int reachable_seen = 0;
  for (int i = 0; i < 20000; ++i) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = igmp::random_unit_quaternion(rng).toRotationMatrix();
    pose.translation() = igmp::uniform_in_box(rng, Eigen::Vector3d(-0.1, -0.1, -0.1).eval(),
                                              Eigen::Vector3d(0.4, 0.3, 0.35).eval());
    // Brute force: voxel by floor, direction by scanning all directions, roll by atan2, and the
    // voxel's bits by scanning the occupied list.
    const Eigen::Vector3d f = (pose.translation() - grid.origin) / grid.voxel_size;
    bool inside = true;
    std::size_t voxel = 0, stride = 1;
    for (int a = 0; a < 3; ++a) {
      const double c = std::floor(f[a]);
      if (c < 0 || c >= grid.dims[a]) inside = false;
      if (inside) voxel += static_cast<std::size_t>(c) * stride;
      stride *= grid.dims[a];
    }
    const Eigen::Vector3d approach = pose.linear() * map.tool_approach_axis();
    const std::size_t direction = sphere.nearest_direction_linear(approach);
    const std::size_t roll = roll_bin_brute(sphere, direction, pose.linear() * map.tool_x_axis());
    bool expected = false;
    if (inside) {
      const auto& occ = map.occupied_voxels();
      for (std::size_t b = 0; b < occ.size(); ++b) {
        if (occ[b] != voxel) continue;
        const std::size_t bit = direction * sphere.roll_bin_count() + roll;
        expected = (map.words()[b * map.words_per_voxel() + bit / 64] >> (bit % 64)) & 1u;
      }
      const auto bin = map.bin_of(pose);
      ASSERT_TRUE(bin.has_value());
      EXPECT_EQ(*bin, (igmp::CapabilityMapBin{voxel, direction, roll}));
    } else {
      EXPECT_FALSE(map.bin_of(pose).has_value());
    }
    ASSERT_EQ(map.reachable(pose), expected) << i;
    reachable_seen += expected;
  }
  EXPECT_GT(reachable_seen, 500);  // the comparison covered both answers
}

TEST(CapabilityMap, ReachabilityIndexIsThePercentageOfReachableBins) {
  const CapabilityMap& map = small_map();
  const auto& occ = map.occupied_voxels();
  ASSERT_FALSE(occ.empty());
  const std::size_t bins = map.sphere().bin_count();
  for (std::size_t b = 0; b < occ.size(); ++b) {
    std::size_t count = 0;
    for (std::size_t d = 0; d < map.sphere().direction_count(); ++d)
      for (std::size_t r = 0; r < map.sphere().roll_bin_count(); ++r)
        count += map.bin_reachable({occ[b], d, r});
    EXPECT_NEAR(map.reachability_index(map.grid().voxel_center(occ[b])),
                100.0 * static_cast<double>(count) / static_cast<double>(bins), 1e-4);
  }
  EXPECT_EQ(map.reachability_index(Eigen::Vector3d(5, 5, 5)), 0.0);
  EXPECT_THROW((void)map.reachability_index(Eigen::Vector3d(NAN, 0, 0)),
               igmp::InvalidArgumentError);
}

TEST(CapabilityMap, BinCentrePosesLandInTheirBins) {
  const CapabilityMap& map = small_map();
  igmp::Rng rng(5);
  for (int i = 0; i < 2000; ++i) {
    const igmp::CapabilityMapBin bin{
        map.occupied_voxels()[igmp::uniform_index(rng, map.occupied_voxels().size())],
        igmp::uniform_index(rng, 60), igmp::uniform_index(rng, 8)};
    const Eigen::Isometry3d pose = map.bin_pose(bin);
    EXPECT_EQ(map.bin_of(pose), bin);
    EXPECT_EQ(map.reachable(pose), map.bin_reachable(bin));
  }
}

TEST(CapabilityMap, BuildIsIndependentOfTheThreadCount) {
  const capmap_test::BoxWristArm arm;
  const capmap_test::BoxWristIk ik{&arm};
  CapabilityMapSettings s = small_settings();
  s.fk_samples = 60000;
  s.thread_count = 1;
  const CapabilityMap one = igmp::build_capability_map(arm, ik, s);
  s.thread_count = 3;
  const CapabilityMap three = igmp::build_capability_map(arm, ik, s);
  EXPECT_TRUE(one == three);
  EXPECT_GT(one.reachable_bin_count(), 0u);
  s.seed += 1;
  const CapabilityMap other_seed = igmp::build_capability_map(arm, ik, s);
  EXPECT_FALSE(one == other_seed);
}

// On this arm every answer can be checked exactly: precision (no false "reachable") and how much
// of the truly reachable set the map covers, with and without the IK phase.
TEST(CapabilityMap, AgreesWithTheExactReachabilityOfTheTestArm) {
  const capmap_test::BoxWristArm arm;
  const capmap_test::BoxWristIk ik{&arm};
  CapabilityMapSettings s = small_settings();
  // The grid is exactly the prismatic box, so voxel walls coincide with the workspace boundary.
  s.workspace = Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.30, 0.20, 0.25));
  s.fk_samples = 20000;  // few enough that FK alone leaves holes for IK to fill
  const CapabilityMap hybrid = igmp::build_capability_map(arm, ik, s);
  const CapabilityMap fk_only = igmp::build_capability_map_fk_only(arm, s);
  EXPECT_EQ(fk_only.settings().ik_attempts_per_voxel, 0u);
  EXPECT_GT(hybrid.build_report().ik_successes, 0u);
  EXPECT_GE(hybrid.reachable_bin_count(), fk_only.reachable_bin_count());
  igmp::Rng rng(99);
  int tp = 0, fp = 0, fn = 0, fk_tp = 0;
  for (int i = 0; i < 20000; ++i) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = igmp::random_unit_quaternion(rng).toRotationMatrix();
    pose.translation() = igmp::uniform_in_box(rng, Eigen::Vector3d::Zero().eval(),
                                              Eigen::Vector3d(0.30, 0.20, 0.25).eval());
    const bool truth = arm.ik(pose).has_value();
    const bool map = hybrid.reachable(pose);
    tp += truth && map;
    fp += !truth && map;
    fn += truth && !map;
    fk_tp += truth && fk_only.reachable(pose);
  }
  const double precision = static_cast<double>(tp) / (tp + fp);
  const double recall = static_cast<double>(tp) / (tp + fn);
  const double fk_recall = static_cast<double>(fk_tp) / (tp + fn);
  std::printf("test arm: precision %.3f recall %.3f (FK only: recall %.3f)\n", precision, recall,
              fk_recall);
  // Measured: precision 0.919, recall 0.524 (FK only 0.381). The coarse rotational grid (8 roll
  // bins of 45 deg) and the sharp wrist limits make boundary bins a large share here.
  EXPECT_GT(precision, 0.85);
  EXPECT_GT(recall, 0.45);
  EXPECT_GT(recall, fk_recall + 0.1);  // the IK phase fills what FK missed
}

TEST(CapabilityMap, RejectsBadInput) {
  const CapabilityMap& map = small_map();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation().x() = NAN;
  EXPECT_THROW((void)map.reachable(pose), igmp::InvalidArgumentError);
  EXPECT_THROW((void)map.bin_reachable({map.grid().voxel_count(), 0, 0}),
               igmp::InvalidArgumentError);
  const capmap_test::BoxWristArm arm;
  const capmap_test::BoxWristIk ik{&arm};
  CapabilityMapSettings s = small_settings();
  s.tool_x_axis = Eigen::Vector3d(1, 0, 1);
  EXPECT_THROW((void)igmp::build_capability_map(arm, ik, s), igmp::InvalidArgumentError);
  s = small_settings();
  s.voxel_size = -1;
  EXPECT_THROW((void)igmp::build_capability_map(arm, ik, s), igmp::InvalidArgumentError);
  s = small_settings();
  s.voxel_size = 1e-4;
  EXPECT_THROW((void)igmp::build_capability_map(arm, ik, s), igmp::InvalidArgumentError);
}

}  // namespace
