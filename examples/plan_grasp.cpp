// The demo: SpaceJustin's right arm plans a grasp and the path to it, at once (thesis Alg. 1-3).
//
//   plan_grasp [--cell tabletop-free-can] [--planner cap-rrt|pca-rrt] [--seed 1]
//              [--time-limit 30] [--geometry simple|detailed] [--output result.json]
//              [--map PATH] [--quiet]
//
// Prints a summary (status, time, grasp quality, region sizes, path length, phase split) and
// writes the path, the grasp, its contacts and regions, and the statistics as JSON.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <string_view>

#include "igmp/models/spacejustin/planning.hpp"
#include "igmp/planning/path.hpp"

namespace {

namespace sj = igmp::spacejustin;

struct Options {
  sj::SceneCell cell = sj::SceneCell::default_cell();
  sj::PlannerVariant planner = sj::PlannerVariant::kCapRrt;
  std::uint64_t seed = 1;
  double time_limit = 30.0;
  sj::GeometryDetail geometry = sj::GeometryDetail::kSimple;
  std::string output = "result.json";
  std::string map_path;
  bool quiet = false;
};

void print_usage() {
  std::cout << "usage: plan_grasp [options]\n"
               "  --cell NAME        scene cell (default "
            << sj::SceneCell::default_cell().name() << "); one of:\n";
  for (const auto& cell : sj::SceneCell::all())
    std::cout << "                       " << cell.name() << "\n";
  std::cout << "  --planner NAME     cap-rrt (default) or pca-rrt\n"
               "  --seed N           planner seed (default 1)\n"
               "  --time-limit S     seconds (default 30)\n"
               "  --geometry KIND    simple (default) or detailed collision geometry\n"
               "  --output FILE      JSON result (default result.json)\n"
               "  --map PATH         capability-map cache file (default: see README)\n"
               "  --quiet            no progress display\n";
}

[[noreturn]] void fail_usage(const std::string& message) {
  std::cerr << "plan_grasp: " << message << "\n(run with --help for the options)\n";
  std::exit(2);
}

Options parse(int argc, char** argv) {
  Options options;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    auto value = [&]() -> std::string_view {
      if (i + 1 >= argc) fail_usage("option " + std::string(arg) + " needs a value");
      return argv[++i];
    };
    if (arg == "--help" || arg == "-h") {
      print_usage();
      std::exit(0);
    } else if (arg == "--cell") {
      const auto v = value();
      const auto cell = sj::SceneCell::parse(v);
      if (!cell) fail_usage("unknown scene cell '" + std::string(v) + "'");
      options.cell = *cell;
    } else if (arg == "--planner") {
      const auto v = value();
      const auto planner = sj::parse_planner_variant(v);
      if (!planner) fail_usage("unknown planner '" + std::string(v) + "'");
      options.planner = *planner;
    } else if (arg == "--seed") {
      options.seed = std::strtoull(std::string(value()).c_str(), nullptr, 10);
    } else if (arg == "--time-limit") {
      const std::string v(value());
      char* end = nullptr;
      options.time_limit = std::strtod(v.c_str(), &end);
      if (end == v.c_str() || !(options.time_limit > 0.0))
        fail_usage("--time-limit needs a positive number of seconds, got '" + v + "'");
    } else if (arg == "--geometry") {
      const auto v = value();
      if (v == "simple")
        options.geometry = sj::GeometryDetail::kSimple;
      else if (v == "detailed")
        options.geometry = sj::GeometryDetail::kDetailed;
      else
        fail_usage("--geometry must be simple or detailed, got '" + std::string(v) + "'");
    } else if (arg == "--output") {
      options.output = value();
    } else if (arg == "--map") {
      options.map_path = value();
    } else if (arg == "--quiet") {
      options.quiet = true;
    } else {
      fail_usage("unknown option '" + std::string(arg) + "'");
    }
  }
  return options;
}

// ---- JSON output (small hand-written writer; the demo has no JSON dependency) ----
template <class Derived>
void write_vector(std::ostream& out, const Eigen::MatrixBase<Derived>& v) {
  out << "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) out << (i ? ", " : "") << v(i);
  out << "]";
}

void write_pose(std::ostream& out, const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.linear());
  out << "{\"position\": ";
  write_vector(out, pose.translation());
  out << ", \"quaternion_wxyz\": [" << q.w() << ", " << q.x() << ", " << q.y() << ", " << q.z()
      << "]}";
}

