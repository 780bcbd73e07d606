// The demo: a robot plans a grasp and the path to it, at once (thesis Alg. 1-3). By default
// SpaceJustin's right arm in one of the built-in chapter-6 cells; with --robot, --hand and
// --scene any robot described by a URDF and a hand file, in a scene file.
//
//   plan_grasp [--cell tabletop-free-can] [--planner cap-rrt|pca-rrt] [--seed 1]
//              [--time-limit 30] [--geometry simple|detailed] [--output result.json]
//              [--map PATH] [--quiet]
//   plan_grasp --robot R.urdf --hand R.hand.yaml --scene S.yaml [--planner ...] [--seed ...]
//   plan_grasp --scene examples/robots/iiwa14/scenes/tabletop-mug.yaml  (the robot next to it)
//
// Prints a summary (status, time, grasp quality, region sizes, path length, phase split) and
// writes the path, the grasp, its contacts and regions, and the statistics as JSON.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#ifdef IGMP_EXAMPLES_WITH_MESH
#include "igmp/io/mesh/mesh_file.hpp"
#endif
#include "igmp/io/plan_json.hpp"
#include "igmp/io/robot_files.hpp"
#include "igmp/io/yaml/scene_yaml.hpp"
#include "igmp/models/spacejustin/planning.hpp"
#include "igmp/planning/path.hpp"
#include "igmp/planning/robot_planning.hpp"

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
  std::string robot, hand, scene;  // a robot from files (all three or none)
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
               "  --quiet            no progress display\n"
               "  --robot FILE       a robot's URDF (with --hand and --scene: plan for it)\n"
               "  --hand FILE        its hand file (arm and hand groups, YAML)\n"
               "  --scene FILE       the scene file (obstacles, object, start; YAML); alone, the\n"
               "                     robot is the .urdf and .hand.yaml in the folder above it\n";
}

[[noreturn]] void fail_usage(const std::string& message) {
  std::cerr << "plan_grasp: " << message << "\n(run with --help for the options)\n";
  std::exit(2);
}

/// --scene alone: the robot is the one URDF and hand file in the folder above the scene's
/// (the layout of examples/robots/<robot>/scenes/).
void find_robot_files(Options& options) {
  namespace fs = std::filesystem;
  const fs::path robot_dir = fs::absolute(options.scene).parent_path().parent_path();
  std::vector<fs::path> urdfs, hands;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(robot_dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.ends_with(".hand.yaml"))
      hands.push_back(entry.path());
    else if (name.ends_with(".urdf"))
      urdfs.push_back(entry.path());
  }
  if (urdfs.size() != 1 || hands.size() != 1)
    fail_usage("--scene without --robot and --hand needs exactly one .urdf and one .hand.yaml in " +
               robot_dir.string() + " (found " + std::to_string(urdfs.size()) + " and " +
               std::to_string(hands.size()) + ")");
  options.robot = urdfs.front().string();
  options.hand = hands.front().string();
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
    } else if (arg == "--robot") {
      options.robot = value();
    } else if (arg == "--hand") {
      options.hand = value();
    } else if (arg == "--scene") {
      options.scene = value();
    } else {
      fail_usage("unknown option '" + std::string(arg) + "'");
    }
  }
  if (!options.scene.empty() && options.robot.empty() && options.hand.empty())
    find_robot_files(options);
  const bool any_file = !options.robot.empty() || !options.hand.empty() || !options.scene.empty();
  if (any_file && (options.robot.empty() || options.hand.empty() || options.scene.empty()))
    fail_usage("--robot, --hand and --scene go together");
  return options;
}

void print_map_progress(const igmp::CapabilityMapProgress& p) {
  static constexpr const char* kPhases[] = {"workspace bounds", "forward kinematics",
                                            "inverse kinematics", "done"};
  const double share = p.total > 0 ? 100.0 * static_cast<double>(p.done) / p.total : 100.0;
  std::fprintf(stderr, "\rbuilding the capability map (first run only): %-18s %5.1f %%  %6.1f s",
               kPhases[static_cast<int>(p.phase)], share, p.elapsed_seconds);
  if (p.phase == igmp::CapabilityMapProgress::Phase::kDone) std::fprintf(stderr, "\n");
}

void print_map_notice(const std::string& why) {
  std::fprintf(stderr, "capability map: %s\n", why.c_str());
}

void print_planner_progress(const igmp::GraspPlanProgress& p) {
  std::fprintf(stderr,
               "\r  %7.3f s  iterations %6llu  goals %3zu  best Q_ICR %8.0f  trees %zu + %zu   ",
               p.seconds, static_cast<unsigned long long>(p.iterations), p.goals_found,
               p.best_icr_quality, p.start_tree_size, p.goal_tree_nodes);
}

