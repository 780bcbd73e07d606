// Micro benchmarks of PCA-RRT's goal sampling (thesis section 4.1.1, 4.1.3): one PCA sample with
// its feedback, the box recomputation, the eq. (4.3) map and the hand pose construction.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "igmp/core/random.hpp"
#include "igmp/sampling/hand_pose.hpp"
#include "igmp/sampling/pca_sampler.hpp"
#include "igmp/sampling/superellipsoid_region.hpp"

namespace {

igmp::SuperellipsoidRegion bench_region() {
  auto region =
      igmp::SuperellipsoidRegion::around_object(igmp::kSodaCanHalfExtents, igmp::kSodaCanShape);
  region.set_omega_facing(igmp::Vector3(-0.6, 0.2, 0.3));
  return region;
}

// The thin-slab validity of the tests: a3 within 5 % of its range, omega in a 10 % band.
bool slab(const igmp::SuperellipsoidParameters& u) {
  return std::abs(u(2) - 0.3) < 0.05 && std::abs(u(4) - 0.7) < 0.05;
}

// Steady state of an adapted sampler: one sample (+ the map to a position) and its feedback; ~80 %
// of the samples are valid and each valid one updates the statistics and recomputes H.
void BM_PcaSampleAndFeedback(benchmark::State& state) {
  igmp::PcaSampler sampler(bench_region());
  igmp::Rng rng(1);
  for (int i = 0; i < 5000; ++i) {
    const auto x = sampler.sample_parameters(rng);
    sampler.feedback(slab(sampler.region().normalise(x)));
  }
  for (auto _ : state) {
    const auto x = sampler.sample_parameters(rng);
    const igmp::Vector3 p = sampler.region().position(x);
    benchmark::DoNotOptimize(p);
    sampler.feedback(slab(sampler.region().normalise(x)));
  }
}
BENCHMARK(BM_PcaSampleAndFeedback);

// The sample alone (rejected feedback: no statistics update, no recomputation).
void BM_PcaSampleRejected(benchmark::State& state) {
  igmp::PcaSampler sampler(bench_region());
  igmp::Rng rng(2);
  for (int i = 0; i < 5000; ++i) {
    const auto x = sampler.sample_parameters(rng);
    sampler.feedback(slab(sampler.region().normalise(x)));
  }
  for (auto _ : state) {
    const auto p = sampler.sample(rng);
    benchmark::DoNotOptimize(p);
    sampler.feedback(false);
  }
}
BENCHMARK(BM_PcaSampleRejected);

// Every sample accepted: Welford update + 5 x 5 Jacobi eigen-decomposition each time.
void BM_PcaSampleAccepted(benchmark::State& state) {
  igmp::PcaSampler sampler(bench_region());
  igmp::Rng rng(3);
  for (auto _ : state) {
    const auto p = sampler.sample(rng);
    benchmark::DoNotOptimize(p);
    sampler.feedback(true);
  }
}
BENCHMARK(BM_PcaSampleAccepted);

std::vector<igmp::Vector3> positions(igmp::Rng& rng) {
  std::vector<igmp::Vector3> out;
  const auto region = bench_region();
  for (int i = 0; i < 1024; ++i) out.push_back(region.position(region.sample_uniform(rng)));
  return out;
}

void BM_HandPoseConeRule(benchmark::State& state) {
  igmp::Rng rng(4);
  const auto ps = positions(rng);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto pose = igmp::hand_pose_cone_rule(ps[i++ & 1023], igmp::Vector3::Zero(),
                                                igmp::Vector3::UnitZ(), igmp::Vector3::UnitX());
    benchmark::DoNotOptimize(pose);
  }
}
BENCHMARK(BM_HandPoseConeRule);

void BM_HandPoseMainAxis(benchmark::State& state) {
  igmp::Rng rng(5);
  const auto ps = positions(rng);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto pose =
        igmp::hand_pose_main_axis(ps[i++ & 1023], igmp::Vector3::Zero(), igmp::Vector3::UnitZ(),
                                  igmp::Vector3::UnitX(), igmp::Vector3::UnitZ());
    benchmark::DoNotOptimize(pose);
  }
}
BENCHMARK(BM_HandPoseMainAxis);

}  // namespace
