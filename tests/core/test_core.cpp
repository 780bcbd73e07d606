#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <thread>
#include <vector>

#include "igmp/core/error.hpp"
#include "igmp/core/interpolation.hpp"
#include "igmp/core/random.hpp"
#include "igmp/core/status.hpp"
#include "igmp/core/stop_condition.hpp"
#include "igmp/core/timer.hpp"
#include "igmp/core/types.hpp"
#include "test_support/thrown_argument.hpp"

namespace {

TEST(Random, SameSeedSameStream) {
  igmp::Rng a(42), b(42);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(igmp::uniform01(a), igmp::uniform01(b));
}

TEST(Random, Uniform01MeanAndRange) {
  igmp::Rng rng(7);
  double sum = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = igmp::uniform01(rng);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / n, 0.5, 0.005);  // 5 sigma of the mean is ~0.0032
}

TEST(Random, UniformIndexCoversAllValuesEvenly) {
  igmp::Rng rng(3);
  std::array<int, 7> counts{};
  for (int i = 0; i < 70000; ++i) ++counts[igmp::uniform_index(rng, 7)];
  for (int c : counts) EXPECT_NEAR(c, 10000, 500);
}

TEST(Random, UnitVectorsAndQuaternionsAreUnitAndUnbiased) {
  igmp::Rng rng(11);
  Eigen::Vector3d mean_dir = Eigen::Vector3d::Zero();
  Eigen::Vector3d mean_rotated_x = Eigen::Vector3d::Zero();
  const int n = 50000;
  for (int i = 0; i < n; ++i) {
    const auto v = igmp::random_unit_vector(rng);
    ASSERT_NEAR(v.norm(), 1.0, 1e-12);
    mean_dir += v;
    const auto q = igmp::random_unit_quaternion(rng);
    ASSERT_NEAR(q.norm(), 1.0, 1e-12);
    mean_rotated_x += q * Eigen::Vector3d::UnitX();
  }
  EXPECT_LT((mean_dir / n).norm(), 0.02);
  EXPECT_LT((mean_rotated_x / n).norm(), 0.02);
}

TEST(Random, UniformInBoxStaysInside) {
  igmp::Rng rng(5);
  const Eigen::Vector3d lo(-1, 2, 0), hi(1, 3, 0.5);
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector3d p = igmp::uniform_in_box(rng, lo, hi);
    EXPECT_TRUE((p.array() >= lo.array()).all() && (p.array() <= hi.array()).all());
  }
}

// gaussian_in_box against the normal distribution it claims: inside a wide box the sample mean
// and standard deviation are the centre and sigma; against a near bound, the share clamped onto it
// is the normal tail beyond that bound, P(Z > 1) = erfc(1 / sqrt 2) / 2 = 0.1587.
TEST(Random, GaussianInBoxHasItsCentreAndSpreadAndClampsTheTail) {
  igmp::Rng rng(21);
  const Eigen::Vector2d centre(0.5, -2.0);
  const double sigma = 0.3;
  const Eigen::Vector2d wide_lo(-100, -100), wide_hi(100, 100);
  const Eigen::Vector2d near_lo(-100, -100), near_hi(0.5 + sigma, 100);  // x bound 1 sigma up
  const int n = 40000;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero(), sum_sq = Eigen::Vector2d::Zero();
  int clamped = 0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d p = igmp::gaussian_in_box(rng, centre, sigma, wide_lo, wide_hi);
    sum += p;
    sum_sq += p.cwiseProduct(p);
    const Eigen::Vector2d q = igmp::gaussian_in_box(rng, centre, sigma, near_lo, near_hi);
    ASSERT_LE(q.x(), near_hi.x());
    if (q.x() == near_hi.x()) ++clamped;
  }
  const Eigen::Vector2d mean = sum / n;
  const Eigen::Vector2d variance = sum_sq / n - mean.cwiseProduct(mean);
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(mean(k), centre(k), 0.01);  // 6.7 standard errors (sigma / sqrt n = 0.0015)
    EXPECT_NEAR(std::sqrt(variance(k)), sigma, 0.01);
  }
  const double tail = 0.5 * std::erfc(1.0 / std::sqrt(2.0));
  EXPECT_NEAR(static_cast<double>(clamped) / n, tail, 0.01);  // standard error 0.0018
}

