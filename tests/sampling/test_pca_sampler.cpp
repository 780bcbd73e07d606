// PCA-adaptive sampler (section 4.1.1): on synthetic problems whose valid set is a thin part of A,
// adaptation must raise the acceptance rate well above uniform sampling; the running statistics
// must equal a batch computation; samples never leave A; the sampler is deterministic per seed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <vector>

#include "igmp/core/concepts.hpp"
#include "igmp/core/random.hpp"
#include "igmp/sampling/pca_sampler.hpp"
#include "test_support/thrown_argument.hpp"

namespace {

using igmp::Matrix5;
using igmp::PcaSampler;
using igmp::PcaSamplerSettings;
using igmp::SuperellipsoidParameters;
using igmp::SuperellipsoidRegion;
using Validity = std::function<bool(const SuperellipsoidParameters& u)>;  // u normalised

static_assert(igmp::HandPositionSampler<PcaSampler>);

SuperellipsoidRegion can_region() {
  auto region = SuperellipsoidRegion::around_object(igmp::kSodaCanHalfExtents, igmp::kSodaCanShape);
  region.set_omega_facing(igmp::Vector3(-0.6, 0.2, 0.3));
  return region;
}

// The thin slab of the task: a3 within 5 % of its range of a value, omega in a 10 % band.
// Uniform acceptance = 0.10 * 0.10 = 1 %.
bool axis_slab(const SuperellipsoidParameters& u) {
  return std::abs(u(2) - 0.3) < 0.05 && std::abs(u(4) - 0.7) < 0.05;
}

// An oblique slab (mixing a3 and omega) intersected with an eta band: the principal axes must
// rotate to find it. Uniform acceptance ~ 0.06 * 0.2 ~ 1.2 %.
bool oblique_slab(const SuperellipsoidParameters& u) {
  const double s = (u(2) + u(4) - 1.0) / std::sqrt(2.0);
  return std::abs(s) < 0.03 && std::abs(u(3) - 0.6) < 0.1;
}

struct SamplingRun {
  double last_rate = 0.0;                          // acceptance over the last `window` samples
  std::vector<SuperellipsoidParameters> drawn;     // raw parameters of every sample
  std::vector<SuperellipsoidParameters> accepted;  // raw parameters of accepted samples
};

SamplingRun run_pca(PcaSampler& sampler, const Validity& valid, std::uint64_t seed, int samples,
                    int window) {
  igmp::Rng rng(seed);
  SamplingRun run;
  int hits = 0;
  for (int i = 0; i < samples; ++i) {
    const SuperellipsoidParameters x = sampler.sample_parameters(rng);
    const bool ok = valid(sampler.region().normalise(x));
    sampler.feedback(ok);
    run.drawn.push_back(x);
    if (ok) run.accepted.push_back(x);
    if (i >= samples - window && ok) ++hits;
  }
  run.last_rate = static_cast<double>(hits) / window;
  return run;
}

double uniform_rate(const SuperellipsoidRegion& region, const Validity& valid, std::uint64_t seed,
                    int samples) {
  igmp::Rng rng(seed);
  int hits = 0;
  for (int i = 0; i < samples; ++i) hits += valid(region.normalise(region.sample_uniform(rng)));
  return static_cast<double>(hits) / samples;
}

void expect_adaptation_beats_uniform(const Validity& valid, const char* name) {
  const auto region = can_region();
  // The uniform baseline on many samples so that its own noise is small (true rate ~1 %).
  const double uniform = uniform_rate(region, valid, 777, 200000);
  ASSERT_GT(uniform, 0.002) << name;
  for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
    PcaSampler sampler(region);
    const SamplingRun run = run_pca(sampler, valid, seed, 5000, 1000);
    EXPECT_TRUE(sampler.adapted()) << name << " seed " << seed;
    std::printf("[ rate     ] %s seed %d: adapted %.3f, uniform %.4f\n", name,
                static_cast<int>(seed), run.last_rate, uniform);
    EXPECT_GE(run.last_rate, 5.0 * uniform)
        << name << " seed " << seed << ": adapted " << run.last_rate << " vs uniform " << uniform;
  }
}

TEST(PcaSampler, AdaptationBeatsUniformOnAxisAlignedSlab) {
  expect_adaptation_beats_uniform(axis_slab, "axis slab");
}

