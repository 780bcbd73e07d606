/// @file robot_planning.hpp
/// Integrated grasp and motion planning for any robot description (robot/robot_description.hpp)
/// in any scene (robot/scene.hpp): the shared read-only context (arm kinematics with the hand
/// frame as its tool, numeric IK, the hand, finger workspaces, the allowed-collision matrix, the
/// capability map) and one planning problem per scene, solved with PCA-RRT (thesis section 4.1.1)
/// or CAP-RRT (section 4.1.2). Everything defaults to the thesis' values; nothing here is tuned
/// for a particular robot.
///
/// Needs the FCL checker (target igmp::fcl).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "igmp/collision/fcl/allowed_collisions.hpp"
#include "igmp/collision/fcl/robot_checker.hpp"
#include "igmp/core/error.hpp"
#include "igmp/geometry/pointshell.hpp"
#include "igmp/geometry/pointshell_generators.hpp"
#include "igmp/geometry/superellipsoid.hpp"
#include "igmp/grasp/finger_workspace.hpp"
#include "igmp/grasp/grasp_evaluator.hpp"
#include "igmp/kinematics/chain_kinematics.hpp"
#include "igmp/kinematics/numeric_ik.hpp"
#include "igmp/planning/grasp_motion_planner.hpp"
#include "igmp/robot/allowed_collision_matrix.hpp"
#include "igmp/robot/robot_description.hpp"
#include "igmp/robot/scene.hpp"
#include "igmp/robot/tree_hand.hpp"
#include "igmp/sampling/capability_filter.hpp"
#include "igmp/sampling/capability_map_cache.hpp"
#include "igmp/sampling/capability_sampler.hpp"
#include "igmp/sampling/pca_sampler.hpp"
#include "igmp/sampling/superellipsoid_region.hpp"

namespace igmp {

/// The two planners of the thesis.
enum class PlannerKind {
  kCapRrt,  ///< hand positions from the capability map (section 4.1.2)
  kPcaRrt,  ///< hand positions from the superellipsoid region with PCA adaptation (4.1.1)
};

/// Name of the fixed link RobotPlanningContext adds to the tree at the hand frame.
inline constexpr const char* kHandFrameLink = "igmp_hand_frame";

/// The arm of `robot` with the hand frame as its tool: the chain base_link -> tool_link of a copy
/// of the tree with a fixed link kHandFrameLink at HandDescription::tool_T_hand.
[[nodiscard]] inline ChainKinematics arm_kinematics(const RobotDescription& robot) {
  KinematicTree tree = robot.tree;
  const auto tool = tree.find_link(robot.arm.tool_link);
  if (!tool)
    throw InvalidArgumentError("arm.tool_link", "no link named '" + robot.arm.tool_link + "'");
  Joint frame;
  frame.name = kHandFrameLink;
  frame.type = JointType::kFixed;
  frame.parent_link = *tool;
  frame.parent_T_joint = robot.hand.tool_T_hand;
  tree.add_joint(frame, kHandFrameLink);
  std::optional<Eigen::VectorXd> rest;
  if (robot.rest.size() != 0) rest = robot.rest;
  return ChainKinematics(std::move(tree), robot.arm.base_link, kHandFrameLink, rest);
}

/// Default capability-map settings for a robot: the library defaults (Zacharias et al.'s 5 cm
/// voxels, 200 directions, 12 roll bins) with the hand's approach and palm x axes.
[[nodiscard]] inline CapabilityMapSettings robot_capability_map_settings(const TreeHand& hand) {
  CapabilityMapSettings s;
  s.tool_approach_axis = hand.approach_axis();
  s.tool_x_axis = hand.palm_x_axis();
  return s;
}

/// The IK that fills a capability map's bins: no random restarts (the seed is an FK sample of the
/// same voxel), 40 iterations.
[[nodiscard]] inline IkSettings capability_map_fill_ik_settings() {
  IkSettings s;
  s.max_iterations = 40;
  s.max_restarts = 0;
  return s;
}

/// What RobotPlanningContext builds or loads.
struct RobotPlanningContextSettings {
  FingerWorkspaceSettings finger_workspace{};
  IkSettings ik{};
  AllowedCollisionSettings allowed_collisions{};
  /// Load or build the arm's capability map (CAP-RRT only). Default true.
  bool load_capability_map = true;
  /// Where the map is cached; empty (the default): cache_file_path("igmp_<robot>_<fingerprint>
  /// .capmap"), the fingerprint a hash of the arm's kinematics.
  std::string capability_map_path;
  /// The map's settings; unset (the default): robot_capability_map_settings(hand).
  std::optional<CapabilityMapSettings> capability_map;
  CapabilityMapProgressCallback capability_map_progress;
  CapabilityMapNoticeCallback capability_map_notice;
};

/// The read-only parts every planning query on one robot shares; const after construction.
class RobotPlanningContext {
 public:
  using Settings = RobotPlanningContextSettings;

