/// @file thesis_tables.cpp
/// The scenario benchmark of thesis chapter 6: runs Grasp-RRT, PCA-RRT, CAP-RRT and the sequential
/// OMPL pipeline on the eight scene cells of Fig. 6.1 and prints Tables 6.1-6.4 (time to grasp,
/// mean +- std, median, success), 6.5 (phase split of CAP-RRT, tabletop with obstacles, soda can),
/// 6.6 (simple vs detailed collision geometry, cupboard, soda can, CAP-RRT) and the motion-core
/// comparison (igmp::RrtConnect vs OMPL RRTConnect on the same start, goals and checker), with the
/// thesis' numbers (thesis chapter 6, Tables 6.1-6.6) beside ours.
///
/// Usage: thesis_tables [--runs N] [--time-limit S] [--planners LIST] [--cells LIST] [--csv FILE]
///        [--markdown FILE] [--seed-base N] [--tables LIST] [--core-goals K]
///   LIST is comma-separated; planners: grasp-rrt,pca-rrt,cap-rrt,sequential-ompl; cells: the
///   SceneCell names (e.g. tabletop-free-can); tables: main,phases,geometry,core (the default) and
///   the ablations retreat, local, draws, hand, newest and every (on request: PCA-RRT and CAP-RRT,
///   whatever --planners says, with and without one of our additions, kAblations below:
///   SpaceJustin's world -x retreat chain, GraspMotionPlannerSettings::retreat_world_directions;
///   the goal trees' local sampling, GraspMotionPlannerSettings::goal_local_probability; the
///   hand-pose redraws before the first goal, GraspMotionPlannerSettings::first_goal_pose_draws (a
///   pose is redrawn when CAP-RRT's capability map or, for both variants, the open-hand test
///   rejects it); the open-hand test before IK, GraspMotionPlannerSettings::hand_pose_precheck;
///   the goal trees' local samples around their newest nodes,
///   GraspMotionPlannerSettings::goal_local_recent_fraction; the goal trees' local samples on
///   every turn instead of half of them, GraspMotionPlannerSettings::goal_local_probability 1
///   against 0.5; the fingers' reach test before IK, GraspMotionPlannerSettings::reach_precheck;
///   the fingertip refinement, GraspEvaluatorSettings::refine_fingertips; per seed the run with it
///   first, then the one without).
/// Every run's time is the wall time of one query on this machine, single-threaded: the per-query
/// set-up (scene, FCL checker, pointshell, capability-map filtering) plus the search. The shared
/// offline data (finger workspaces, the capability map, loaded from its cache) is built once before
/// the runs and not counted, as in the thesis.
#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <numeric>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include <ompl/config.h>

#include "baselines/grasp_rrt.hpp"
#include "baselines/ompl_bridge.hpp"
#include "baselines/sequential.hpp"
#include "igmp/models/spacejustin/planning.hpp"
#include "igmp/planning/interpolating_motion_validator.hpp"
#include "igmp/planning/rrt_connect.hpp"
#include "thesis_published.hpp"

#ifndef IGMP_BUILD_TYPE
#define IGMP_BUILD_TYPE "unknown"
#endif

