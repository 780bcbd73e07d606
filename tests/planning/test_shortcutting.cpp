// Path utilities and shortcutting: lengths by hand, validity re-checked at a finer resolution
// against the true (uninflated) world, monotone length, fixed end points, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "igmp/core/random.hpp"
#include "igmp/core/stop_condition.hpp"
#include "igmp/planning/interpolating_motion_validator.hpp"
#include "igmp/planning/path.hpp"
#include "igmp/planning/path_shortcutting.hpp"
#include "igmp/planning/rrt_connect.hpp"

namespace {

using Q2 = Eigen::Vector2d;
using igmp::InterpolatingMotionValidator;
using igmp::StopCondition;

// [0,1]^2 with a wall 0.45 <= x <= 0.55 open only for 0.48 < y < 0.52; `margin` inflates the
// obstacles for planning (see test_rrt_connect.cpp: more than resolution / 2 keeps the paths valid
// at any finer resolution).
struct GapWorld {
  double margin = 0.0;
  bool is_valid(const Q2& q) const {
    if ((q.array() < 0.0).any() || (q.array() > 1.0).any()) return false;
    const bool in_wall = q.x() >= 0.45 - margin && q.x() <= 0.55 + margin;
    return !in_wall || (q.y() > 0.48 + margin && q.y() < 0.52 - margin);
  }
};

// Free plane except a disc of radius 1 around the origin (plus margin).
struct DiscWorld {
  double margin = 0.0;
  bool is_valid(const Q2& q) const { return q.norm() > 1.0 + margin; }
};

TEST(Path, LengthAndInterpolationByHand) {
  const std::vector<Q2> path{Q2(0, 0), Q2(3, 4), Q2(3, 5)};
  EXPECT_DOUBLE_EQ(igmp::path_length(path), 6.0);
  EXPECT_EQ(igmp::path_length(std::vector<Q2>{Q2(1, 1)}), 0.0);
  EXPECT_EQ(igmp::path_length(std::vector<Q2>{}), 0.0);
  // Segment 1: largest joint step 4 -> 8 steps of 0.5; segment 2: 1 -> 2 steps.
  const std::vector<Q2> fine = igmp::interpolate_path(path, 0.5);
  ASSERT_EQ(fine.size(), 11u);
  EXPECT_EQ(fine.front(), path[0]);
  EXPECT_EQ(fine[8], path[1]);
  EXPECT_EQ(fine.back(), path[2]);
  for (std::size_t i = 1; i < fine.size(); ++i)
    EXPECT_LE((fine[i] - fine[i - 1]).cwiseAbs().maxCoeff(), 0.5 + 1e-12);
  EXPECT_NEAR((fine[3] - Q2(1.125, 1.5)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(igmp::path_length(fine), 6.0, 1e-12);
  EXPECT_THROW((void)igmp::interpolate_path(path, 0.0), igmp::InvalidArgumentError);
}

TEST(Path, IsPathValidChecksStartAndSegments) {
  DiscWorld world;
  InterpolatingMotionValidator<DiscWorld, Q2> motion(world, 0.01);
  EXPECT_TRUE(igmp::is_path_valid(std::vector<Q2>{Q2(-2, 2), Q2(2, 2)}, world, motion));
  EXPECT_FALSE(igmp::is_path_valid(std::vector<Q2>{Q2(-2, 0), Q2(2, 0)}, world, motion));
  EXPECT_FALSE(igmp::is_path_valid(std::vector<Q2>{Q2(0, 0), Q2(2, 2)}, world, motion));
  EXPECT_FALSE(igmp::is_path_valid(std::vector<Q2>{}, world, motion));
}

// A big detour in free space: from (0,0) to (1,0) via (0.5, 5), finely interpolated. The straight
// line is free, so the result must be (nearly) the straight segment.
TEST(Shortcutting, RemovesABigDetourInFreeSpace) {
  GapWorld world;  // the detour stays left of the wall
  InterpolatingMotionValidator<GapWorld, Q2> motion(world, 0.005);
  std::vector<Q2> path =
      igmp::interpolate_path(std::vector<Q2>{Q2(0.05, 0.05), Q2(0.2, 0.95), Q2(0.4, 0.05)}, 0.01);
  const std::vector<Q2> original = path;
  const double before = igmp::path_length(path);
  igmp::Rng rng(1);
  const auto stats = igmp::shortcut_path(path, motion, {}, StopCondition(), rng);
  EXPECT_EQ(path.front(), original.front());
  EXPECT_EQ(path.back(), original.back());
  EXPECT_DOUBLE_EQ(stats.length_before, before);
  EXPECT_DOUBLE_EQ(stats.length_after, igmp::path_length(path));
  EXPECT_LT(stats.length_after, 0.25 * before);
  EXPECT_NEAR(stats.length_after, 0.35, 1e-9);  // the straight segment
  EXPECT_GT(stats.vertices_removed, 0u);
}

// Around the disc the path must bend; shortcutting shortens it but keeps it valid.
TEST(Shortcutting, KeepsPathsValidAroundAnObstacle) {
  DiscWorld planning{0.6 * 0.01};
  DiscWorld truth;
  InterpolatingMotionValidator<DiscWorld, Q2> motion(planning, 0.01);
  InterpolatingMotionValidator<DiscWorld, Q2> finer(truth, 0.0025);
  // A wide detour around the disc: half a circle of radius 3 from (-3,0) to (3,0), wiggled.
  std::vector<Q2> detour;
  for (int i = 0; i <= 60; ++i) {
    const double a = std::numbers::pi * (1.0 - i / 60.0);
    const double r = 3.0 + 0.5 * std::sin(7.0 * a);
    detour.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  detour.front() = Q2(-3, 0);
  detour.back() = Q2(3, 0);
  ASSERT_TRUE(igmp::is_path_valid(detour, planning, motion));
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    std::vector<Q2> path = detour;
    igmp::Rng rng(seed);
    const auto stats = igmp::shortcut_path(path, motion, {200, true}, StopCondition(), rng);
    EXPECT_TRUE(igmp::is_path_valid(path, truth, finer)) << seed;
    EXPECT_EQ(path.front(), detour.front());
    EXPECT_EQ(path.back(), detour.back());
    EXPECT_LE(stats.length_after, stats.length_before);
    // No path beats tangent + arc + tangent around the unit disc: 2 sqrt(8) + pi - 2 acos(1/3).
    const double shortest = 2.0 * std::sqrt(8.0) + std::numbers::pi - 2.0 * std::acos(1.0 / 3.0);
    EXPECT_GE(stats.length_after, shortest - 1e-6);
    EXPECT_LT(stats.length_after, 0.8 * stats.length_before);
  }
}

TEST(Shortcutting, ShortensRrtPathsThroughTheGapKeepingThemValid) {
  GapWorld planning{0.6 * 0.005};
  GapWorld truth;
  InterpolatingMotionValidator<GapWorld, Q2> motion(planning, 0.005);
  InterpolatingMotionValidator<GapWorld, Q2> finer(truth, 0.005 / 4.0);
  igmp::RrtConnect<Q2, GapWorld, decltype(motion)> rrt(Q2(0, 0), Q2(1, 1), planning, motion, {0.1});
  double total_before = 0.0, total_after = 0.0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    igmp::Rng rng(seed);
    auto result =
        rrt.solve(Q2(0.1, 0.1), {Q2(0.9, 0.9)}, StopCondition::iteration_limit(20000), rng);
    ASSERT_EQ(result.status, igmp::Status::kSolved);
    std::vector<Q2> path = result.path;
    const auto stats = igmp::shortcut_path(path, motion, {}, StopCondition(), rng);
    EXPECT_TRUE(igmp::is_path_valid(path, truth, finer)) << seed;
    EXPECT_EQ(path.front(), result.path.front());
    EXPECT_EQ(path.back(), result.path.back());
    EXPECT_LE(stats.length_after, stats.length_before);
    // No path through the gap beats (0.1,0.1) -> corner (0.45,0.48) -> corner (0.55,0.52) ->
    // (0.9,0.9).
    EXPECT_GE(stats.length_after, 2.0 * std::hypot(0.35, 0.38) + std::hypot(0.1, 0.04) - 1e-9);
    total_before += stats.length_before;
    total_after += stats.length_after;
  }
  EXPECT_LT(total_after, total_before);
  std::printf("gap world, 10 RRT paths: mean length %.3f -> %.3f (shortest 1.141)\n",
              total_before / 10.0, total_after / 10.0);
}

// Each step alone never lengthens a path, whatever the seed and budget.
TEST(Shortcutting, LengthIsMonotoneStepByStep) {
  DiscWorld world{0.01};
  InterpolatingMotionValidator<DiscWorld, Q2> motion(world, 0.01);
  igmp::Rng make(42);
  for (int trial = 0; trial < 20; ++trial) {
    // A random valid polyline in the annulus-free plane: random points outside radius 1.5.
    std::vector<Q2> path{Q2(-3, 0)};
    while (path.size() < 15) {
      const Q2 p = igmp::uniform_in_box(make, Q2(-4, -4).eval(), Q2(4, 4).eval());
      if (p.norm() > 1.5 && motion.is_valid_motion(path.back(), p)) path.push_back(p);
    }
    igmp::Rng rng(static_cast<std::uint64_t>(trial));
    double length = igmp::path_length(path);
    for (int round = 0; round < 10; ++round) {
      igmp::random_shortcuts(path, motion, 3, StopCondition(), rng);
      EXPECT_LE(igmp::path_length(path), length);
      length = igmp::path_length(path);
      igmp::reduce_vertices(path, motion);
      EXPECT_LE(igmp::path_length(path), length);
      length = igmp::path_length(path);
    }
    EXPECT_TRUE(igmp::is_path_valid(path, world, motion));
  }
}

TEST(Shortcutting, DeterministicForASeedAndRespectsTheBudget) {
  DiscWorld world{0.006};
  InterpolatingMotionValidator<DiscWorld, Q2> motion(world, 0.01);
  std::vector<Q2> detour;
  for (int i = 0; i <= 40; ++i) {
    const double a = std::numbers::pi * (1.0 - i / 40.0);
    detour.emplace_back(2.5 * std::cos(a), 2.5 * std::sin(a) + 0.3 * (i % 2));
  }
  std::vector<Q2> a = detour, b = detour, c = detour;
  igmp::Rng rng_a(9), rng_b(9), rng_c(10);
  const auto sa = igmp::shortcut_path(a, motion, {50, false}, StopCondition(), rng_a);
  const auto sb = igmp::shortcut_path(b, motion, {50, false}, StopCondition(), rng_b);
  (void)igmp::shortcut_path(c, motion, {50, false}, StopCondition(), rng_c);
  EXPECT_EQ(a, b);
  EXPECT_EQ(sa.shortcuts, sb.shortcuts);
  EXPECT_EQ(sa.attempts, 50u);
  EXPECT_NE(a, c);  // another seed takes other shortcuts

  // The stop condition caps the attempts; zero attempts and no vertex reduction change nothing.
  std::vector<Q2> d = detour;
  const auto sd =
      igmp::shortcut_path(d, motion, {50, false}, StopCondition::iteration_limit(7), rng_a);
  EXPECT_EQ(sd.attempts, 7u);
  std::vector<Q2> e = detour;
  const auto se = igmp::shortcut_path(e, motion, {0, false}, StopCondition(), rng_a);
  EXPECT_EQ(e, detour);
  EXPECT_EQ(se.motion_checks, 0u);
  // Paths too short to shortcut are left alone.
  std::vector<Q2> two{Q2(-3, 0), Q2(-3, 1)};
  (void)igmp::shortcut_path(two, motion, {}, StopCondition(), rng_a);
  EXPECT_EQ(two, (std::vector<Q2>{Q2(-3, 0), Q2(-3, 1)}));
}

}  // namespace