  /// Throws InvalidArgumentError when the description does not hold together (ChainKinematics,
  /// TreeHand, RobotChecker rules) or the settings are invalid.
  explicit RobotPlanningContext(RobotDescription robot, const Settings& settings = {})
      : robot_(std::move(robot)),
        arm_(arm_kinematics(robot_)),
        ik_(arm_, settings.ik),
        hand_(robot_.tree, robot_.arm.tool_link, robot_.hand),
        workspaces_(hand_, settings.finger_workspace),
        allowed_(compute_allowed_collisions(robot_, settings.allowed_collisions)) {
    if (!settings.load_capability_map) return;
    const CapabilityMapSettings map_settings =
        settings.capability_map ? *settings.capability_map : robot_capability_map_settings(hand_);
    std::filesystem::path path = settings.capability_map_path;
    if (path.empty()) {
      char hex[17];
      std::snprintf(hex, sizeof hex, "%016llx",
                    static_cast<unsigned long long>(kinematics_fingerprint(arm_)));
      path = cache_file_path("igmp_" + robot_.name + "_" + hex + ".capmap");
    }
    const NumericIk<ChainKinematics> fill_ik(arm_, capability_map_fill_ik_settings());
    const auto t0 = std::chrono::steady_clock::now();
    CapabilityMapCacheResult cache = load_or_build_capability_map(arm_, fill_ik, path, map_settings,
                                                                  settings.capability_map_progress,
                                                                  settings.capability_map_notice);
    capability_map_seconds_ =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    capability_map_ = std::make_unique<CapabilityMap>(std::move(cache.map));
    capability_map_built_ = !cache.loaded;
    capability_map_message_ = std::move(cache.message);
  }

  [[nodiscard]] const RobotDescription& robot() const noexcept { return robot_; }
  [[nodiscard]] const ChainKinematics& arm() const noexcept { return arm_; }
  [[nodiscard]] const NumericIk<ChainKinematics>& ik() const noexcept { return ik_; }
  [[nodiscard]] const TreeHand& hand() const noexcept { return hand_; }
  [[nodiscard]] const FingerWorkspaces<TreeHand>& finger_workspaces() const noexcept {
    return workspaces_;
  }
  [[nodiscard]] const AllowedCollisionMatrix& allowed_collisions() const noexcept {
    return allowed_;
  }
  /// The capability map, or nullptr when the context was made without it.
  [[nodiscard]] const CapabilityMap* capability_map() const noexcept {
    return capability_map_.get();
  }
  [[nodiscard]] bool capability_map_built() const noexcept { return capability_map_built_; }
  [[nodiscard]] double capability_map_seconds() const noexcept { return capability_map_seconds_; }
  [[nodiscard]] const std::string& capability_map_message() const noexcept {
    return capability_map_message_;
  }

 private:
  RobotDescription robot_;
  ChainKinematics arm_;
  NumericIk<ChainKinematics> ik_;
  TreeHand hand_;
  FingerWorkspaces<TreeHand> workspaces_;
  AllowedCollisionMatrix allowed_;
  std::unique_ptr<CapabilityMap> capability_map_;
  std::string capability_map_message_;
  bool capability_map_built_ = false;
  double capability_map_seconds_ = 0.0;
};

/// The object's pointshell in the object frame: cylinder, sphere and superellipsoid surfaces
/// directly; a box from its tessellation (a fixed sampling seed, so the same box gives the same
/// points); a mesh on its own vertices or resampled (make_mesh_object_pointshell,
/// settings.mesh_shell). Torques are about object.reference_point and scaled by
/// object.torque_length where they are set.
[[nodiscard]] inline Pointshell make_scene_object_pointshell(const SceneObject& object,
                                                             const PointshellSettings& settings) {
  Pointshell shell = std::visit(
      [&](const auto& s) -> Pointshell {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, Cylinder>) {
          return make_cylinder_pointshell(s.radius, 2.0 * s.half_length, settings);
        } else if constexpr (std::is_same_v<S, Sphere>) {
          return make_sphere_pointshell(s.radius, settings);
        } else if constexpr (std::is_same_v<S, SuperellipsoidObject>) {
          return make_superellipsoid_pointshell(Superellipsoid(s.half_extents, s.e1, s.e2),
                                                settings);
        } else if constexpr (std::is_same_v<S, MeshObject>) {
          return make_mesh_object_pointshell(s.mesh, settings);
        } else {
          Rng rng(1);
          return make_mesh_pointshell(tessellate(ShapeGeometry(s)), rng, settings);
        }
      },
      object.surface);
  if (!object.reference_point && !object.torque_length) return shell;
  return shell.with_reference(
      object.reference_point ? *object.reference_point : shell.reference_point(),
      object.torque_length);
}