namespace {

using namespace igmp;
using spacejustin::Arm;
using spacejustin::GeometryDetail;
using spacejustin::Hand;
using spacejustin::SceneCell;
using Q = Arm::Configuration;
using F = Hand::FingerJoints;
using Clock = std::chrono::steady_clock;

/// An ablation table: PCA-RRT and CAP-RRT with and without one of our additions to the thesis.
struct Ablation {
  std::string_view table;   ///< its --tables name
  std::string_view suffix;  ///< planner-name suffix of the runs without the addition
  std::string_view what;    ///< the addition, for the table's heading
  void (*switch_off)(spacejustin::ProblemSettings&);
};
constexpr std::array<Ablation, 8> kAblations{{
    {"retreat", "-no-world-retreat",
     "the world -x retreat chain (`spacejustin::default_planner_settings()`)",
     [](spacejustin::ProblemSettings& s) { s.planner.retreat_world_directions.clear(); }},
    {"local", "-no-goal-local",
     "the goal trees' local sampling (`GraspMotionPlannerSettings::goal_local_probability`)",
     [](spacejustin::ProblemSettings& s) { s.planner.goal_local_probability = 0.0; }},
    {"draws", "-one-pose-draw",
     "the hand-pose redraws before the first goal "
     "(`GraspMotionPlannerSettings::first_goal_pose_draws`)",
     [](spacejustin::ProblemSettings& s) { s.planner.first_goal_pose_draws = 1; }},
    {"hand", "-no-hand-check",
     "the open-hand test before IK (`GraspMotionPlannerSettings::hand_pose_precheck`)",
     [](spacejustin::ProblemSettings& s) { s.planner.hand_pose_precheck = false; }},
    {"newest", "-local-all-nodes",
     "the goal trees' local samples around their newest nodes "
     "(`GraspMotionPlannerSettings::goal_local_recent_fraction`)",
     [](spacejustin::ProblemSettings& s) { s.planner.goal_local_recent_fraction = 1.0; }},
    {"every", "-local-half",
     "the goal trees' local samples on every turn "
     "(`GraspMotionPlannerSettings::goal_local_probability` 1 against 0.5)",
     [](spacejustin::ProblemSettings& s) { s.planner.goal_local_probability = 0.5; }},
    {"reach", "-no-reach-check",
     "the fingers' reach test before IK (`GraspMotionPlannerSettings::reach_precheck`)",
     [](spacejustin::ProblemSettings& s) { s.planner.reach_precheck = false; }},
    {"fingertips", "-lookup-joints",
     "the fingertip refinement onto the contacts (`GraspEvaluatorSettings::refine_fingertips`)",
     [](spacejustin::ProblemSettings& s) { s.grasp.refine_fingertips = false; }},
}};

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// ---- options ---------------------------------------------------------------------------------

struct Options {
  int runs = 50;
  double time_limit = 100.0;
  std::vector<std::string> planners = {"grasp-rrt", "pca-rrt", "cap-rrt", "sequential-ompl"};
  std::vector<SceneCell> cells;
  std::string csv;
  std::string markdown;
  std::uint64_t seed_base = 1;
  std::vector<std::string> tables = {"main", "phases", "geometry", "core"};
  std::size_t core_goals = 5;
};

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

void usage() {
  std::cerr << "usage: thesis_tables [--runs N] [--time-limit S] [--planners LIST] [--cells LIST]\n"
               "                     [--csv FILE] [--markdown FILE] [--seed-base N]\n"
               "                     [--tables main,phases,geometry,core,\n"
               "                               retreat,local,draws,hand,newest,every,reach,\n"
               "                               fingertips]\n"
               "                     [--core-goals K]\n"
               "  planners: grasp-rrt,pca-rrt,cap-rrt,sequential-ompl\n"
               "  cells: tabletop|cupboard - free|obstacles - can|bottle, e.g. tabletop-free-can\n";
}

bool has(const std::vector<std::string>& list, const std::string& item) {
  return std::find(list.begin(), list.end(), item) != list.end();
}

/// True when `table` names one of kAblations.
bool is_ablation_table(const std::string& table) {
  return std::any_of(kAblations.begin(), kAblations.end(),
                     [&](const Ablation& a) { return a.table == table; });
}

Options parse(int argc, char** argv) {
  Options o;
  for (const SceneCell& c : SceneCell::all()) o.cells.push_back(c);
  auto value = [&](int& i) -> std::string {
    if (i + 1 >= argc) throw std::runtime_error(std::string("missing value after ") + argv[i]);
    return argv[++i];
  };
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--runs") {
      o.runs = std::stoi(value(i));
      if (o.runs < 1) throw std::runtime_error("--runs must be >= 1");
    } else if (a == "--time-limit") {
      o.time_limit = std::stod(value(i));
      if (!(o.time_limit > 0.0)) throw std::runtime_error("--time-limit must be > 0");
    } else if (a == "--planners") {
      o.planners = split(value(i));
      for (const auto& p : o.planners)
        if (!has({"grasp-rrt", "pca-rrt", "cap-rrt", "sequential-ompl"}, p))
          throw std::runtime_error("unknown planner '" + p + "'");
    } else if (a == "--cells") {
      o.cells.clear();
      for (const auto& name : split(value(i))) {
        const auto cell = SceneCell::parse(name);
        if (!cell) throw std::runtime_error("unknown cell '" + name + "'");
        o.cells.push_back(*cell);
      }
    } else if (a == "--csv") {
      o.csv = value(i);
    } else if (a == "--markdown") {
      o.markdown = value(i);
    } else if (a == "--seed-base") {
      o.seed_base = std::stoull(value(i));
    } else if (a == "--tables") {
      o.tables = split(value(i));
      for (const auto& t : o.tables)
        if (!has({"main", "phases", "geometry", "core"}, t) && !is_ablation_table(t))
          throw std::runtime_error("unknown table '" + t + "'");
    } else if (a == "--core-goals") {
      o.core_goals = static_cast<std::size_t>(std::stoul(value(i)));
      if (o.core_goals == 0) throw std::runtime_error("--core-goals must be >= 1");
    } else if (a == "--help" || a == "-h") {
      usage();
      std::exit(0);
    } else {
      throw std::runtime_error("unknown option '" + a + "'");
    }
  }
  return o;
}