TEST(PcaSampler, AdaptationBeatsUniformOnObliqueSlab) {
  expect_adaptation_beats_uniform(oblique_slab, "oblique slab");
}

TEST(PcaSampler, BoxAlignsWithTheThinDirections) {
  PcaSampler sampler(can_region());
  run_pca(sampler, axis_slab, 8, 5000, 1000);
  const auto& box = sampler.box();
  // Orthonormal orientation.
  EXPECT_LT((box.orientation.transpose() * box.orientation - Matrix5::Identity()).norm(), 1e-12);
  // The two narrowest principal axes span the a3 and omega axes (indices 2 and 4).
  Eigen::Index first = 0, second = 1;
  for (Eigen::Index i = 0; i < 5; ++i)
    if (box.extension(i) < box.extension(first)) first = i;
  if (second == first) second = 0;
  for (Eigen::Index i = 0; i < 5; ++i)
    if (i != first && box.extension(i) < box.extension(second)) second = i;
  for (Eigen::Index axis : {first, second}) {
    const auto v = box.orientation.col(axis);
    EXPECT_GT(v(2) * v(2) + v(4) * v(4), 0.95) << "axis " << axis << ": " << v.transpose();
    EXPECT_LT(box.extension(axis), 0.1);
  }
  // The centre sits in the slab.
  EXPECT_NEAR(box.centre(2), 0.3, 0.02);
  EXPECT_NEAR(box.centre(4), 0.7, 0.02);
}