/// Settings of one planning problem; every default is the thesis' value or the library default
/// of the component.
struct RobotProblemSettings {
  PlannerKind planner_kind = PlannerKind::kCapRrt;
  /// The checker (motion resolution 0.01 rad, the object grown by 5 mm and the obstacles by
  /// 2 mm for the open hand, so that paths stay valid between two checked states).
  RobotCheckerSettings collision{.object_padding = 0.005, .hand_obstacle_padding = 0.002};
  PointshellSettings pointshell{};
  GraspEvaluatorSettings grasp{};
  PcaSamplerSettings pca{};
  /// Shape exponents of PCA-RRT's superellipsoid region (section 4.1.1). Unset (the default):
  /// kSodaCanShape for a cylinder or sphere, kShampooBottleShape (a rounded box) otherwise.
  std::optional<SuperellipsoidShape> pca_region_shape;
  /// Grid spacing of CAP-RRT's hollow box [m]. > 0; default 0.01.
  double capability_filter_resolution = 0.01;
  CapabilitySamplerSettings capability_sampler{};
  /// The planner (seed, 80/20 split, range ...). The orientation rule follows the hand
  /// (HandDescription::uniform_roll) and the planner kind (cone rule for CAP-RRT, main axis for
  /// PCA-RRT) unless keep_orientation_rule.
  GraspMotionPlannerSettings planner{};
  bool keep_orientation_rule = false;
};

/// One planning query for a robot of `context` in `scene`. Owns the pointshell, the checker, the
/// evaluator and the sampler (one problem per thread; the context may be shared).
class RobotPlanningProblem {
 public:
  using Result = GraspPlanResult<Eigen::VectorXd, Eigen::VectorXd>;

  /// Throws InvalidArgumentError for bad settings or scene, a start that names unknown joints or
  /// misses one, and CAP-RRT without a capability map.
  RobotPlanningProblem(const RobotPlanningContext& context, RobotScene scene,
                       RobotProblemSettings settings = {})
      : context_(context),
        world_T_arm_(arm_base_in_world(context, scene)),
        scene_(in_arm_frame(std::move(scene), world_T_arm_)),
        settings_(std::move(settings)),
        pointshell_(make_scene_object_pointshell(scene_.object, settings_.pointshell)),
        checker_(context.robot(), context.allowed_collisions(), scene_, settings_.collision),
        evaluator_(context.hand(), context.finger_workspaces(), pointshell_, settings_.grasp),
        start_(start_configuration(scene_, context.arm().joint_names())) {
    if (!settings_.keep_orientation_rule)
      settings_.planner.orientation =
          context.robot().hand.uniform_roll                ? HandOrientationRule::kUniformRoll
          : settings_.planner_kind == PlannerKind::kCapRrt ? HandOrientationRule::kConeRule
                                                           : HandOrientationRule::kMainAxis;
    const Eigen::Vector3d half = scene_.object.half_extents();
    const Eigen::Isometry3d& world_T_object = scene_.object.world_T_object;
    if (settings_.planner_kind == PlannerKind::kCapRrt) {
      if (context.capability_map() == nullptr)
        throw InvalidArgumentError("context", "has no capability map (CAP-RRT needs one)");
      const HollowBoxSettings region = hollow_box_for_hand(
          context.hand(), Eigen::AlignedBox3d(-half, half), settings_.capability_filter_resolution);
      cap_sampler_.emplace(*context.capability_map(), Eigen::Isometry3d::Identity(), world_T_object,
                           region, settings_.capability_sampler);
    } else {
      const bool round = std::holds_alternative<Cylinder>(scene_.object.surface) ||
                         std::holds_alternative<Sphere>(scene_.object.surface);
      auto region = SuperellipsoidRegion::around_object(half,
                                                        settings_.pca_region_shape
                                                            ? *settings_.pca_region_shape
                                                        : round ? kSodaCanShape
                                                                : kShampooBottleShape,
                                                        hand_standoff(context.hand()));
      std::vector<Eigen::Isometry3d> links;
      context.arm().link_poses(start_, links);
      const Eigen::Vector3d p_shoulder =
          links[std::min<std::size_t>(1, links.size() - 1)].translation();
      region.set_omega_facing(world_T_object.inverse() * p_shoulder);
      pca_sampler_.emplace(region, settings_.pca);
    }
  }

