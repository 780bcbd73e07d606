// Precision and recall of a robot's capability map (CAP-RRT's reachability test before IK,
// thesis section 4.1.2) against the ground truth the map stands for: the numeric IK finds an arm
// configuration for the hand pose (seeded at the start posture, with its random restarts) and
// that configuration passes the planning checker (open hand, the scene's margins). The hand poses
// are the ones CAP-RRT queries: positions uniform in the hollow box around the object
// (hollow_box_for_hand, every side), orientations by the planner's rule for the hand
// (planner_hand_pose). Per scene it prints the poses, the ground-truth positives, what the map
// accepts, precision = both / map and recall = both / truth; --csv writes one row per pose.
//
//   capability_map_recall --robot R.urdf --hand R.hand.yaml [--poses 20000] [--seed 1]
//                         [--map PATH] [--fk-samples N] [--ik-attempts N] [--min-neighbors N]
//                         [--csv FILE] SCENE.yaml [SCENE.yaml ...]
//
// --fk-samples, --ik-attempts and --min-neighbors change CapabilityMapSettings (the map is then
// built again unless --map names a cache file built with those settings).
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "igmp/core/random.hpp"
#include "igmp/io/robot_files.hpp"
#include "igmp/io/yaml/scene_yaml.hpp"
#include "igmp/planning/robot_planning.hpp"
#include "scene_mesh_loader.hpp"

namespace {

[[noreturn]] void usage(const std::string& message) {
  std::cerr << "capability_map_recall: " << message
            << "\nusage: capability_map_recall --robot R.urdf --hand R.hand.yaml [--poses N] "
               "[--seed N] [--map PATH] [--fk-samples N] [--ik-attempts N] [--min-neighbors N] "
               "[--csv FILE] SCENE.yaml...\n";
  std::exit(2);
}

}  // namespace

int main(int argc, char** argv) {
  std::string urdf, hand, csv, map_path;
  long poses = 20000;
  std::uint64_t seed = 1;
  long fk_samples = -1, ik_attempts = -1, min_neighbors = -1;
  std::vector<std::string> scenes;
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
    else if (arg == "--map")
      map_path = value();
    else if (arg == "--poses")
      poses = std::atol(value().c_str());
    else if (arg == "--seed")
      seed = std::strtoull(value().c_str(), nullptr, 10);
    else if (arg == "--fk-samples")
      fk_samples = std::atol(value().c_str());
    else if (arg == "--ik-attempts")
      ik_attempts = std::atol(value().c_str());
    else if (arg == "--min-neighbors")
      min_neighbors = std::atol(value().c_str());
    else if (arg.rfind("--", 0) == 0)
      usage("unknown option " + arg);
    else
      scenes.push_back(arg);
  }
  if (urdf.empty() || hand.empty() || scenes.empty()) usage("--robot, --hand and a scene needed");
  if (poses < 1) usage("--poses must be positive");
  try {
    const igmp::RobotDescription robot = igmp::load_robot(urdf, hand);
    igmp::RobotPlanningContext::Settings context_settings;
    context_settings.capability_map_path = map_path;
    context_settings.capability_map_notice = [](const std::string& why) {
      std::fprintf(stderr, "capability map: %s\n", why.c_str());
    };
    {
      const igmp::TreeHand tree_hand(robot.tree, robot.arm.tool_link, robot.hand);
      igmp::CapabilityMapSettings map = igmp::robot_capability_map_settings(tree_hand);
      if (fk_samples >= 0) map.fk_samples = static_cast<std::uint64_t>(fk_samples);
      if (ik_attempts >= 0) map.ik_attempts_per_voxel = static_cast<std::uint32_t>(ik_attempts);
      if (min_neighbors >= 0) map.min_reached_neighbors = static_cast<std::uint32_t>(min_neighbors);
      context_settings.capability_map = map;
    }
    const igmp::RobotPlanningContext context(robot, context_settings);
    const igmp::CapabilityMapSettings& used = *context_settings.capability_map;
    std::printf(
        "%s: map of %llu FK samples, %u IK attempts per voxel, min %u reached neighbours "
        "(%s in %.1f s), %ld poses per scene\n",
        context.robot().name.c_str(), static_cast<unsigned long long>(used.fk_samples),
        used.ik_attempts_per_voxel, used.min_reached_neighbors,
        context.capability_map_built() ? "built" : "loaded", context.capability_map_seconds(),
        poses);
    std::printf("%-28s %8s %8s %8s %8s %10s %8s\n", "scene", "poses", "truth", "map", "both",
                "precision", "recall");
    std::ofstream rows;
    if (!csv.empty()) {
      rows.open(csv);
      rows << "robot,scene,pose,x,y,z,qw,qx,qy,qz,ik_and_valid,map\n";
    }
    for (const std::string& file : scenes) {
      igmp::RobotProblemSettings settings;  // CAP-RRT, the planner's checker and rules
      igmp::RobotPlanningProblem problem(
          context, igmp::load_scene_file(file, igmp::bench::scene_mesh_loader()), settings);
      const igmp::RobotScene& scene = problem.scene();  // in the arm's base frame
      const Eigen::Vector3d half = scene.object.half_extents();
      const igmp::HollowBoxSettings region = igmp::hollow_box_for_hand(
          context.hand(), Eigen::AlignedBox3d(-half, half), settings.capability_filter_resolution);
      const Eigen::AlignedBox3d outer(
          region.object_box.min() - Eigen::Vector3d::Constant(region.outer_margin),
          region.object_box.max() + Eigen::Vector3d::Constant(region.outer_margin));
      const Eigen::AlignedBox3d inner(
          region.object_box.min() - Eigen::Vector3d::Constant(region.inner_margin),
          region.object_box.max() + Eigen::Vector3d::Constant(region.inner_margin));
      igmp::Rng rng(seed);
      long truth = 0, accepted = 0, both = 0;
      for (long k = 0; k < poses; ++k) {
        Eigen::Vector3d p;
        do {
          p = igmp::uniform_in_box(rng, outer.min(), outer.max());
        } while (inner.contains(p));
        const Eigen::Isometry3d arm_T_hand =
            scene.object.world_T_object *
            igmp::planner_hand_pose(context.hand(), problem.settings().planner, p, rng);
        const bool map_says = context.capability_map()->reachable(arm_T_hand);
        const auto q = context.ik().solve(arm_T_hand, problem.start(), rng);
        const bool reachable = q && problem.checker().is_valid(*q);
        truth += reachable;
        accepted += map_says;
        both += reachable && map_says;
        if (rows.is_open()) {
          const Eigen::Quaterniond r(arm_T_hand.linear());
          rows << context.robot().name << ',' << scene.name << ',' << k << ','
               << arm_T_hand.translation().x() << ',' << arm_T_hand.translation().y() << ','
               << arm_T_hand.translation().z() << ',' << r.w() << ',' << r.x() << ',' << r.y()
               << ',' << r.z() << ',' << reachable << ',' << map_says << '\n';
        }
      }
      std::printf("%-28s %8ld %8ld %8ld %8ld %10.3f %8.3f\n", scene.name.c_str(), poses, truth,
                  accepted, both, accepted > 0 ? double(both) / double(accepted) : 0.0,
                  truth > 0 ? double(both) / double(truth) : 0.0);
      std::fflush(stdout);
    }
    return 0;
  } catch (const igmp::Error& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}