// ---- machine ---------------------------------------------------------------------------------

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(colon + 2);
    }
  return "unknown";
}

std::string machine_text() {
  std::ostringstream m;
  m << "CPU: " << cpu_model() << "; logical cores: " << std::thread::hardware_concurrency()
    << "; compiler: "
#if defined(__clang__)
    << "clang " << __clang_version__
#elif defined(__GNUC__)
    << "gcc " << __VERSION__
#else
    << "unknown"
#endif
    << "; build type: " << IGMP_BUILD_TYPE
#ifdef NDEBUG
    << " (NDEBUG)"
#else
    << " (assertions on)"
#endif
    << "; OMPL " << OMPL_MAJOR_VERSION << "." << OMPL_MINOR_VERSION << "." << OMPL_PATCH_VERSION
    << "; single-threaded runs";
  return m.str();
}

// ---- records and statistics ------------------------------------------------------------------

struct Record {
  std::string table;    // main, geometry, core, retreat
  std::string planner;  // grasp-rrt, pca-rrt, cap-rrt, sequential-ompl, igmp-rrtconnect, ...
                        // (table retreat: pca-rrt, pca-rrt-no-world-retreat, cap-rrt, ...)
  std::string cell;
  std::string geometry;  // simple / detailed
  int run = 0;
  std::uint64_t seed = 0;
  std::string status;
  bool solved = false;
  double seconds = 0.0;
  std::array<double, kPhaseCount> phases{};  // collision, reachability, icr, ik, rest
  std::size_t goals = 0;
  std::uint64_t iterations = 0;
  std::size_t waypoints = 0;
  double quality = 0.0;  // epsilon of the final grasp (Grasp-RRT) or Q_ICR (ours)
};

struct Summary {
  int runs = 0;
  int solved = 0;
  double mean = 0.0, stddev = 0.0, median = 0.0;
};

/// Time statistics over the solved runs (the thesis reports times of successful runs), success
/// over all.
Summary summarize(const std::vector<const Record*>& records) {
  Summary s;
  std::vector<double> t;
  for (const Record* r : records) {
    ++s.runs;
    if (r->solved) {
      ++s.solved;
      t.push_back(r->seconds);
    }
  }
  if (t.empty()) return s;
  s.mean = std::accumulate(t.begin(), t.end(), 0.0) / static_cast<double>(t.size());
  double var = 0.0;
  for (double x : t) var += (x - s.mean) * (x - s.mean);
  s.stddev = t.size() > 1 ? std::sqrt(var / static_cast<double>(t.size() - 1)) : 0.0;
  std::sort(t.begin(), t.end());
  const std::size_t n = t.size();
  s.median = n % 2 ? t[n / 2] : 0.5 * (t[n / 2 - 1] + t[n / 2]);
  return s;
}

std::vector<const Record*> select(const std::vector<Record>& all, const std::string& table,
                                  const std::string& planner, const std::string& cell,
                                  const std::string& geometry = "") {
  std::vector<const Record*> out;
  for (const Record& r : all)
    if (r.table == table && r.planner == planner && r.cell == cell &&
        (geometry.empty() || r.geometry == geometry))
      out.push_back(&r);
  return out;
}

std::string format_time(double seconds) {
  std::ostringstream o;
  if (seconds < 1e-3)
    o << std::fixed << std::setprecision(1) << seconds * 1e6 << " us";
  else if (seconds < 1.0)
    o << std::fixed << std::setprecision(1) << seconds * 1e3 << " ms";
  else
    o << std::fixed << std::setprecision(2) << seconds << " s";
  return o.str();
}

// ---- the runs --------------------------------------------------------------------------------

/// Shared offline data and the per-run factories.
class Bench {
 public:
  explicit Bench(const Options& options) : options_(options), context_(context_settings()) {
    seed_ompl_once();
  }

  const spacejustin::PlanningContext& context() const { return context_; }

  Record run_planner(const std::string& planner, SceneCell cell, GeometryDetail detail,
                     std::uint64_t seed) {
    Record r;
    r.planner = planner;
    r.cell = cell.name();
    r.geometry = detail == GeometryDetail::kSimple ? "simple" : "detailed";
    r.seed = seed;
    for (const auto variant :
         {spacejustin::PlannerVariant::kPcaRrt, spacejustin::PlannerVariant::kCapRrt}) {
      const std::string ours(spacejustin::to_string(variant));
      if (planner == ours) return run_ours(r, variant, nullptr, cell, detail, seed);
      for (const Ablation& ablation : kAblations)
        if (planner == ours + std::string(ablation.suffix))
          return run_ours(r, variant, &ablation, cell, detail, seed);
    }
    if (planner == "grasp-rrt") return run_grasp_rrt(r, cell, detail, seed);
    return run_sequential(r, cell, detail, seed);
  }