  /// The scene in the arm's base frame (see world_T_arm()); a mesh object re-centred on its
  /// bounding box.
  [[nodiscard]] const RobotScene& scene() const noexcept { return scene_; }
  [[nodiscard]] const Pointshell& pointshell() const noexcept { return pointshell_; }
  [[nodiscard]] const RobotProblemSettings& settings() const noexcept { return settings_; }
  [[nodiscard]] RobotChecker& checker() noexcept { return checker_; }
  [[nodiscard]] GraspEvaluator<TreeHand>& evaluator() noexcept { return evaluator_; }
  /// The scene's start configuration (arm joint order).
  [[nodiscard]] const Eigen::VectorXd& start() const noexcept { return start_; }

  /// Plans from the scene's start with the fingers open until `stop`. Hand poses of the result
  /// are in the arm's base frame (world_T_arm() maps them to the world).
  [[nodiscard]] Result solve(const StopCondition& stop) {
    std::vector<Eigen::VectorXd> fingers;
    for (std::size_t f = 0; f < context_.hand().finger_count(); ++f)
      fingers.push_back(context_.hand().open_joints(f));
    return solve(start_, fingers, stop);
  }
  [[nodiscard]] Result solve(const Eigen::VectorXd& start,
                             const std::vector<Eigen::VectorXd>& fingers,
                             const StopCondition& stop) {
    const Eigen::Isometry3d& arm_T_object = scene_.object.world_T_object;
    if (cap_sampler_) {
      GraspMotionPlanner planner(context_.arm(), context_.ik(), context_.hand(), checker_,
                                 *cap_sampler_, evaluator_, arm_T_object, settings_.planner);
      return planner.solve(start, fingers, stop);
    }
    GraspMotionPlanner planner(context_.arm(), context_.ik(), context_.hand(), checker_,
                               *pca_sampler_, evaluator_, arm_T_object, settings_.planner);
    return planner.solve(start, fingers, stop);
  }

  /// world_T_arm: the pose of the arm's base link in the scene's world. The problem works in the
  /// arm's base frame (the frame of ChainKinematics, the capability map and the plan's hand
  /// poses); scene() holds the scene expressed in it.
  [[nodiscard]] const Eigen::Isometry3d& world_T_arm() const noexcept { return world_T_arm_; }

 private:
  static Eigen::Isometry3d arm_base_in_world(const RobotPlanningContext& context,
                                             const RobotScene& scene) {
    validate_scene(scene);
    const ChainKinematics& arm = context.arm();
    const Eigen::VectorXd rest =
        arm.tree_configuration(Eigen::VectorXd(0.5 * (arm.lower_limits() + arm.upper_limits())));
    return scene.world_T_base * arm.tree().link_pose(rest, arm.tree_link(0));
  }

  /// The scene in the arm's base frame: obstacles, object and the robot's root re-expressed. A
  /// mesh object's frame moves to the centre of its bounding box (axes kept; mesh and reference
  /// point follow), since the samplers and the hand-pose rule work about the object's centre.
  static RobotScene in_arm_frame(RobotScene scene, const Eigen::Isometry3d& world_T_arm) {
    if (auto* mesh = std::get_if<MeshObject>(&scene.object.surface)) {
      const Eigen::Vector3d centre = scene.object.bounding_box().center();
      for (Eigen::Vector3d& v : mesh->mesh.vertices) v -= centre;
      if (scene.object.reference_point) *scene.object.reference_point -= centre;
      scene.object.world_T_object = scene.object.world_T_object * Eigen::Translation3d(centre);
    }
    const Eigen::Isometry3d arm_T_world = world_T_arm.inverse(Eigen::Isometry);
    for (Shape& obstacle : scene.obstacles)
      obstacle.frame_T_shape = arm_T_world * obstacle.frame_T_shape;
    scene.object.world_T_object = arm_T_world * scene.object.world_T_object;
    scene.world_T_base = arm_T_world * scene.world_T_base;
    return scene;
  }

  const RobotPlanningContext& context_;
  Eigen::Isometry3d world_T_arm_;
  RobotScene scene_;
  RobotProblemSettings settings_;
  Pointshell pointshell_;
  RobotChecker checker_;
  GraspEvaluator<TreeHand> evaluator_;
  Eigen::VectorXd start_;
  std::optional<PcaSampler> pca_sampler_;
  std::optional<CapabilitySampler> cap_sampler_;
};

}  // namespace igmp