TEST(Validation, NamesTheArgument) {
  Eigen::Vector3d bad(1, std::nan(""), 0);
  try {
    igmp::require_finite(bad, "object.position");
    FAIL() << "no exception";
  } catch (const igmp::InvalidArgumentError& e) {
    EXPECT_EQ(e.argument(), "object.position");
    EXPECT_NE(std::string(e.what()).find("object.position"), std::string::npos);
  }
  Eigen::Isometry3d skew = Eigen::Isometry3d::Identity();
  skew.linear()(0, 1) = 0.3;
  EXPECT_THROW(igmp::require_valid_pose(skew, "world_T_object"), igmp::InvalidArgumentError);
  Eigen::Isometry3d mirror = Eigen::Isometry3d::Identity();
  mirror.linear()(2, 2) = -1;
  EXPECT_THROW(igmp::require_valid_pose(mirror, "world_T_object"), igmp::InvalidArgumentError);
  EXPECT_NO_THROW(igmp::require_valid_pose(
      Eigen::Isometry3d(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY())), "p"));
  EXPECT_THROW(igmp::require_positive(0.0, "voxel_size"), igmp::InvalidArgumentError);
  // >= 0: zero passes; a negative value or NaN throws, naming the argument and the value.
  EXPECT_NO_THROW(igmp::require_non_negative(0.0, "padding"));
  EXPECT_NO_THROW(igmp::require_non_negative(1e-300, "padding"));
  EXPECT_THROW(igmp::require_non_negative(std::nan(""), "padding"), igmp::InvalidArgumentError);
  try {
    igmp::require_non_negative(-0.25, "settings.clearance");
    ADD_FAILURE() << "no exception for -0.25";
  } catch (const igmp::InvalidArgumentError& e) {
    EXPECT_EQ(e.argument(), "settings.clearance");
    EXPECT_NE(std::string(e.what()).find("must be >= 0, got -0.25"), std::string::npos) << e.what();
  }
  EXPECT_THROW(igmp::require_size(Eigen::VectorXd(3), 7, "start"), igmp::InvalidArgumentError);
}

// ---- segment interpolation (core/interpolation.hpp) ------------------------------------------

TEST(Interpolation, SegmentStepsBoundTheLargestJointStep) {
  const Eigen::Vector2d a(0.0, 0.0);
  EXPECT_EQ(igmp::segment_steps(a, a, 0.1), 1u);  // a point: one step, no interior
  EXPECT_EQ(igmp::segment_steps(a, Eigen::Vector2d(0.3, -0.05), 0.1), 3u);
  EXPECT_EQ(igmp::segment_steps(a, Eigen::Vector2d(-0.31, 0.0), 0.1), 4u);  // ceil(3.1)
  // 2^32 steps is the most; one more and the segment is rejected, as is a non-finite one.
  EXPECT_EQ(igmp::segment_steps(a, Eigen::Vector2d(4294967296.0, 0.0), 1.0), 4294967296u);
  EXPECT_EQ(igmp::test::thrown_argument(
                [&] { (void)igmp::segment_steps(a, Eigen::Vector2d(4294967297.0, 0.0), 1.0); }),
            "motion");
  EXPECT_EQ(igmp::test::thrown_argument(
                [&] { (void)igmp::segment_steps(a, Eigen::Vector2d(1e300, 0.0), 1e-300); }),
            "motion");
  EXPECT_EQ(igmp::test::thrown_argument(
                [&] { (void)igmp::segment_steps(a, Eigen::Vector2d(std::nan(""), 0.0), 0.1); }),
            "motion");
}

// The oracle of bisection order, written from its definition: after level L of the halving
// (2^L - 1 grid points), exactly the states floor(j * steps / 2^L), j = 1 .. 2^L - 1, other than 0,
// have been visited, each once.
TEST(Interpolation, VisitsEveryInteriorStateOnceInBisectionOrder) {
  for (std::size_t steps : {0u, 1u, 2u, 3u, 5u, 8u, 10u, 17u, 31u, 64u, 100u, 1000u, 4097u}) {
    std::vector<std::size_t> order;
    EXPECT_TRUE(igmp::visit_coarse_to_fine(steps, [&](std::size_t i) {
      order.push_back(i);
      return true;
    }));
    const std::set<std::size_t> distinct(order.begin(), order.end());
    ASSERT_EQ(order.size(), steps < 2 ? 0 : steps - 1) << steps;
    ASSERT_EQ(distinct.size(), order.size()) << steps;
    if (steps < 2) continue;
    EXPECT_EQ(*distinct.begin(), 1u);
    EXPECT_EQ(*distinct.rbegin(), steps - 1);
    EXPECT_EQ(order.front(), steps / 2) << "the midpoint comes first";
    std::size_t levels = 0;
    while ((std::size_t{1} << levels) < steps) ++levels;
    for (std::size_t level = 1; level <= levels; ++level) {
      const std::size_t cells = std::size_t{1} << level;
      std::set<std::size_t> expected;
      for (std::size_t j = 1; j < cells; ++j)
        if (j * steps / cells != 0) expected.insert(j * steps / cells);
      const std::set<std::size_t> prefix(order.begin(),
                                         order.begin() + static_cast<long>(expected.size()));
      EXPECT_EQ(prefix, expected) << "steps " << steps << ", level " << level;
    }
  }
}