  /// The motion-core comparison for one cell: a goal set found once (fixed seed), then `runs`
  /// solves by each core with different seeds.
  void run_core(SceneCell cell, std::vector<Record>& out, const std::function<void()>& tick) {
    spacejustin::ProblemSettings ps = problem_settings(spacejustin::PlannerVariant::kCapRrt,
                                                       GeometryDetail::kSimple, options_.seed_base);
    spacejustin::PlanningProblem problem(context_, cell, ps);
    auto& checker = problem.checker();
    const Arm& arm = context_.robot().right_arm;
    const Q start = arm.home();
    const std::vector<F> open = spacejustin::start_fingers(context_.robot().hand);
    std::vector<Q> goals = collect_goals(cell, options_.core_goals, 10.0);
    SpaceJustinChecker::FingerSet set;
    for (std::size_t i = 0; i < set.size(); ++i) set[i] = open[i];
    checker.set_finger_joints(set);
    const double resolution = ps.collision.motion_resolution;
    for (int run = 0; run < options_.runs; ++run) {
      const std::uint64_t seed = options_.seed_base + static_cast<std::uint64_t>(run);
      for (const char* core : {"igmp-rrtconnect", "ompl-rrtconnect"}) {
        Record r;
        r.table = "core";
        r.planner = core;
        r.cell = cell.name();
        r.geometry = "simple";
        r.run = run;
        r.seed = seed;
        r.goals = goals.size();
        if (goals.empty()) {
          r.status = "no_goals";
        } else if (std::string(core) == "igmp-rrtconnect") {
          const auto t0 = Clock::now();
          InterpolatingMotionValidator<SpaceJustinChecker, Q> motion(checker, resolution);
          RrtConnect<Q, SpaceJustinChecker, decltype(motion)> rrt(
              arm.lower_limits(), arm.upper_limits(), checker, motion,
              RrtConnectSettings{ps.planner.range});
          Rng rng(seed);
          const auto res =
              rrt.solve(start, goals, StopCondition::time_limit(options_.time_limit), rng);
          r.seconds = seconds_since(t0);
          r.status = std::string(to_string(res.status));
          r.solved = res.status == Status::kSolved;
          r.iterations = res.iterations;
          r.waypoints = res.path.size();
        } else {
          baselines::OmplRrtConnect<Q, SpaceJustinChecker> ompl(
              arm.lower_limits(), arm.upper_limits(), checker,
              {ps.planner.range, resolution, baselines::OmplMotionChecking::kIgmpInterpolation});
          const auto res = ompl.solve(start, goals, options_.time_limit);
          r.seconds = res.seconds;
          r.status = std::string(to_string(res.status));
          r.solved = res.status == Status::kSolved;
          r.waypoints = res.path.size();
        }
        out.push_back(r);
        tick();
      }
    }
  }

 private:
  static void seed_ompl_once() { baselines::seed_ompl_once(12345u); }

  spacejustin::PlanningContext::Settings context_settings() const {
    spacejustin::PlanningContext::Settings s;
    s.load_capability_map =
        has(options_.planners, "cap-rrt") || has(options_.planners, "sequential-ompl") ||
        has(options_.tables, "geometry") || has(options_.tables, "phases") ||
        has(options_.tables, "core") ||
        std::any_of(options_.tables.begin(), options_.tables.end(), is_ablation_table);
    s.capability_map_progress = [](const CapabilityMapProgress& p) {
      std::cerr << "\rbuilding the capability map: phase " << static_cast<int>(p.phase) << " "
                << p.done << "/" << p.total << " (" << std::fixed << std::setprecision(0)
                << p.elapsed_seconds << " s)" << std::flush;
    };
    return s;
  }

  static spacejustin::ProblemSettings problem_settings(spacejustin::PlannerVariant variant,
                                                       GeometryDetail detail, std::uint64_t seed) {
    spacejustin::ProblemSettings ps;
    ps.variant = variant;
    ps.collision.detail = detail;
    ps.planner.seed = seed;
    return ps;
  }

