// Goal filtering (section 4.1.2, Fig. 4.3) and the CAP-RRT hand-position sampler.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>

#include "igmp/core/concepts.hpp"
#include "igmp/sampling/capability_filter.hpp"
#include "igmp/sampling/capability_sampler.hpp"
#include "sampling/test_capability_arm.hpp"

namespace {

using igmp::CapabilitySampler;
using igmp::HollowBoxSettings;
using igmp::Vector3;

static_assert(igmp::HandPositionSampler<CapabilitySampler>);

HollowBoxSettings region() {
  HollowBoxSettings r;
  r.object_box = Eigen::AlignedBox3d(Vector3(-0.03, -0.02, -0.05), Vector3(0.03, 0.02, 0.05));
  r.inner_margin = 0.02;
  r.outer_margin = 0.07;
  r.resolution = 0.01;
  return r;
}

// Index of each candidate by its grid coordinates (candidates are grid points of 1 cm).
std::map<std::array<long, 3>, std::size_t> index_of(const std::vector<Vector3>& list) {
  std::map<std::array<long, 3>, std::size_t> out;
  for (std::size_t i = 0; i < list.size(); ++i)
    out[{std::lround(list[i].x() * 100), std::lround(list[i].y() * 100),
         std::lround(list[i].z() * 100)}] = i;
  return out;
}
std::size_t lookup(const std::map<std::array<long, 3>, std::size_t>& index, const Vector3& p) {
  const auto it =
      index.find({std::lround(p.x() * 100), std::lround(p.y() * 100), std::lround(p.z() * 100)});
  EXPECT_NE(it, index.end());
  return it == index.end() ? 0 : it->second;
}

Eigen::Isometry3d object_pose() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Vector3(0.22, 0.12, 0.10);  // near a corner of the test arm's workspace
  t.linear() = Eigen::AngleAxisd(0.4, Vector3::UnitZ()).toRotationMatrix();
  return t;
}

TEST(HollowBox, PointsAreExactlyTheGridPointsOfThePartialHollowBox) {
  const HollowBoxSettings r = region();
  const std::vector<Vector3> points = igmp::hollow_box_points(r);
  // Brute force over a larger integer grid around the centre.
  std::size_t expected = 0;
  for (int i = -20; i <= 20; ++i)
    for (int j = -20; j <= 20; ++j)
      for (int k = -20; k <= 20; ++k) {
        const Vector3 p(0.01 * i, 0.01 * j, 0.01 * k);
        const bool in_outer = std::abs(p.x()) <= 0.1 + 1e-12 && std::abs(p.y()) <= 0.09 + 1e-12 &&
                              std::abs(p.z()) <= 0.12 + 1e-12;
        const bool in_hollow = std::abs(p.x()) < 0.05 - 1e-12 && std::abs(p.y()) < 0.04 - 1e-12 &&
                               std::abs(p.z()) < 0.07 - 1e-12;
        expected += in_outer && !in_hollow && p.z() >= -0.05 - 1e-12;
      }
  EXPECT_EQ(points.size(), expected);
  for (const Vector3& p : points) {
    EXPECT_GE(p.z(), -0.05 - 1e-12);  // open at the bottom (support side)
    const Vector3 outside = (p.cwiseAbs() - Vector3(0.03, 0.02, 0.05)).cwiseMax(0.0);
    EXPECT_GE(outside.maxCoeff(), 0.02 - 1e-9);  // at least the inner margin off the object
    EXPECT_LE(outside.maxCoeff(), 0.07 + 1e-9);
  }
  HollowBoxSettings closed = r;
  closed.open_side = igmp::OpenSide::kNone;
  EXPECT_GT(igmp::hollow_box_points(closed).size(), points.size());
  HollowBoxSettings bad = r;
  bad.outer_margin = 0.01;
  EXPECT_THROW((void)igmp::hollow_box_points(bad), igmp::InvalidArgumentError);
  bad = r;
  bad.resolution = 0;
  EXPECT_THROW((void)igmp::hollow_box_points(bad), igmp::InvalidArgumentError);
  bad = r;
  bad.resolution = 1e-5;
  EXPECT_THROW((void)igmp::hollow_box_points(bad), igmp::InvalidArgumentError);
}