TEST(Interpolation, StopsAtTheFirstRejectedState) {
  std::vector<std::size_t> order;
  // 16 steps: 8, then 4 and 12, then 2, 6, 10, 14, ...; state 6 is the fifth visit.
  EXPECT_FALSE(igmp::visit_coarse_to_fine(16, [&](std::size_t i) {
    order.push_back(i);
    return i != 6;
  }));
  EXPECT_EQ(order, (std::vector<std::size_t>{8, 4, 12, 2, 6}));
}

TEST(StopCondition, IterationLimitAndComposition) {
  const auto c = igmp::StopCondition::iteration_limit(10);
  EXPECT_EQ(c.check(9), igmp::StopReason::kNone);
  EXPECT_EQ(c.check(10), igmp::StopReason::kIterationLimit);
  std::atomic<bool> cancel{false};
  const auto both = c || igmp::StopCondition::cancel_flag(cancel);
  EXPECT_FALSE(both.should_stop(0));
  cancel = true;
  EXPECT_EQ(both.check(0), igmp::StopReason::kCancelled);
  EXPECT_FALSE(igmp::StopCondition().should_stop(1000000));
  EXPECT_THROW(igmp::StopCondition::time_limit(0.0), igmp::InvalidArgumentError);
  EXPECT_THROW(igmp::StopCondition::time_limit(-1.0), igmp::InvalidArgumentError);
  EXPECT_THROW(igmp::StopCondition::iteration_limit(0), igmp::InvalidArgumentError);
}

TEST(StopCondition, WithoutIterationLimitKeepsDeadlineAndFlags) {
  std::atomic<bool> cancel{false};
  const auto all = igmp::StopCondition::iteration_limit(10) ||
                   igmp::StopCondition::time_limit(3600.0) ||
                   igmp::StopCondition::cancel_flag(cancel);
  const auto rest = all.without_iteration_limit();
  EXPECT_EQ(all.check(10), igmp::StopReason::kIterationLimit);
  EXPECT_EQ(rest.check(10), igmp::StopReason::kNone);
  EXPECT_EQ(rest.check(std::numeric_limits<std::uint64_t>::max() - 1), igmp::StopReason::kNone);
  ASSERT_TRUE(rest.deadline().has_value());
  EXPECT_EQ(*rest.deadline(), *all.deadline());
  cancel = true;
  EXPECT_EQ(rest.check(0), igmp::StopReason::kCancelled);
  const auto expired = igmp::StopCondition::time_limit(1e-9).without_iteration_limit();
  while (std::chrono::steady_clock::now() < *expired.deadline()) {
  }
  EXPECT_EQ(expired.check(0), igmp::StopReason::kTimeLimit);
}

TEST(StopCondition, TimeLimitFiresAfterTheDeadlineOnly) {
  const auto long_limit = igmp::StopCondition::time_limit(3600.0);
  EXPECT_EQ(long_limit.check(0), igmp::StopReason::kNone);
  const auto short_limit = igmp::StopCondition::time_limit(1e-6);
  std::this_thread::sleep_for(std::chrono::milliseconds(2));
  EXPECT_EQ(short_limit.check(0), igmp::StopReason::kTimeLimit);
  // The composition keeps the earlier deadline.
  EXPECT_EQ((long_limit || short_limit).check(0), igmp::StopReason::kTimeLimit);
}

TEST(PhaseTimers, AccumulatesPerPhase) {
  igmp::PhaseTimers timers;
  timers.add(igmp::Phase::kCollision, 0.5);
  timers.add(igmp::Phase::kCollision, 0.25);
  timers.add(igmp::Phase::kIk, 0.1);
  {
    auto scope = timers.scope(igmp::Phase::kIcr);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_DOUBLE_EQ(timers.seconds(igmp::Phase::kCollision), 0.75);
  EXPECT_GT(timers.seconds(igmp::Phase::kIcr), 0.0);
  EXPECT_NEAR(timers.measured_seconds(), 0.85 + timers.seconds(igmp::Phase::kIcr), 1e-12);
  EXPECT_EQ(igmp::to_string(igmp::Phase::kReachability), "reachability");
  EXPECT_EQ(igmp::to_string(igmp::Status::kNoReachableGrasp), "no_reachable_grasp");
}

}  // namespace