  /// One PCA-RRT or CAP-RRT query; with `without` (an ablation table's runs), that addition
  /// switched off.
  Record& run_ours(Record& r, spacejustin::PlannerVariant variant, const Ablation* without,
                   SceneCell cell, GeometryDetail detail, std::uint64_t seed) {
    const auto t0 = Clock::now();
    spacejustin::ProblemSettings settings = problem_settings(variant, detail, seed);
    if (without != nullptr) without->switch_off(settings);
    spacejustin::PlanningProblem problem(context_, cell, settings);
    const double setup = seconds_since(t0);
    const auto remaining = std::max(1e-3, options_.time_limit - setup);
    const auto result = problem.solve(StopCondition::time_limit(remaining));
    r.seconds = seconds_since(t0);
    r.status = std::string(to_string(result.status));
    r.solved = result.solved();
    const auto& st = result.statistics;
    for (std::size_t p = 0; p < kPhaseCount; ++p)
      r.phases[p] = st.phases.seconds(static_cast<Phase>(p));
    r.phases[static_cast<std::size_t>(Phase::kRest)] += setup;  // per-query set-up is "rest"
    r.goals = st.goals_found;
    r.iterations = st.iterations;
    r.waypoints = result.path.size();
    r.quality = result.solved() ? result.grasp.icr_quality : 0.0;
    return r;
  }

  Record& run_grasp_rrt(Record& r, SceneCell cell, GeometryDetail detail, std::uint64_t seed) {
    const auto t0 = Clock::now();
    const spacejustin::Robot& robot = context_.robot();
    const spacejustin::Scene scene = spacejustin::make_scene(cell);
    // The same collision settings (resolution, safety margins, detail) as the igmp planners'
    // problems get from problem_settings(); each run builds its own checker.
    SpaceJustinChecker checker(
        context_.description(), robot, scene,
        problem_settings(spacejustin::PlannerVariant::kCapRrt, detail, seed).collision);
    const Pointshell shell = spacejustin::make_object_pointshell(scene.object);
    baselines::GraspRrtSettings gs;
    gs.seed = seed;
    baselines::GraspRrt<Arm, Hand, SpaceJustinChecker> planner(robot.right_arm, robot.hand, checker,
                                                               shell, scene.world_T_object, gs);
    const double setup = seconds_since(t0);
    const auto result =
        planner.solve(robot.right_arm.home(), spacejustin::start_fingers(robot.hand),
                      StopCondition::time_limit(std::max(1e-3, options_.time_limit - setup)));
    r.seconds = seconds_since(t0);
    r.status = std::string(to_string(result.status));
    r.solved = result.solved();
    const auto& st = result.statistics;
    r.phases[static_cast<std::size_t>(Phase::kCollision)] = st.seconds_collision;
    r.phases[static_cast<std::size_t>(Phase::kIcr)] = st.seconds_closing;  // grasp scoring
    r.phases[static_cast<std::size_t>(Phase::kRest)] =
        std::max(0.0, r.seconds - st.seconds_collision - st.seconds_closing);
    r.goals = result.solved() ? 1 : 0;
    r.iterations = st.iterations;
    r.waypoints = result.path.size();
    r.quality = result.epsilon;
    return r;
  }

  /// The CAP-RRT hand-position sampler for a cell, built as PlanningProblem builds it (the
  /// capability map filtered once around the object, section 4.1.2).
  std::unique_ptr<CapabilitySampler> make_cap_sampler(
      const spacejustin::PlanningProblem& problem) const {
    const spacejustin::Scene& scene = problem.scene();
    const Eigen::Vector3d half = 0.5 * scene.object_dimensions.size;
    const HollowBoxSettings region =
        spacejustin::hollow_box_settings(context_.robot().hand, Eigen::AlignedBox3d(-half, half),
                                         problem.settings().capability_filter_resolution);
    return std::make_unique<CapabilitySampler>(*context_.capability_map(),
                                               Eigen::Isometry3d::Identity(), scene.world_T_object,
                                               region, problem.settings().capability_sampler);
  }

  Record& run_sequential(Record& r, SceneCell cell, GeometryDetail detail, std::uint64_t seed) {
    const auto t0 = Clock::now();
    spacejustin::PlanningProblem problem(
        context_, cell, problem_settings(spacejustin::PlannerVariant::kCapRrt, detail, seed));
    SpaceJustinChecker& checker = problem.checker();
    auto sampler = make_cap_sampler(problem);
    const spacejustin::Robot& robot = context_.robot();
    baselines::GoalSearch search(robot.right_arm, context_.ik(), robot.hand, checker, *sampler,
                                 problem.evaluator(), problem.scene().world_T_object,
                                 problem.settings().planner);
    baselines::SequentialSettings ss;
    ss.seed = seed;
    ss.ompl.range = problem.settings().planner.range;
    ss.ompl.resolution = problem.settings().collision.motion_resolution;
    baselines::SequentialPipeline<decltype(search), Q, SpaceJustinChecker> pipeline(
        search, checker, robot.right_arm.lower_limits(), robot.right_arm.upper_limits(), ss);
    const double setup = seconds_since(t0);
    const auto result =
        pipeline.solve(robot.right_arm.home(), spacejustin::start_fingers(robot.hand),
                       std::max(1e-3, options_.time_limit - setup));
    r.seconds = seconds_since(t0);
    r.status = std::string(to_string(result.status));
    r.solved = result.solved();
    for (std::size_t p = 0; p < kPhaseCount; ++p)
      r.phases[p] = result.search.phases.seconds(static_cast<Phase>(p));
    r.phases[static_cast<std::size_t>(Phase::kRest)] =
        std::max(0.0, r.seconds - result.search.phases.measured_seconds());
    r.goals = result.goals_found;
    r.iterations = result.rounds;
    r.waypoints = result.path.size();
    r.quality = result.solved() ? result.grasp.icr_quality : 0.0;
    return r;
  }

