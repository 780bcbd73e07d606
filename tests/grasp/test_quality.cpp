// Force closure and largest-ball quality: our 6-D hull against Qhull on random primitive-wrench
// sets, and grasps whose verdict is known by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "grasp/test_convex_hull_qhull_oracle.hpp"
#include "igmp/core/error.hpp"
#include "igmp/core/random.hpp"
#include "igmp/geometry/pointshell_generators.hpp"
#include "igmp/grasp/quality.hpp"
#include "test_support/thrown_argument.hpp"

namespace {

using igmp::Vector3;

std::uint32_t nearest_point(const igmp::Pointshell& shell, const Vector3& p) {
  std::uint32_t best = 0;
  for (std::uint32_t i = 1; i < shell.size(); ++i)
    if ((shell.point(i) - p).squaredNorm() < (shell.point(best) - p).squaredNorm()) best = i;
  return best;
}

const igmp::Pointshell& can() {
  static const igmp::Pointshell shell = igmp::make_cylinder_pointshell(0.033, 0.122);
  return shell;
}

const igmp::Pointshell& bottle() {
  static const igmp::Pointshell shell = igmp::make_superellipsoid_pointshell(
      igmp::Superellipsoid(Vector3(0.024, 0.033, 0.0915), 0.25, 0.25));
  return shell;
}

// Qhull's verdict with the same threshold.
struct OracleVerdict {
  bool computed;
  bool force_closure;
  double min_offset;
};
OracleVerdict qhull_verdict(const std::vector<igmp::Wrench>& w) {
  const auto q = igmp_test::run_qhull<6>(std::span<const igmp::Wrench>(w));
  if (!q.ok) return {false, false, 0.0};
  return {true, q.min_offset() > igmp::kForceClosureTolerance, q.min_offset()};
}

TEST(Quality, RandomWrenchSetsAgreeWithQhull) {
  igmp::Rng rng(2024);
  int trials = 0, fc = 0, both_computed = 0;
  std::vector<igmp::Wrench> w;
  for (int t = 0; t < 1000; ++t) {
    const int contacts = 2 + static_cast<int>(igmp::uniform_index(rng, 4));  // 2..5
    const igmp::WrenchSettings settings{igmp::uniform(rng, 0.2, 1.0), t % 2 ? 8 : 6, t % 3 != 0};
    const igmp::FrictionCone cone(settings);
    w.clear();
    const int source = t % 3;  // 0: can, 1: bottle, 2: random points and normals
    for (int c = 0; c < contacts; ++c) {
      igmp::ContactWrenches cw;
      if (source == 2) {
        const Vector3 p(igmp::uniform(rng, -0.05, 0.05), igmp::uniform(rng, -0.05, 0.05),
                        igmp::uniform(rng, -0.05, 0.05));
        cw = cone.primitive_wrenches(p, igmp::random_unit_vector(rng), Vector3::Zero(), 0.087);
      } else {
        const igmp::Pointshell& s = source == 0 ? can() : bottle();
        cw = cone.primitive_wrenches(
            s, static_cast<std::uint32_t>(igmp::uniform_index(rng, s.size())));
      }
      for (Eigen::Index j = 0; j < cw.cols(); ++j) w.push_back(cw.col(j));
    }
    igmp::GraspAnalyzer analyzer(settings);
    const igmp::GraspQuality ours = analyzer.evaluate(w);
    const OracleVerdict oracle = qhull_verdict(w);
    ++trials;
    ASSERT_EQ(ours.force_closure, oracle.force_closure)
        << "trial " << t << " contacts " << contacts << " ours " << ours.min_offset << " ("
        << igmp::to_string(ours.hull_status) << ") qhull " << oracle.min_offset;
    if (ours.force_closure) {
      ++fc;
      EXPECT_NEAR(ours.epsilon, oracle.min_offset, 1e-9) << "trial " << t;
    }
    if (ours.hull_status == igmp::HullStatus::kOk && oracle.computed) {
      ++both_computed;
      EXPECT_NEAR(ours.min_offset, oracle.min_offset, 1e-9) << "trial " << t;
    }
    if (contacts == 2) {
      EXPECT_FALSE(ours.force_closure);
    }
  }
  EXPECT_EQ(trials, 1000);
  EXPECT_GT(fc, 200);           // the comparison covered many force-closure grasps ...
  EXPECT_GT(trials - fc, 200);  // ... and many that are not
  EXPECT_GT(both_computed, 600);
}

TEST(Quality, TwoHardContactsAreNeverForceClosure) {
  // Antipodal pairs included: nothing resists a spin about the line through the contacts.
  igmp::Rng rng(3);
  for (const igmp::Pointshell* s : {&can(), &bottle()}) {
    for (int t = 0; t < 100; ++t) {
      const std::uint32_t a = static_cast<std::uint32_t>(igmp::uniform_index(rng, s->size()));
      const std::uint32_t b = t % 2
                                  ? nearest_point(*s, -s->point(a))
                                  : static_cast<std::uint32_t>(igmp::uniform_index(rng, s->size()));
      const std::vector<std::uint32_t> contacts = {a, b};
      const auto q = igmp::evaluate_grasp(*s, contacts, {1.0, 8, true});
      EXPECT_FALSE(q.force_closure);
      EXPECT_EQ(q.epsilon, 0.0);
    }
  }
}

TEST(Quality, SymmetricThreeAndFourFingerGraspsOnTheCanAreForceClosure) {
  for (int fingers : {3, 4}) {
    std::vector<std::uint32_t> contacts;
    for (int k = 0; k < fingers; ++k) {
      const double a = 2.0 * std::numbers::pi * k / fingers;
      contacts.push_back(
          nearest_point(can(), Vector3(0.033 * std::cos(a), 0.033 * std::sin(a), 0)));
    }
    const auto q = igmp::evaluate_grasp(can(), contacts);
    EXPECT_TRUE(q.force_closure) << fingers;
    EXPECT_GT(q.epsilon, 0.01) << fingers;
    EXPECT_EQ(q.epsilon, q.min_offset);
    // Same value from Qhull.
    igmp::GraspAnalyzer analyzer;
    (void)analyzer.evaluate(can(), contacts);
    EXPECT_NEAR(q.epsilon, qhull_verdict(analyzer.wrenches()).min_offset, 1e-9);
  }
}

TEST(Quality, AllContactsOnOneSideAreNotForceClosure) {
  // Every force has a positive x component pushing on the -x half: the origin is outside.
  std::vector<std::uint32_t> contacts;
  for (double z : {-0.04, 0.0, 0.04})
    for (double y : {-0.01, 0.01}) contacts.push_back(nearest_point(can(), Vector3(-0.033, y, z)));
  const auto q = igmp::evaluate_grasp(can(), contacts);
  EXPECT_FALSE(q.force_closure);
  EXPECT_EQ(q.hull_status, igmp::HullStatus::kOk);
  EXPECT_LT(q.min_offset, 0.0);
}

TEST(Quality, IsScaleInvariantThroughTheTorqueLength) {
  // The same grasp on a can twice as large: forces equal, torques / lambda equal.
  const auto big = igmp::make_cylinder_pointshell(0.066, 0.244, {0.008, 1.6, 0});
  std::vector<std::uint32_t> small_contacts, big_contacts;
  for (int k = 0; k < 3; ++k) {
    const Vector3 p = can().point(nearest_point(
        can(), Vector3(0.033 * std::cos(2.0 * std::numbers::pi * k / 3),
                       0.033 * std::sin(2.0 * std::numbers::pi * k / 3), 0.01 * (k - 1))));
    small_contacts.push_back(nearest_point(can(), p));
    big_contacts.push_back(nearest_point(big, 2.0 * p));
    ASSERT_LT((big.point(big_contacts.back()) - 2.0 * p).norm(), 1e-9);
  }
  const auto a = igmp::evaluate_grasp(can(), small_contacts);
  const auto b = igmp::evaluate_grasp(big, big_contacts);
  ASSERT_TRUE(a.force_closure);
  EXPECT_NEAR(a.epsilon, b.epsilon, 1e-12);
}

TEST(Quality, WiderConeRaisesQualityOfSymmetricGrasp) {
  // Three fingers 120 deg apart in one plane resist torques about that plane's axes only through
  // friction, so a wider cone (mu 0.3 -> 0.8) must give a clearly larger ball.
  std::vector<std::uint32_t> contacts;
  for (int k = 0; k < 3; ++k) {
    const double a = 2.0 * std::numbers::pi * k / 3;
    contacts.push_back(nearest_point(can(), Vector3(0.033 * std::cos(a), 0.033 * std::sin(a), 0)));
  }
  const auto low = igmp::evaluate_grasp(can(), contacts, {0.3, 8, true});
  const auto high = igmp::evaluate_grasp(can(), contacts, {0.8, 8, true});
  ASSERT_TRUE(low.force_closure);
  EXPECT_GT(high.epsilon, low.epsilon);
}

TEST(Quality, BadContactIndexThrowsNamingIt) {
  const std::vector<std::uint32_t> contacts = {0, 1, static_cast<std::uint32_t>(can().size())};
  EXPECT_EQ(igmp::test::thrown_argument([&] { (void)igmp::evaluate_grasp(can(), contacts); }),
            "contacts[2]");
}

}  // namespace