TEST(PcaSampler, RunningStatisticsEqualBatch) {
  PcaSampler sampler(can_region());
  // A validity with a broad, non-degenerate accepted set so the covariance is full rank.
  auto valid = [](const SuperellipsoidParameters& u) { return u(0) + u(3) < 1.2; };
  const SamplingRun run = run_pca(sampler, valid, 21, 3000, 1);
  const auto& pts = run.accepted;
  ASSERT_GT(pts.size(), 100u);
  ASSERT_EQ(sampler.accepted_count(), pts.size());
  // Two-pass batch mean and covariance (n - 1), raw units.
  SuperellipsoidParameters mean = SuperellipsoidParameters::Zero();
  for (const auto& p : pts) mean += p;
  mean /= static_cast<double>(pts.size());
  Matrix5 cov = Matrix5::Zero();
  for (const auto& p : pts) cov += (p - mean) * (p - mean).transpose();
  cov /= static_cast<double>(pts.size() - 1);
  EXPECT_LT((sampler.mean() - mean).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((sampler.covariance() - cov).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((sampler.covariance() - cov).norm() / cov.norm(), 1e-9);

  // The box is the documented function of the batch covariance (normalised units): centre = mean,
  // half-width i = clamp(factor * sqrt(variance along principal axis i)).
  const auto& region = sampler.region();
  const SuperellipsoidParameters r = region.range();
  const Matrix5 cov_n = r.cwiseInverse().asDiagonal() * cov * r.cwiseInverse().asDiagonal();
  const auto& box = sampler.box();
  const auto& s = sampler.settings();
  EXPECT_LT((box.centre - region.normalise(mean)).cwiseAbs().maxCoeff(), 1e-12);
  for (Eigen::Index i = 0; i < 5; ++i) {
    const auto v = box.orientation.col(i);
    const double variance = v.dot(cov_n * v);
    // v is an eigenvector of cov_n: cov_n v = variance v.
    EXPECT_LT((cov_n * v - variance * v).norm(), 1e-9);
    const double expected =
        std::clamp(s.extension_factor * std::sqrt(variance), s.min_extension, s.max_extension);
    EXPECT_NEAR(box.extension(i), expected, 1e-9);
  }
}

TEST(PcaSampler, SamplesStayInsideA) {
  // The valid set is a corner of A: H's centre goes there and most of H sticks out of A.
  auto corner = [](const SuperellipsoidParameters& u) { return u(0) < 0.1 && u(4) < 0.1; };
  for (std::uint64_t seed : {31u, 32u}) {
    PcaSampler sampler(can_region());
    const SamplingRun run = run_pca(sampler, corner, seed, 20000, 1);
    EXPECT_TRUE(sampler.adapted());
    for (const auto& x : run.drawn) ASSERT_TRUE(sampler.region().contains(x)) << x.transpose();
    EXPECT_GT(sampler.draw_count(), run.drawn.size());           // some draws were rejected...
    EXPECT_LT(sampler.clamped_count(), run.drawn.size() / 100);  // ...and redrawn, rarely clamped
  }
  // Even a sampler that may draw only once (clamping every outside draw) stays in A.
  PcaSamplerSettings settings;
  settings.max_draws = 1;
  PcaSampler clamping(can_region(), settings);
  const SamplingRun run = run_pca(clamping, corner, 33, 5000, 1);
  for (const auto& x : run.drawn) ASSERT_TRUE(clamping.region().contains(x)) << x.transpose();
  EXPECT_GT(clamping.clamped_count(), 0u);
}

TEST(PcaSampler, SampleMapsTheParametersToAPosition) {
  PcaSampler a(can_region()), b(can_region());
  igmp::Rng rng_a(5), rng_b(5);
  for (int i = 0; i < 100; ++i) {
    const auto p = a.sample(rng_a);
    ASSERT_TRUE(p.has_value());
    const auto x = b.sample_parameters(rng_b);
    EXPECT_LT((*p - b.region().position(x)).norm(), 1e-15);
    a.feedback(true);
    b.feedback(true);
  }
}

TEST(PcaSampler, DeterministicPerSeed) {
  PcaSampler a(can_region()), b(can_region()), c(can_region());
  const SamplingRun ra = run_pca(a, axis_slab, 42, 3000, 1);
  const SamplingRun rb = run_pca(b, axis_slab, 42, 3000, 1);
  const SamplingRun rc = run_pca(c, axis_slab, 43, 3000, 1);
  ASSERT_EQ(ra.drawn.size(), rb.drawn.size());
  for (std::size_t i = 0; i < ra.drawn.size(); ++i) ASSERT_EQ(ra.drawn[i], rb.drawn[i]);
  EXPECT_NE(ra.drawn.back(), rc.drawn.back());
  // reset() returns to H_ini: the same seed then replays the same run.
  a.reset();
  EXPECT_FALSE(a.adapted());
  EXPECT_EQ(a.accepted_count(), 0u);
  const SamplingRun again = run_pca(a, axis_slab, 42, 3000, 1);
  for (std::size_t i = 0; i < ra.drawn.size(); ++i) ASSERT_EQ(ra.drawn[i], again.drawn[i]);
}

TEST(PcaSampler, InitialBoxIsA) {
  PcaSampler sampler(can_region());
  const auto& box = sampler.box();
  EXPECT_EQ(box.orientation, Matrix5::Identity());
  EXPECT_EQ(box.centre, SuperellipsoidParameters::Constant(0.5));
  EXPECT_EQ(box.extension, SuperellipsoidParameters::Constant(0.5));
  // Without feedback H stays H_ini = A: the samples are uniform in A (mean 1/2, variance 1/12 in
  // normalised units, within ~5 standard errors for 20000 samples).
  igmp::Rng rng(6);
  SuperellipsoidParameters sum = SuperellipsoidParameters::Zero(), sum2 = sum;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const auto u = sampler.region().normalise(sampler.sample_parameters(rng));
    sum += u;
    sum2 += u.cwiseProduct(u);
  }
  const SuperellipsoidParameters mean = sum / n;
  const SuperellipsoidParameters var = sum2 / n - mean.cwiseProduct(mean);
  EXPECT_LT((mean.array() - 0.5).abs().maxCoeff(), 5 * std::sqrt(1.0 / 12 / n));
  EXPECT_LT((var.array() - 1.0 / 12).abs().maxCoeff(), 0.005);
  EXPECT_EQ(sampler.draw_count(), static_cast<std::size_t>(n));  // H_ini = A: never rejected
  EXPECT_FALSE(sampler.adapted());
}

TEST(PcaSampler, FeedbackRules) {
  PcaSamplerSettings settings;
  settings.min_samples = 4;
  settings.recompute_interval = 3;
  PcaSampler sampler(can_region(), settings);
  igmp::Rng rng(7);
  sampler.feedback(true);  // nothing pending: ignored
  EXPECT_EQ(sampler.accepted_count(), 0u);
  (void)sampler.sample(rng);
  sampler.feedback(false);  // rejected: not added
  EXPECT_EQ(sampler.accepted_count(), 0u);
  sampler.feedback(true);  // the sample was already answered: ignored
  EXPECT_EQ(sampler.accepted_count(), 0u);
  std::vector<igmp::PcaBox> boxes;
  for (int i = 0; i < 12; ++i) {
    (void)sampler.sample(rng);
    sampler.feedback(true);
    boxes.push_back(sampler.box());
    EXPECT_EQ(sampler.accepted_count(), static_cast<std::size_t>(i + 1));
  }
  // H_ini until 4 accepted, then recomputed at 4, 7, 10 only.
  for (int i = 0; i < 3; ++i) EXPECT_EQ(boxes[i].centre, SuperellipsoidParameters::Constant(0.5));
  for (int i : {4, 5}) EXPECT_EQ(boxes[i].centre, boxes[3].centre);
  EXPECT_NE(boxes[6].centre, boxes[5].centre);
  for (int i : {7, 8}) EXPECT_EQ(boxes[i].centre, boxes[6].centre);
  EXPECT_NE(boxes[9].centre, boxes[8].centre);
  EXPECT_NE(boxes[3].centre, boxes[2].centre);
}

TEST(PcaSymmetricEigen, ResidualOrthonormalityAndOrder) {
  // Oracle: a complete orthonormal set of vectors with A v = lambda v and ascending lambda is the
  // eigen-decomposition; inputs include random matrices, repeated and zero eigenvalues.
  igmp::Rng rng(10);
  for (int trial = 0; trial < 500; ++trial) {
    Matrix5 a;
    if (trial % 4 == 3) {  // Q diag(l) Q^T with repeated / zero eigenvalues
      Matrix5 q;           // random orthonormal basis by Gram-Schmidt
      for (int j = 0; j < 5; ++j) {
        SuperellipsoidParameters g;
        for (int i = 0; i < 5; ++i) g(i) = igmp::standard_normal(rng);
        for (int k = 0; k < j; ++k) g -= g.dot(q.col(k)) * q.col(k);
        q.col(j) = g.normalized();
      }
      SuperellipsoidParameters l;
      l << 0.0, 0.0, 1e-3, 2.0, 2.0;
      a = q * l.asDiagonal() * q.transpose();
    } else {
      for (int i = 0; i < 25; ++i)
        a(i) = igmp::standard_normal(rng) * std::pow(10.0, trial % 3 - 2);
      a = (a + a.transpose()).eval();
    }
    const auto e = igmp::detail::pca_symmetric_eigen<5>(a);
    const double scale = a.norm();
    EXPECT_LT((e.vectors.transpose() * e.vectors - Matrix5::Identity()).cwiseAbs().maxCoeff(),
              1e-13);
    EXPECT_LT((a * e.vectors - e.vectors * e.values.asDiagonal()).norm(), 1e-13 * scale);
    for (int i = 0; i < 4; ++i) EXPECT_LE(e.values(i), e.values(i + 1));
    EXPECT_NEAR(e.values.sum(), a.trace(), 1e-13 * scale);
  }
  const auto zero = igmp::detail::pca_symmetric_eigen<5>(Matrix5::Zero());
  EXPECT_EQ(zero.values, SuperellipsoidParameters::Zero());
  EXPECT_EQ(zero.vectors, Matrix5::Identity());
}

TEST(PcaSampler, BadSettingsThrow) {
  const auto region = can_region();
  auto expect_throw = [&](PcaSamplerSettings s, const std::string& argument) {
    EXPECT_EQ(igmp::test::thrown_argument([&] { PcaSampler sampler(region, s); }), argument);
  };
  PcaSamplerSettings s;
  s.min_samples = 1;
  expect_throw(s, "settings.min_samples");
  s = {};
  s.recompute_interval = 0;
  expect_throw(s, "settings.recompute_interval");
  s = {};
  s.extension_factor = -1;
  expect_throw(s, "settings.extension_factor");
  s = {};
  s.min_extension = 0;
  expect_throw(s, "settings.min_extension");
  s = {};
  s.max_extension = 0.01;
  expect_throw(s, "settings.max_extension");
  s = {};
  s.max_draws = 0;
  expect_throw(s, "settings.max_draws");
}

}  // namespace