  /// Up to k goal configurations for a cell by the sequential pipeline's grasp search.
  std::vector<Q> collect_goals(SceneCell cell, std::size_t k, double seconds) {
    spacejustin::PlanningProblem problem(
        context_, cell,
        problem_settings(spacejustin::PlannerVariant::kCapRrt, GeometryDetail::kSimple,
                         options_.seed_base));
    SpaceJustinChecker& checker = problem.checker();
    auto sampler = make_cap_sampler(problem);
    const spacejustin::Robot& robot = context_.robot();
    // The goals are the fixture of the motion-core table, not a measured subject: they are drawn
    // with the open-hand test off, so the goal set stays the one of the recorded results in
    // benchmarks/results/ (the test changes the random stream).
    GraspMotionPlannerSettings search_settings = problem.settings().planner;
    search_settings.hand_pose_precheck = false;
    baselines::GoalSearch search(robot.right_arm, context_.ik(), robot.hand, checker, *sampler,
                                 problem.evaluator(), problem.scene().world_T_object,
                                 search_settings);
    const Q start = robot.right_arm.home();
    const std::vector<F> open = spacejustin::start_fingers(robot.hand);
    Rng rng(options_.seed_base);
    baselines::GoalSearchStatistics st;
    std::vector<Q> goals;
    const auto t0 = Clock::now();
    while (goals.size() < k && seconds_since(t0) < seconds)
      if (auto g = search.attempt(start, open, rng, st)) goals.push_back(g->arm);
    return goals;
  }

  const Options& options_;
  spacejustin::PlanningContext context_;
};

// ---- output ----------------------------------------------------------------------------------

void write_csv(const std::string& path, const std::vector<Record>& records) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << "table,planner,cell,geometry,run,seed,status,solved,seconds,collision_s,reachability_s,"
         "icr_s,ik_s,rest_s,goals,iterations,waypoints,quality\n";
  out << std::setprecision(9);
  for (const Record& r : records) {
    out << r.table << ',' << r.planner << ',' << r.cell << ',' << r.geometry << ',' << r.run << ','
        << r.seed << ',' << r.status << ',' << (r.solved ? 1 : 0) << ',' << r.seconds;
    for (double p : r.phases) out << ',' << p;
    out << ',' << r.goals << ',' << r.iterations << ',' << r.waypoints << ',' << r.quality << '\n';
  }
}

using benchmarks::kThesisTable6_5;
using benchmarks::kThesisTable6_6Full;
using benchmarks::kThesisTable6_6Simple;
using benchmarks::thesis_entry;