TEST(CapabilityFilter, KeepsExactlyThePointsInReachableVoxels) {
  const igmp::CapabilityMap& map = capmap_test::small_map();
  const HollowBoxSettings r = region();
  const auto candidates = igmp::filter_hand_positions(map, object_pose(), r);
  const std::vector<Vector3> all = igmp::hollow_box_points(r);
  EXPECT_EQ(candidates.region_points, all.size());
  std::size_t kept = 0;
  for (const Vector3& p : all) kept += map.reachability_index(object_pose() * p) > 0.0;
  EXPECT_EQ(candidates.object_p_hand.size(), kept);
  EXPECT_GT(kept, 0u);
  EXPECT_LT(kept, all.size());  // part of the box lies outside the workspace
  for (std::size_t i = 0; i < kept; ++i) {
    EXPECT_GT(candidates.reachability[i], 0.0);
    EXPECT_EQ(candidates.reachability[i],
              map.reachability_index(object_pose() * candidates.object_p_hand[i]));
  }
  HollowBoxSettings strict = r;
  strict.require_approach_toward_center = true;
  const auto toward = igmp::filter_hand_positions(map, object_pose(), strict);
  EXPECT_LE(toward.object_p_hand.size(), kept);
  const Vector3 centre = object_pose().translation();
  for (const Vector3& p : toward.object_p_hand) {
    const Vector3 base_p = object_pose() * p;
    EXPECT_TRUE(map.approach_reachable(base_p, centre - base_p));
  }
}

TEST(CapabilitySampler, UniformOverTheCandidates) {
  const igmp::CapabilityMap& map = capmap_test::small_map();
  CapabilitySampler sampler(map, Eigen::Isometry3d::Identity(), object_pose(), region());
  ASSERT_GT(sampler.size(), 10u);
  igmp::Rng rng(1);
  const auto index = index_of(sampler.candidates().object_p_hand);
  std::vector<int> hits(sampler.size(), 0);
  const int draws = 200 * static_cast<int>(sampler.size());
  for (int i = 0; i < draws; ++i) {
    const auto p = sampler.sample(rng);
    ASSERT_TRUE(p.has_value());
    const std::size_t k = lookup(index, *p);
    ASSERT_LT(((*p) - sampler.candidates().object_p_hand[k]).norm(), 1e-12);
    ++hits[k];
    sampler.feedback(false);  // the default factor 1: feedback is a no-op
  }
  // Chi-square with n - 1 degrees of freedom: far below mean + 6 sd for a uniform sampler.
  double chi2 = 0.0;
  for (const int h : hits) chi2 += (h - 200.0) * (h - 200.0) / 200.0;
  const double dof = static_cast<double>(hits.size() - 1);
  EXPECT_LT(chi2, dof + 6.0 * std::sqrt(2.0 * dof));
}

