// The scenario benchmark for any robot: CAP-RRT and PCA-RRT on scene files, N seeds each, with the
// robot loaded from its URDF and hand file. Prints per scene and planner the solved share, the
// median and the 95th percentile of the time per query (its set-up included, as thesis_tables
// counts it) and of the iterations; --csv writes one row per run.
//
//   robot_tables --robot R.urdf --hand R.hand.yaml --runs 50 --time-limit 10
//                --csv out.csv [--object MESH ...] SCENE.yaml [SCENE.yaml ...]
//
// With --object (repeatable), each scene is run once per mesh, the mesh in place of the scene's
// object: upright, its bounding box centred where the old one was in x and y, its bottom on the
// old object's bottom; the row's scene is "<scene>/<mesh file stem>".
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "igmp/io/robot_files.hpp"
#include "igmp/io/yaml/scene_yaml.hpp"
#include "igmp/planning/robot_planning.hpp"
#include "scene_mesh_loader.hpp"

namespace {

/// The q-quantile of `values` by the nearest-rank rule (sorted copy).
double quantile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())));
  return values[std::min(values.size() - 1, rank == 0 ? 0 : rank - 1)];
}

/// `scene` with the mesh at `file` as its object (see the file comment).
igmp::RobotScene with_object(igmp::RobotScene scene, const std::string& file) {
  const Eigen::AlignedBox3d old_box = scene.object.bounding_box();
  igmp::MeshObject mesh;
  mesh.file = file;
  igmp::MeshFile read = igmp::bench::scene_mesh_loader()(file, 1.0);
  mesh.mesh = std::move(read.mesh);
  mesh.report = read.report;
  scene.object.surface = std::move(mesh);
  const Eigen::AlignedBox3d box = scene.object.bounding_box();
  // Old bottom centre and new bottom centre, both in the object frame; keep the orientation.
  const Eigen::Vector3d old_bottom(old_box.center().x(), old_box.center().y(), old_box.min().z());
  const Eigen::Vector3d new_bottom(box.center().x(), box.center().y(), box.min().z());
  scene.object.world_T_object.translation() +=
      scene.object.world_T_object.linear() * (old_bottom - new_bottom);
  scene.object.reference_point.reset();
  scene.object.torque_length.reset();
  scene.name += "/" + std::filesystem::path(file).stem().string();
  return scene;
}

[[noreturn]] void usage(const std::string& message) {
  std::cerr << "robot_tables: " << message
            << "\nusage: robot_tables --robot R.urdf --hand R.hand.yaml [--runs 50] "
               "[--time-limit 10] [--csv FILE] [--object MESH]... SCENE.yaml...\n";
  std::exit(2);
}

}  // namespace

int main(int argc, char** argv) {
  std::string urdf, hand, csv;
  int runs = 50;
  double time_limit = 10.0;
  std::vector<std::string> scenes, objects;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&] {
      if (i + 1 >= argc) usage(arg + " needs a value");
      return std::string(argv[++i]);
    };
    if (arg == "--robot")
      urdf = value();
    else if (arg == "--hand")
      hand = value();
    else if (arg == "--csv")
      csv = value();
    else if (arg == "--runs")
      runs = std::atoi(value().c_str());
    else if (arg == "--time-limit")
      time_limit = std::atof(value().c_str());
    else if (arg == "--object")
      objects.push_back(value());
    else if (arg.rfind("--", 0) == 0)
      usage("unknown option " + arg);
    else
      scenes.push_back(arg);
  }
  if (urdf.empty() || hand.empty() || scenes.empty()) usage("--robot, --hand and a scene needed");
  if (runs < 1 || !(time_limit > 0.0)) usage("--runs and --time-limit must be positive");
  try {
    igmp::RobotPlanningContext::Settings context_settings;
    context_settings.capability_map_notice = [](const std::string& why) {
      std::fprintf(stderr, "capability map: %s\n", why.c_str());
    };
    const igmp::RobotPlanningContext context(igmp::load_robot(urdf, hand), context_settings);
    std::ofstream rows;
    if (!csv.empty()) {
      rows.open(csv);
      rows << "robot,scene,planner,seed,status,seconds,iterations,goals,contacts,epsilon,q_icr\n";
    }
    std::printf("%s, %d runs per scene and planner, time limit %.1f s\n",
                context.robot().name.c_str(), runs, time_limit);
    std::printf("%-28s %-8s %8s %10s %10s %11s %11s\n", "scene", "planner", "solved", "median ms",
                "p95 ms", "median it", "p95 it");
    std::vector<igmp::RobotScene> cases;
    for (const std::string& file : scenes) {
      const igmp::RobotScene scene = igmp::load_scene_file(file, igmp::bench::scene_mesh_loader());
      if (objects.empty()) cases.push_back(scene);
      for (const std::string& object : objects) cases.push_back(with_object(scene, object));
    }
    for (const igmp::RobotScene& scene : cases) {
      for (const igmp::PlannerKind kind :
           {igmp::PlannerKind::kCapRrt, igmp::PlannerKind::kPcaRrt}) {
        const char* name = kind == igmp::PlannerKind::kCapRrt ? "cap-rrt" : "pca-rrt";
        std::vector<double> seconds, iterations;
        int solved = 0;
        for (int seed = 1; seed <= runs; ++seed) {
          igmp::RobotProblemSettings settings;
          settings.planner_kind = kind;
          settings.planner.seed = static_cast<std::uint64_t>(seed);
          // The time of one query includes its set-up (checker, pointshell, sampler), as in
          // thesis_tables; the context (finger workspaces, capability map) is offline.
          const auto t0 = std::chrono::steady_clock::now();
          igmp::RobotPlanningProblem problem(context, scene, settings);
          const auto result = problem.solve(igmp::StopCondition::time_limit(time_limit));
          const double query_seconds =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          const auto& s = result.statistics;
          solved += result.solved() ? 1 : 0;
          seconds.push_back(query_seconds);
          iterations.push_back(static_cast<double>(s.iterations));
          if (rows.is_open())
            rows << context.robot().name << ',' << scene.name << ',' << name << ',' << seed << ','
                 << igmp::to_string(result.status) << ',' << query_seconds << ',' << s.iterations
                 << ',' << s.goals_found << ',' << result.grasp.contact_count() << ','
                 << result.grasp.epsilon_quality << ',' << result.grasp.icr_quality << '\n';
        }
        std::printf("%-28s %-8s %5d/%-3d %10.1f %10.1f %11.0f %11.0f\n", scene.name.c_str(), name,
                    solved, runs, 1e3 * quantile(seconds, 0.5), 1e3 * quantile(seconds, 0.95),
                    quantile(iterations, 0.5), quantile(iterations, 0.95));
        std::fflush(stdout);
      }
    }
    return 0;
  } catch (const igmp::Error& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}