std::string markdown(const Options& o, const std::vector<Record>& records,
                     const std::string& machine, double wall_seconds) {
  std::ostringstream md;
  md << "# Thesis chapter 6 reproduced (thesis_tables)\n\n";
  md << "Machine: " << machine << "\n\n";
  md << "Runs per entry: " << o.runs << ", time limit " << o.time_limit << " s, seeds "
     << o.seed_base << ".." << o.seed_base + static_cast<std::uint64_t>(o.runs) - 1
     << "; benchmark wall time " << std::fixed << std::setprecision(0) << wall_seconds
     << " s. Times are over the solved runs; success over all runs.\n\n";

  if (has(o.tables, "main")) {
    for (const char* object : {"can", "bottle"}) {
      bool any = false;
      for (const SceneCell& c : o.cells) any |= c.name().find(object) != std::string::npos;
      if (!any) continue;
      md << "## Tables 6."
         << (std::string(object) == "can" ? "1/6.2 (soda can)" : "3/6.4 (shampoo bottle)")
         << "\n\n| cell | planner | ours: mean +- std | median | success | thesis: mean +- std | "
            "success | thesis mean / our mean |\n|---|---|---|---|---|---|---|---|\n";
      for (const SceneCell& c : o.cells) {
        if (c.name().find(object) == std::string::npos) continue;
        for (const std::string& p : o.planners) {
          const Summary s = summarize(select(records, "main", p, c.name(), "simple"));
          if (s.runs == 0) continue;
          md << "| " << c.name() << " | " << p << " | ";
          if (s.solved > 0)
            md << format_time(s.mean) << " +- " << format_time(s.stddev) << " | "
               << format_time(s.median);
          else
            md << "- | -";
          md << " | " << std::setprecision(0) << 100.0 * s.solved / s.runs << " % (" << s.solved
             << "/" << s.runs << ") | ";
          if (const auto t = thesis_entry(p, c.name())) {
            md << std::setprecision(2) << t->mean_seconds << " +- " << t->stddev_seconds << " s | "
               << std::setprecision(0) << t->success_percent << " % | ";
            if (s.solved > 0)
              md << std::setprecision(0) << t->mean_seconds / s.mean << "x";
            else
              md << "-";
          } else {
            md << "- | - | -";
          }
          md << " |\n";
        }
      }
      md << "\n";
    }
  }

  if (has(o.tables, "phases")) {
    const auto rs = select(records, "main", "cap-rrt", "tabletop-obstacles-can", "simple");
    std::array<double, kPhaseCount> sum{};
    double total = 0.0;
    int n = 0;
    for (const Record* r : rs) {
      if (!r->solved) continue;
      ++n;
      total += r->seconds;
      for (std::size_t p = 0; p < kPhaseCount; ++p) sum[p] += r->phases[p];
    }
    md << "## Table 6.5: time split of CAP-RRT, tabletop with obstacles, soda can (mean of " << n
       << " solved runs)\n\n| | total | collision | reachability | ICR | IK | rest "
          "|\n|---|---|---|---|---|---|---|\n";
    if (n > 0) {
      md << "| ours | " << format_time(total / n);
      for (std::size_t p = 0; p < kPhaseCount; ++p) md << " | " << format_time(sum[p] / n);
      md << " |\n| ours % | 100 %";
      for (std::size_t p = 0; p < kPhaseCount; ++p)
        md << " | " << std::setprecision(1) << 100.0 * sum[p] / total << " %";
      md << " |\n";
    }
    const auto& t = kThesisTable6_5;
    const auto percent = [&](double part) { return 100.0 * part / t.total; };
    md << "| thesis | " << format_time(t.total) << " | " << format_time(t.collision) << " | "
       << format_time(t.reachability) << " | " << format_time(t.icr) << " | (in rest) | "
       << format_time(t.rest) << " |\n| thesis % | 100 % | " << std::setprecision(1)
       << percent(t.collision) << " % | " << percent(t.reachability) << " % | " << percent(t.icr)
       << " % | (in rest) | " << percent(t.rest) << " % |\n\n";
  }

  if (has(o.tables, "geometry")) {
    md << "## Table 6.6: simple vs detailed collision geometry, CAP-RRT, cupboard, soda can\n\n"
          "| geometry | ours: mean +- std | median | success | thesis (OpenRAVE) "
          "|\n|---|---|---|---|---|\n";
    for (const char* g : {"simple", "detailed"}) {
      const Summary s = summarize(select(records, "geometry", "cap-rrt", "cupboard-free-can", g));
      const auto& thesis = std::string(g) == "simple" ? kThesisTable6_6Simple : kThesisTable6_6Full;
      if (s.runs == 0) continue;
      md << "| " << g << " | ";
      if (s.solved > 0)
        md << format_time(s.mean) << " +- " << format_time(s.stddev) << " | "
           << format_time(s.median);
      else
        md << "- | -";
      md << " | " << std::setprecision(0) << 100.0 * s.solved / s.runs << " % | "
         << std::setprecision(2) << thesis.mean_seconds << " +- " << thesis.stddev_seconds
         << " s |\n";
    }
    md << "\n";
  }

  for (const Ablation& ablation : kAblations) {
    if (!has(o.tables, std::string(ablation.table))) continue;
    const std::string table(ablation.table);
    md << "## Ablation: " << ablation.what
       << ", runs alternating seed by seed\n\n| cell | planner | with: median | success | without: "
          "median | success | with / without (medians) |\n|---|---|---|---|---|---|---|\n";
    for (const SceneCell& c : o.cells)
      for (const char* p : {"pca-rrt", "cap-rrt"}) {
        const Summary with = summarize(select(records, table, p, c.name()));
        const Summary without = summarize(
            select(records, table, std::string(p) + std::string(ablation.suffix), c.name()));
        if (with.runs == 0) continue;
        md << "| " << c.name() << " | " << p << " | "
           << (with.solved ? format_time(with.median) : "-") << " | " << with.solved << "/"
           << with.runs << " | " << (without.solved ? format_time(without.median) : "-") << " | "
           << without.solved << "/" << without.runs << " | ";
        if (with.solved && without.solved)
          md << std::setprecision(2) << with.median / without.median;
        else
          md << "-";
        md << " |\n";
      }
    md << "\n";
  }

  if (has(o.tables, "core")) {
    md << "## Motion core: igmp::RrtConnect vs OMPL RRTConnect (same start, goal set, checker, "
          "range, resolution)\n\n| cell | goals | igmp median | igmp success | OMPL median | OMPL "
          "success | OMPL / igmp (medians) |\n|---|---|---|---|---|---|---|\n";
    for (const SceneCell& c : o.cells) {
      const auto a = select(records, "core", "igmp-rrtconnect", c.name());
      const auto b = select(records, "core", "ompl-rrtconnect", c.name());
      if (a.empty()) continue;
      const Summary sa = summarize(a), sb = summarize(b);
      md << "| " << c.name() << " | " << a.front()->goals << " | "
         << (sa.solved ? format_time(sa.median) : "-") << " | " << sa.solved << "/" << sa.runs
         << " | " << (sb.solved ? format_time(sb.median) : "-") << " | " << sb.solved << "/"
         << sb.runs << " | ";
      if (sa.solved && sb.solved)
        md << std::setprecision(2) << sb.median / sa.median << "x";
      else
        md << "-";
      md << " |\n";
    }
    md << "\n";
  }
  return md.str();
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options options = parse(argc, argv);
    const std::string machine = machine_text();
    std::cerr << machine << "\n";
    const auto t0 = Clock::now();
    Bench bench(options);
    std::cerr << "\ncontext ready after " << format_time(seconds_since(t0)) << "\n";

    std::vector<Record> records;
    const bool geometry = has(options.tables, "geometry");
    const bool core = has(options.tables, "core");
    std::size_t ablation_runs = 0;
    for (const Ablation& ablation : kAblations)
      if (has(options.tables, std::string(ablation.table)))
        ablation_runs += 4 * options.cells.size() * options.runs;
    const std::size_t main_total =
        has(options.tables, "main") || has(options.tables, "phases")
            ? options.cells.size() * options.planners.size() * options.runs
            : 0;
    const std::size_t total = main_total + (geometry ? 2 * options.runs : 0) +
                              (core ? 2 * options.cells.size() * options.runs : 0) + ablation_runs;
    std::size_t done = 0;
    auto progress = [&](const Record& r) {
      ++done;
      std::cerr << "\r[" << done << "/" << total << "] " << std::fixed << std::setprecision(0)
                << seconds_since(t0) << " s  " << r.planner << " " << r.cell << " " << r.geometry
                << " run " << r.run << ": " << r.status << " " << format_time(r.seconds)
                << "          " << std::flush;
    };

    // One run of `planner`, recorded in `table` with its run index and shown in the progress line.
    auto run_and_record = [&](const char* table, const std::string& planner, SceneCell cell,
                              GeometryDetail detail, int run) {
      Record r = bench.run_planner(planner, cell, detail,
                                   options.seed_base + static_cast<std::uint64_t>(run));
      r.table = table;
      r.run = run;
      records.push_back(r);
      progress(records.back());
    };
    if (has(options.tables, "main") || has(options.tables, "phases"))
      for (const SceneCell& cell : options.cells)
        for (const std::string& planner : options.planners)
          for (int run = 0; run < options.runs; ++run)
            run_and_record("main", planner, cell, GeometryDetail::kSimple, run);
    if (geometry)
      for (GeometryDetail d : {GeometryDetail::kSimple, GeometryDetail::kDetailed})
        for (int run = 0; run < options.runs; ++run)
          run_and_record("geometry", "cap-rrt", *SceneCell::parse("cupboard-free-can"), d, run);
    for (const Ablation& ablation : kAblations) {  // with and without, alternating seed by seed
      const std::string table(ablation.table);
      if (!has(options.tables, table)) continue;
      for (const SceneCell& cell : options.cells)
        for (const std::string planner : {"pca-rrt", "cap-rrt"})
          for (int run = 0; run < options.runs; ++run)
            for (const std::string& arm : {planner, planner + std::string(ablation.suffix)})
              run_and_record(table.c_str(), arm, cell, GeometryDetail::kSimple, run);
    }
    if (core)
      for (const SceneCell& cell : options.cells)
        bench.run_core(cell, records, [&] { progress(records.back()); });
    std::cerr << "\n";

    const double wall = seconds_since(t0);
    const std::string md = markdown(options, records, machine, wall);
    std::cout << md;
    if (!options.csv.empty()) write_csv(options.csv, records);
    if (!options.markdown.empty()) {
      std::ofstream out(options.markdown);
      if (!out) throw std::runtime_error("cannot write " + options.markdown);
      out << md;
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "thesis_tables: " << e.what() << "\n";
    usage();
    return 2;
  }
}