void write_json(const std::string& path, const Options& options, const sj::PlanningProblem& problem,
                const sj::PlanningProblem::Result& result) {
  std::ofstream out(path);
  if (!out) throw igmp::IoError("plan_grasp: cannot write '" + path + "'");
  out.precision(10);
  const auto& s = result.statistics;
  out << "{\n  \"cell\": \"" << options.cell.name() << "\",\n  \"planner\": \""
      << sj::to_string(options.planner) << "\",\n  \"seed\": " << options.seed
      << ",\n  \"status\": \"" << igmp::to_string(result.status) << "\",\n  \"world_T_object\": ";
  write_pose(out, problem.scene().world_T_object);
  out << ",\n  \"path\": [";
  for (std::size_t i = 0; i < result.path.size(); ++i) {
    out << (i ? ",\n    " : "\n    ") << "{\"arm\": ";
    write_vector(out, result.path[i].arm);
    out << ", \"fingers\": [";
    for (std::size_t f = 0; f < result.path[i].fingers.size(); ++f) {
      if (f) out << ", ";
      write_vector(out, result.path[i].fingers[f]);
    }
    out << "]}";
  }
  out << "],\n  \"approach_begin\": " << result.approach_begin;
  if (result.solved()) {
    const igmp::Grasp& g = result.grasp;
    out << ",\n  \"grasp\": {\n    \"object_T_hand\": ";
    write_pose(out, g.object_T_hand);
    out << ",\n    \"world_T_hand\": ";
    write_pose(out, result.world_T_hand);
    out << ",\n    \"epsilon_quality\": " << g.epsilon_quality
        << ",\n    \"prototype_quality\": " << g.prototype_quality
        << ",\n    \"icr_quality\": " << g.icr_quality << ",\n    \"fingers\": [";
    for (std::size_t f = 0; f < g.fingers.size(); ++f) {
      const auto& finger = g.fingers[f];
      out << (f ? ",\n      " : "\n      ") << "{\"finger\": " << f
          << ", \"in_contact\": " << (finger.in_contact ? "true" : "false") << ", \"joints\": ";
      write_vector(out, finger.joints);
      if (finger.in_contact) {
        out << ", \"point\": " << finger.point << ", \"contact_point\": ";
        write_vector(out, finger.contact_point);
        out << ", \"contact_normal\": ";
        write_vector(out, finger.contact_normal);
        out << ", \"region\": [";
        for (std::size_t k = 0; k < finger.region.size(); ++k)
          out << (k ? ", " : "") << finger.region[k];
        out << "]";
      }
      out << "}";
    }
    out << "]\n  }";
  }
  out << ",\n  \"statistics\": {\"iterations\": " << s.iterations
      << ", \"goal_attempts\": " << s.goal_attempts << ", \"goals_found\": " << s.goals_found
      << ", \"ik_calls\": " << s.ik_calls << ", \"ik_failures\": " << s.ik_failures
      << ", \"map_rejections\": " << s.map_rejections
      << ", \"hand_pose_rejections\": " << s.hand_pose_rejections
      << ", \"hand_pose_checks\": " << s.hand_pose_checks
      << ", \"reach_rejections\": " << s.reach_rejections
      << ", \"reach_checks\": " << s.reach_checks
      << ", \"collision_rejections\": " << s.collision_rejections
      << ", \"grasp_rejections\": " << s.grasp_rejections
      << ", \"closing_rejections\": " << s.closing_rejections
      << ", \"start_tree_size\": " << s.start_tree_size
      << ", \"goal_tree_nodes\": " << s.goal_tree_nodes << ", \"state_checks\": " << s.state_checks
      << ", \"motion_checks\": " << s.motion_checks << ", \"seconds_total\": " << s.seconds_total
      << ", \"seconds_to_first_goal\": " << s.seconds_to_first_goal
      << ", \"seconds_shortcutting\": " << s.seconds_shortcutting << ", \"phases\": {";
  for (std::size_t p = 0; p < igmp::kPhaseCount; ++p) {
    const auto phase = static_cast<igmp::Phase>(p);
    out << (p ? ", " : "") << "\"" << igmp::to_string(phase) << "\": " << s.phases.seconds(phase);
  }
  out << "}}\n}\n";
}

std::vector<sj::Arm::Configuration> arm_part(const sj::PlanningProblem::Result& result) {
  std::vector<sj::Arm::Configuration> arm;
  for (std::size_t i = 0; i <= result.approach_begin && i < result.path.size(); ++i)
    arm.push_back(result.path[i].arm);
  return arm;
}

}  // namespace

