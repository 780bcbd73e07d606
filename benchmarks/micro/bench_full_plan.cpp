// One full CAP-RRT plan (thesis Alg. 1-3 with the capability-map sampler, section 4.1.2) on the
// default cell (tabletop, no obstacles, soda can): per-query set-up (scene, FCL checker,
// pointshell, map filtering) plus solve. The shared context (finger workspaces, capability map
// loaded from its cache or built once) is made before the timing loop. Each iteration uses the
// next seed, so the time is an average over seeds; the counters report the success rate.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <memory>

#include "igmp/models/spacejustin/planning.hpp"

namespace {

const igmp::spacejustin::PlanningContext& shared_context() {
  static const auto context = std::make_unique<igmp::spacejustin::PlanningContext>();
  return *context;
}

void run_plan(benchmark::State& state, igmp::spacejustin::PlannerVariant variant) {
  using namespace igmp::spacejustin;
  const PlanningContext& context = shared_context();
  std::uint64_t seed = 1;
  double solved = 0.0, runs = 0.0;
  for (auto _ : state) {
    ProblemSettings settings;
    settings.variant = variant;
    settings.planner.seed = seed++;
    PlanningProblem problem(context, SceneCell::default_cell(), settings);
    const auto result = problem.solve(igmp::StopCondition::time_limit(10.0));
    benchmark::DoNotOptimize(result.path.data());
    solved += result.solved() ? 1.0 : 0.0;
    runs += 1.0;
  }
  state.counters["success"] = runs > 0 ? solved / runs : 0.0;
}

void BM_FullPlanCapRrtDefaultCell(benchmark::State& state) {
  run_plan(state, igmp::spacejustin::PlannerVariant::kCapRrt);
}
BENCHMARK(BM_FullPlanCapRrtDefaultCell)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