/// The summary of a result for any robot; `finger_name(f)` names finger f.
template <class Result, class FingerName>
void print_result(const Result& result, FingerName finger_name) {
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
    for (std::size_t f = 0; f < g.fingers.size(); ++f)
      if (g.fingers[f].in_contact)
        std::printf("  %-6s region of %zu points\n", finger_name(f).c_str(),
                    g.fingers[f].region.size());
    std::vector<std::decay_t<decltype(result.path.front().arm)>> arm;
    for (std::size_t i = 0; i <= result.approach_begin && i < result.path.size(); ++i)
      arm.push_back(result.path[i].arm);
    std::printf(
        "path: %zu waypoints (%zu arm + %zu finger closing), arm path length %.3f rad "
        "(%.3f before shortcutting)\n",
        result.path.size(), result.approach_begin + 1,
        result.path.size() - result.approach_begin - 1, igmp::path_length(arm),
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
}

/// A robot from its URDF and hand file in a scene file.
int plan_for_robot_files(const Options& options) {
  igmp::RobotPlanningContext::Settings context_settings;
  context_settings.load_capability_map = options.planner == sj::PlannerVariant::kCapRrt;
  context_settings.capability_map_path = options.map_path;
  if (!options.quiet) context_settings.capability_map_progress = print_map_progress;
  context_settings.capability_map_notice = print_map_notice;
  const auto t0 = std::chrono::steady_clock::now();
  const igmp::RobotPlanningContext context(igmp::load_robot(options.robot, options.hand),
                                           context_settings);
  const double setup_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  igmp::RobotProblemSettings settings;
  settings.planner_kind = options.planner == sj::PlannerVariant::kCapRrt
                              ? igmp::PlannerKind::kCapRrt
                              : igmp::PlannerKind::kPcaRrt;
  settings.collision.detail = options.geometry;
  settings.planner.seed = options.seed;
  if (!options.quiet) settings.planner.progress = print_planner_progress;
#ifdef IGMP_EXAMPLES_WITH_MESH
  const igmp::SceneMeshLoader mesh_loader = igmp::load_scaled_mesh_file;
#else
  const igmp::SceneMeshLoader mesh_loader = igmp::load_stl_mesh_file;
#endif
  igmp::RobotScene scene = igmp::load_scene_file(options.scene, mesh_loader);
  if (const auto* mesh = std::get_if<igmp::MeshObject>(&scene.object.surface)) {
    const igmp::MeshReport& r = mesh->report;
    std::printf(
        "object mesh %s: %zu vertices, %zu triangles, %s%s\n", mesh->file.c_str(), r.vertices,
        r.triangles,
        r.watertight() ? "closed"
                       : ("open (" + std::to_string(r.boundary_edges) + " boundary and " +
                          std::to_string(r.non_manifold_edges) + " non-manifold edges)")
                             .c_str(),
        r.flipped > 0 ? (", " + std::to_string(r.flipped) + " windings reversed").c_str() : "");
  }
  const std::string scene_name = scene.name;
  igmp::RobotPlanningProblem problem(context, std::move(scene), settings);
  std::printf("igmp: %s, scene %s, %s, seed %llu, time limit %.1f s\n",
              context.robot().name.c_str(), scene_name.c_str(),
              std::string(sj::to_string(options.planner)).c_str(),
              static_cast<unsigned long long>(options.seed), options.time_limit);
  std::printf("setup: %.2f s (allowed-collision matrix, finger workspaces%s)\n", setup_seconds,
              context.capability_map() == nullptr ? ""
              : context.capability_map_built()    ? ", capability map built and cached"
                                                  : ", capability map loaded from cache");
  const auto result = problem.solve(igmp::StopCondition::time_limit(options.time_limit));
  if (!options.quiet) std::fprintf(stderr, "\n");
  print_result(result, [&](std::size_t f) { return context.hand().finger_name(f); });
  igmp::save_plan_json(options.output,
                       {{"robot", context.robot().name},
                        {"frame", context.robot().arm.base_link},
                        {"scene", scene_name},
                        {"planner", std::string(sj::to_string(options.planner))},
                        {"seed", static_cast<long long>(options.seed)}},
                       problem.scene().object.world_T_object, result);
  std::printf("wrote %s (poses in the frame of %s)\n", options.output.c_str(),
              context.robot().arm.base_link.c_str());
  return result.solved() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const Options options = parse(argc, argv);
  try {
    if (!options.robot.empty()) return plan_for_robot_files(options);
    sj::PlanningContext::Settings context_settings;
    context_settings.load_capability_map = options.planner == sj::PlannerVariant::kCapRrt;
    context_settings.capability_map_path = options.map_path;
    if (!options.quiet) context_settings.capability_map_progress = print_map_progress;
    context_settings.capability_map_notice = print_map_notice;
    const auto t0 = std::chrono::steady_clock::now();
    const sj::PlanningContext context(context_settings);
    const double setup_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    sj::ProblemSettings settings;
    settings.variant = options.planner;
    settings.collision.detail = options.geometry;
    settings.planner.seed = options.seed;
    if (!options.quiet) settings.planner.progress = print_planner_progress;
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
    print_result(result, [](std::size_t f) { return sj::Hand::finger_name(f); });
    igmp::save_plan_json(options.output,
                         {{"robot", std::string("spacejustin")},
                          {"cell", options.cell.name()},
                          {"planner", std::string(sj::to_string(options.planner))},
                          {"seed", static_cast<long long>(options.seed)}},
                         problem.scene().world_T_object, result);
    std::printf("wrote %s\n", options.output.c_str());
    return result.solved() ? 0 : 1;
  } catch (const igmp::Error& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}