int main(int argc, char** argv) {
  const Options options = parse(argc, argv);
  try {
    sj::PlanningContext::Settings context_settings;
    context_settings.load_capability_map = options.planner == sj::PlannerVariant::kCapRrt;
    context_settings.capability_map_path = options.map_path;
    if (!options.quiet)
      context_settings.capability_map_progress = [](const igmp::CapabilityMapProgress& p) {
        static constexpr const char* kPhases[] = {"workspace bounds", "forward kinematics",
                                                  "inverse kinematics", "done"};
        const double share = p.total > 0 ? 100.0 * static_cast<double>(p.done) / p.total : 100.0;
        std::fprintf(stderr,
                     "\rbuilding the capability map (first run only): %-18s %5.1f %%  %6.1f s",
                     kPhases[static_cast<int>(p.phase)], share, p.elapsed_seconds);
        if (p.phase == igmp::CapabilityMapProgress::Phase::kDone) std::fprintf(stderr, "\n");
      };
    const auto t0 = std::chrono::steady_clock::now();
    const sj::PlanningContext context(context_settings);
    const double setup_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    sj::ProblemSettings settings;
    settings.variant = options.planner;
    settings.collision.detail = options.geometry;
    settings.planner.seed = options.seed;
    if (!options.quiet)
      settings.planner.progress = [](const igmp::GraspPlanProgress& p) {
        std::fprintf(
            stderr,
            "\r  %7.3f s  iterations %6llu  goals %3zu  best Q_ICR %8.0f  trees %zu + %zu   ",
            p.seconds, static_cast<unsigned long long>(p.iterations), p.goals_found,
            p.best_icr_quality, p.start_tree_size, p.goal_tree_nodes);
      };
    sj::PlanningProblem problem(context, options.cell, settings);

    std::printf("igmp demo: SpaceJustin, %s, %s, seed %llu, time limit %.1f s, %s geometry\n",
                options.cell.name().c_str(), std::string(sj::to_string(options.planner)).c_str(),
                static_cast<unsigned long long>(options.seed), options.time_limit,
                options.geometry == sj::GeometryDetail::kSimple ? "simple" : "detailed");
    std::printf("setup: %.2f s (finger workspaces%s)\n", setup_seconds,
                context.capability_map() == nullptr ? ""
                : context.capability_map_built()    ? ", capability map built and cached"
                                                    : ", capability map loaded from cache");
    if (options.planner == sj::PlannerVariant::kCapRrt)
      std::printf("capability-map goal filtering: %zu candidate hand positions\n",
                  problem.capability_candidates());

    const auto result = problem.solve(igmp::StopCondition::time_limit(options.time_limit));
    if (!options.quiet) std::fprintf(stderr, "\n");
    const auto& s = result.statistics;
    std::printf("status: %s after %.3f s (%llu iterations, %zu goals found, first after %.3f s)\n",
                std::string(igmp::to_string(result.status)).c_str(), s.seconds_total,
                static_cast<unsigned long long>(s.iterations), s.goals_found,
                s.seconds_to_first_goal);
    if (result.solved()) {
      const igmp::Grasp& g = result.grasp;
      std::printf(
          "grasp: %zu fingers in contact, epsilon quality %.4f (prototype %.4f), Q_ICR %.0f\n",
          g.contact_count(), g.epsilon_quality, g.prototype_quality, g.icr_quality);
      static constexpr const char* kFingerNames[] = {"thumb", "index", "middle", "ring", "little"};
      for (std::size_t f = 0; f < g.fingers.size(); ++f)
        if (g.fingers[f].in_contact)
          std::printf("  %-6s region of %zu points\n", f < 5 ? kFingerNames[f] : "finger",
                      g.fingers[f].region.size());
      std::printf(
          "path: %zu waypoints (%zu arm + %zu finger closing), arm path length %.3f rad "
          "(%.3f before shortcutting)\n",
          result.path.size(), result.approach_begin + 1,
          result.path.size() - result.approach_begin - 1, igmp::path_length(arm_part(result)),
          s.path_length_before_shortcut);
    }
    std::printf("time split:");
    for (std::size_t p = 0; p < igmp::kPhaseCount; ++p) {
      const auto phase = static_cast<igmp::Phase>(p);
      const double share =
          s.seconds_total > 0 ? 100.0 * s.phases.seconds(phase) / s.seconds_total : 0;
      std::printf(" %s %.1f %%", std::string(igmp::to_string(phase)).c_str(), share);
    }
    std::printf("\n");
    write_json(options.output, options, problem, result);
    std::printf("wrote %s\n", options.output.c_str());
    return result.solved() ? 0 : 1;
  } catch (const igmp::Error& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}