TEST(CapabilitySampler, WeightedByReachabilityAndDeweightedOnFailure) {
  const igmp::CapabilityMap& map = capmap_test::small_map();
  igmp::CapabilitySamplerSettings s;
  s.weight_by_reachability = true;
  s.failure_weight_factor = 0.5;
  CapabilitySampler sampler(map, Eigen::Isometry3d::Identity(), object_pose(), region(), s);
  const auto& c = sampler.candidates();
  // Frequencies follow the reachability index: compare the two halves of the index range.
  double total = 0.0;
  for (const double w : c.reachability) total += w;
  igmp::Rng rng(2);
  const auto lookup_index = index_of(c.object_p_hand);
  std::vector<int> hits(c.object_p_hand.size(), 0);
  const int draws = 100 * static_cast<int>(c.object_p_hand.size());
  for (int i = 0; i < draws; ++i) ++hits[lookup(lookup_index, *sampler.sample(rng))];
  for (std::size_t k = 0; k < hits.size(); ++k) {
    const double expected = draws * c.reachability[k] / total;
    EXPECT_NEAR(hits[k], expected, 6.0 * std::sqrt(expected) + 1.0);
  }
  // Failures halve a weight, down to the floor.
  const Vector3 first = *sampler.sample(rng);
  const std::size_t index = lookup(lookup_index, first);
  const double w0 = sampler.weight(index);
  sampler.feedback(false);
  EXPECT_DOUBLE_EQ(sampler.weight(index), 0.5 * w0);
  sampler.feedback(false);  // no sample since the last feedback: nothing happens
  EXPECT_DOUBLE_EQ(sampler.weight(index), 0.5 * w0);
  EXPECT_NEAR(sampler.total_weight(), total - 0.5 * w0, 1e-9 * total);
}

TEST(CapabilitySampler, PoseCheckUsesTheMapInItsBaseFrame) {
  const igmp::CapabilityMap& map = capmap_test::small_map();
  Eigen::Isometry3d world_T_base = Eigen::Isometry3d::Identity();
  world_T_base.translation() = Vector3(1.0, -2.0, 0.5);
  world_T_base.linear() =
      Eigen::AngleAxisd(1.1, Vector3(0.2, 0.3, 1).normalized()).toRotationMatrix();
  const CapabilitySampler sampler(map, world_T_base, world_T_base * object_pose(), region());
  igmp::Rng rng(3);
  int reachable = 0;
  for (int i = 0; i < 5000; ++i) {
    Eigen::Isometry3d base_T_hand = Eigen::Isometry3d::Identity();
    base_T_hand.linear() = igmp::random_unit_quaternion(rng).toRotationMatrix();
    base_T_hand.translation() =
        igmp::uniform_in_box(rng, Vector3::Zero().eval(), Vector3(0.3, 0.2, 0.25).eval());
    ASSERT_EQ(sampler.pose_reachable(world_T_base * base_T_hand), map.reachable(base_T_hand));
    reachable += map.reachable(base_T_hand);
  }
  EXPECT_GT(reachable, 100);
  // The candidates are the same as those filtered in the base frame directly.
  const auto direct = igmp::filter_hand_positions(map, object_pose(), region());
  EXPECT_EQ(sampler.size(), direct.object_p_hand.size());
}

TEST(CapabilitySampler, EmptyListAndBadInput) {
  const igmp::CapabilityMap& map = capmap_test::small_map();
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Vector3(10, 10, 10);
  CapabilitySampler sampler(map, Eigen::Isometry3d::Identity(), far, region());
  igmp::Rng rng(4);
  EXPECT_EQ(sampler.size(), 0u);
  EXPECT_FALSE(sampler.sample(rng).has_value());
  sampler.feedback(true);
  igmp::CapabilitySamplerSettings bad;
  bad.failure_weight_factor = 0.0;
  EXPECT_THROW(CapabilitySampler(map, Eigen::Isometry3d::Identity(), object_pose(), region(), bad),
               igmp::InvalidArgumentError);
  Eigen::Isometry3d skew = Eigen::Isometry3d::Identity();
  skew.linear()(0, 1) = 0.5;
  EXPECT_THROW(CapabilitySampler(map, skew, object_pose(), region()), igmp::InvalidArgumentError);
  igmp::CapabilitySamplerSettings jitter;
  jitter.jitter = true;
  CapabilitySampler jittered(map, Eigen::Isometry3d::Identity(), object_pose(), region(), jitter);
  for (int i = 0; i < 1000; ++i) {
    const Vector3 p = *jittered.sample(rng);
    double best = 1e9;
    for (const Vector3& c : jittered.candidates().object_p_hand)
      best = std::min(best, (c - p).cwiseAbs().maxCoeff());
    EXPECT_LE(best, 0.005 + 1e-12);
  }
}

}  // namespace
