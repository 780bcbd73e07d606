// Robots and scenes from files: the hand file and scene file loaders, their named errors, and the
// hand over a kinematic tree (TreeHand) against forward kinematics of the whole tree.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include "igmp/core/random.hpp"
#include "igmp/io/robot_file_writer.hpp"
#include "igmp/io/robot_files.hpp"
#include "igmp/io/stl.hpp"
#include "igmp/io/yaml/hand_yaml.hpp"
#include "igmp/io/yaml/scene_yaml.hpp"
#include "igmp/kinematics/chain_kinematics.hpp"
#include "igmp/planning/robot_planning.hpp"
#include "igmp/robot/tree_hand.hpp"
#include "robot/robot_test_support.hpp"

namespace {

using igmp::test::iiwa;

/// Tree configuration with the fingers at `fingers` (TreeHand order), everything else mid-range.
Eigen::VectorXd tree_configuration(const igmp::RobotDescription& robot, const igmp::TreeHand& hand,
                                   const std::vector<Eigen::VectorXd>& fingers) {
  const igmp::KinematicTree& tree = robot.tree;
  Eigen::VectorXd q = 0.5 * (tree.lower_limits() + tree.upper_limits());
  for (std::size_t f = 0; f < hand.finger_count(); ++f)
    for (std::size_t k = 0; k < hand.finger_dof(f); ++k)
      for (std::size_t j = 0; j < tree.joint_count(); ++j)
        if (tree.joint(j).name == hand.finger_joint_names(f)[k])
          q(static_cast<Eigen::Index>(*tree.variable_of(j))) =
              fingers[f](static_cast<Eigen::Index>(k));
  return q;
}

TEST(RobotFiles, TheIiwaLoadsWithItsGroups) {
  const igmp::RobotDescription& robot = iiwa();
  EXPECT_EQ(robot.name, "iiwa14_barrett");
  EXPECT_EQ(robot.tree.dof(), 15u);
  const igmp::ChainKinematics arm(robot.tree, robot.arm.base_link, robot.arm.tool_link);
  EXPECT_EQ(arm.dof(), 7u);
  const igmp::TreeHand hand(robot.tree, robot.arm.tool_link, robot.hand);
  ASSERT_EQ(hand.finger_count(), 3u);
  EXPECT_EQ(hand.finger_dof(0), 3u);
  EXPECT_EQ(hand.finger_dof(1), 3u);
  EXPECT_EQ(hand.finger_dof(2), 2u);
  for (const std::string& name : igmp::test::iiwa_scene_names()) {
    const igmp::RobotScene scene = igmp::test::iiwa_scene(name);
    EXPECT_EQ(scene.name, name);
    EXPECT_EQ(igmp::start_configuration(scene, arm.joint_names()).size(), 7);
    EXPECT_GE(scene.obstacles.size(), 3u);
  }
}

// The oracle: the whole tree's forward kinematics, the hand frame from the tool link.
TEST(TreeHand, FingertipsAndForceDirectionsAreTheTreeKinematics) {
  const igmp::RobotDescription& robot = iiwa();
  const igmp::TreeHand hand(robot.tree, robot.arm.tool_link, robot.hand);
  const std::size_t tool = *robot.tree.find_link(robot.arm.tool_link);
  igmp::Rng rng(7);
  std::vector<Eigen::Isometry3d> poses;
  for (int sample = 0; sample < 2000; ++sample) {
    std::vector<Eigen::VectorXd> fingers;
    for (std::size_t f = 0; f < hand.finger_count(); ++f)
      fingers.push_back(
          igmp::uniform_in_box(rng, hand.finger_lower_limits(f), hand.finger_upper_limits(f)));
    robot.tree.link_poses(tree_configuration(robot, hand, fingers), poses);
    const Eigen::Isometry3d root_T_hand = poses[tool] * robot.hand.tool_T_hand;
    for (std::size_t f = 0; f < hand.finger_count(); ++f) {
      const igmp::FingerDescription& d = robot.hand.fingers[f];
      const Eigen::Isometry3d hand_T_tip =
          root_T_hand.inverse() * poses[*robot.tree.find_link(d.tip_link)];
      const Eigen::Vector3d tip = hand.finger_base(f) * hand.fingertip(f, fingers[f]);
      EXPECT_LT((tip - hand_T_tip * d.contact_point).norm(), 1e-12);
      const Eigen::Vector3d force =
          hand.finger_base(f).linear() * hand.force_direction(f, fingers[f]);
      EXPECT_LT((force - hand_T_tip.linear() * d.force_direction.normalized()).norm(), 1e-12);
    }
  }
}

/// A two-link finger whose distal joint follows the proximal one (URDF mimic), on a one-joint arm.
std::string coupled_hand_urdf(const std::string& mimic) {
  return R"(<robot name="coupled">
  <link name="base"/><link name="palm"/><link name="proximal"/><link name="distal"/>
  <link name="tip"/>
  <joint name="arm" type="revolute"><parent link="base"/><child link="palm"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="flex" type="revolute"><parent link="palm"/><child link="proximal"/>
    <origin xyz="0 0 0.05"/><axis xyz="0 1 0"/><limit lower="0" upper="1.5" effort="1" velocity="1"/></joint>
  <joint name="curl" type="revolute"><parent link="proximal"/><child link="distal"/>
    <origin xyz="0 0 0.04"/><axis xyz="0 1 0"/><limit lower="0" upper="1.5" effort="1" velocity="1"/>
    )" + mimic +
         R"(</joint>
  <joint name="tip_fixed" type="fixed"><parent link="distal"/><child link="tip"/>
    <origin xyz="0 0 0.03"/></joint>
</robot>)";
}

igmp::HandFile coupled_hand_file(std::vector<std::string> joints) {
  return igmp::parse_hand_file(
      "arm: {base_link: base, tool_link: palm}\n"
      "hand:\n  fingers:\n    - {name: f, tip_link: tip, joints: [" +
      [&] {
        std::string list;
        for (const std::string& j : joints) list += (list.empty() ? "" : ", ") + j;
        return list;
      }() +
      "], contact_point: [0, 0, 0], force_direction: [1, 0, 0], fingertip_radius: 0.01, "
      "link_radius: 0.01, open: [" +
      std::string(joints.size() == 1 ? "0.2" : "0.2, 0.1") + "]}\n");
}

TEST(TreeHand, ACoupledJointFollowsItsMaster) {
  const igmp::RobotDescription robot = igmp::make_robot_description(
      igmp::parse_urdf(coupled_hand_urdf(R"(<mimic joint="flex" multiplier="0.5" offset="0.1"/>)")),
      coupled_hand_file({"flex"}), "coupled.yaml");
  const igmp::TreeHand hand(robot.tree, "palm", robot.hand);
  ASSERT_EQ(hand.finger_dof(0), 1u);
  for (const double flex : {0.0, 0.4, 1.2}) {
    const Eigen::VectorXd j = Eigen::VectorXd::Constant(1, flex);
    const double curl = 0.5 * flex + 0.1;
    // Closed form in the palm frame (the finger base): two links in the x-z plane.
    const Eigen::Vector3d expected(0.04 * std::sin(flex) + 0.03 * std::sin(flex + curl), 0.0,
                                   0.05 + 0.04 * std::cos(flex) + 0.03 * std::cos(flex + curl));
    EXPECT_LT((hand.finger_base(0) * hand.fingertip(0, j) - expected).norm(), 1e-12) << flex;
  }
}

TEST(RobotFiles, BadHandFilesNameTheKeyAndTheName) {
  const auto urdf = [] { return igmp::parse_urdf(coupled_hand_urdf("")); };
  auto message = [&](const std::string& text) {
    try {
      (void)igmp::make_robot_description(urdf(), igmp::parse_hand_file(text, "h.yaml"), "h.yaml");
    } catch (const igmp::DescriptionError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string finger =
      "contact_point: [0, 0, 0], force_direction: [1, 0, 0], fingertip_radius: 0.01, "
      "link_radius: 0.01";
  auto hand = [&](const std::string& arm, const std::string& f) {
    return "arm: {" + arm + "}\nhand:\n  fingers:\n    - {" + f + "}\n";
  };
  const std::string arm = "base_link: base, tool_link: palm";
  EXPECT_NE(message(hand("base_link: base, tool_link: wrist",
                         "name: f, tip_link: tip, joints: [flex, curl], open: [0, 0], " + finger))
                .find("link 'wrist' is not in the URDF"),
            std::string::npos);
  EXPECT_NE(
      message(hand(arm, "name: f, tip_link: nail, joints: [flex, curl], open: [0, 0], " + finger))
          .find("'nail' is not in the URDF"),
      std::string::npos);
  EXPECT_NE(
      message(hand(arm, "name: f, tip_link: tip, joints: [flex, knuckle], open: [0, 0], " + finger))
          .find("joint 'knuckle' is not in the URDF"),
      std::string::npos);
  EXPECT_NE(
      message(hand(arm, "name: f, tip_link: tip, joints: [curl, flex], open: [0, 0], " + finger))
          .find("actuated joint number 1 is 'flex'"),
      std::string::npos);
  EXPECT_NE(message(hand(arm, "name: f, tip_link: tip, joints: [flex], open: [0], " + finger))
                .find("'curl'"),
            std::string::npos);
  EXPECT_NE(
      message(hand(arm, "name: f, tip_link: tip, joints: [flex, curl], open: [0, 3], " + finger))
          .find("outside the finger's joint limits"),
      std::string::npos);
  EXPECT_NE(
      message(hand(arm, "name: f, tip_link: base, joints: [flex, curl], open: [0, 0], " + finger))
          .find("is not below the tool link"),
      std::string::npos);
  EXPECT_NE(
      message(
          hand(arm, "name: f, tip_link: tip, joints: [flex, curl], open: [0, 0], colour: red, " +
                        finger))
          .find("colour: is not a known key"),
      std::string::npos);
  EXPECT_NE(message(hand(arm, "name: f, tip_link: tip, joints: [flex, curl], open: [0], " + finger))
                .find("list of 2 numbers"),
            std::string::npos);
  EXPECT_NE(
      message(hand(arm, "name: f, tip_link: tip, joints: [flex, curl], open: [0, .nan], " + finger))
          .find("not a finite number"),
      std::string::npos);
  EXPECT_NE(message("arm: [base\nhand: {}").find("not valid YAML"), std::string::npos);
  EXPECT_NE(message("").find("not a map"), std::string::npos);
  EXPECT_NE(message("arm: {" + arm + "}\n").find("no key 'hand'"), std::string::npos);
  // A missing file.
  EXPECT_THROW((void)igmp::load_hand_file("/nonexistent/hand.yaml"), igmp::DescriptionError);
  EXPECT_THROW((void)igmp::load_robot(igmp::test::iiwa_dir() / "iiwa14_barrett.urdf",
                                      "/nonexistent/hand.yaml"),
               igmp::DescriptionError);
}

TEST(RobotFiles, BadSceneFilesNameTheKey) {
  auto message = [](const std::string& text) {
    try {
      (void)igmp::parse_scene_file(text, "s.yaml");
    } catch (const igmp::DescriptionError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string object =
      "object: {cylinder: {radius: 0.03, length: 0.1}, pose: {xyz: [0.6, 0, 0.05]}}\n";
  const std::string start = "start: {j1: 0.0}\n";
  EXPECT_EQ(message(start + object), "no error");
  EXPECT_NE(message(start).find("no key 'object'"), std::string::npos);
  EXPECT_NE(message(object).find("no key 'start'"), std::string::npos);
  EXPECT_NE(message(start + "object: {pose: {}}\n").find("has no geometry"), std::string::npos);
  EXPECT_NE(message(start + "object: {box: {size: [1, 1, 1]}, sphere: {radius: 1}}\n")
                .find("two geometries"),
            std::string::npos);
  EXPECT_NE(message(start + "object: {box: {size: [1, 0, 1]}}\n").find("every side must be > 0"),
            std::string::npos);
  EXPECT_NE(message(start + "object: {superellipsoid: {size: [1, 1, 1], exponents: [0.2, 3]}}\n")
                .find("(0, 2]"),
            std::string::npos);
  EXPECT_NE(message(start + object + "obstacles:\n  - {name: rock, mesh: {file: nowhere.stl}}\n")
                .find("cannot be loaded"),
            std::string::npos);
  EXPECT_NE(message(start + object +
                    "obstacles:\n  - {name: t, box: {size: [1, 1, 1]}, pose: {xyz: [0, 0]}}\n")
                .find("list of 3 numbers"),
            std::string::npos);
  EXPECT_NE(message(start + object + "obstacles:\n  - {name: t, cone: {radius: 1}}\n")
                .find("cone: is not a known key"),
            std::string::npos);
  EXPECT_NE(message(start + object + "fingers: closed\n").find("must be 'open'"),
            std::string::npos);
  EXPECT_NE(message("start: {j1: 1e300}\n" + object).find("not a finite number"),
            std::string::npos);
  const std::string objects = std::string(IGMP_EXAMPLES_DIR) + "/objects";
  EXPECT_NE(message(start + "object: {mesh: {file: " + objects + "/mug.obj}}\n")
                .find("object.mesh.file: cannot be loaded"),
            std::string::npos);  // OBJ needs a loader (igmp::mesh); the default reads STL
  EXPECT_NE(message(start + "object: {mesh: {file: " + objects + "/bottle.stl, scale: -1}}\n")
                .find("must be > 0"),
            std::string::npos);
  EXPECT_NE(message(start + object.substr(0, object.size() - 2) + ", torque_length: 0}\n")
                .find("torque_length: must be > 0"),
            std::string::npos);
  EXPECT_NE(message(start + object.substr(0, object.size() - 2) + ", reference_point: [0, 0]}\n")
                .find("list of 3 numbers"),
            std::string::npos);
  // A start that names a joint the arm lacks, or leaves one out.
  const igmp::RobotScene scene = igmp::parse_scene_file(start + object);
  EXPECT_THROW((void)igmp::start_configuration(scene, {"j1", "j2"}), igmp::InvalidArgumentError);
  EXPECT_THROW((void)igmp::start_configuration(scene, {"j2"}), igmp::InvalidArgumentError);
  EXPECT_EQ(igmp::start_configuration(scene, {"j1"}).size(), 1);
}

// A mesh object from a scene file (the default STL loader): the mesh as the file holds it,
// checked (closed, nothing reversed), with its reference point and torque length; the scene
// writer names the file again, and the written scene reads back to the same object.
TEST(RobotFiles, SceneFilesTakeMeshObjects) {
  const std::string text =
      "start: {j1: 0.0}\n"
      "object:\n"
      "  name: bottle\n"
      "  mesh: {file: bottle.stl, scale: 0.5}\n"
      "  pose: {xyz: [0.6, 0, 0.05]}\n"
      "  reference_point: [0, 0, -0.02]\n"
      "  torque_length: 0.08\n";
  const std::filesystem::path objects = std::filesystem::path(IGMP_EXAMPLES_DIR) / "objects";
  const igmp::RobotScene scene = igmp::parse_scene_file(text, "s.yaml", objects);
  const auto* mesh = std::get_if<igmp::MeshObject>(&scene.object.surface);
  ASSERT_NE(mesh, nullptr);
  const igmp::TriangleMesh stl = igmp::load_stl(objects / "bottle.stl", 0.5);
  EXPECT_EQ(mesh->mesh.vertices, stl.vertices);
  EXPECT_EQ(mesh->mesh.triangles, stl.triangles);
  EXPECT_TRUE(mesh->report.watertight());
  EXPECT_EQ(mesh->report.flipped, 0u);
  EXPECT_EQ(mesh->file, "bottle.stl");
  EXPECT_EQ(mesh->scale, 0.5);
  EXPECT_EQ(*scene.object.reference_point, Eigen::Vector3d(0, 0, -0.02));
  EXPECT_EQ(*scene.object.torque_length, 0.08);
  // Half the size of the 0.064 x 0.064 x 0.2 m bottle.
  EXPECT_LT((scene.object.bounding_box().sizes() - Eigen::Vector3d(0.032, 0.032, 0.1)).norm(),
            1e-6);
  const igmp::RobotScene again =
      igmp::parse_scene_file(igmp::write_scene_file(scene), "again.yaml", objects);
  const auto* read_back = std::get_if<igmp::MeshObject>(&again.object.surface);
  ASSERT_NE(read_back, nullptr);
  EXPECT_EQ(read_back->mesh.vertices, mesh->mesh.vertices);
  EXPECT_EQ(*again.object.reference_point, *scene.object.reference_point);
  EXPECT_EQ(*again.object.torque_length, *scene.object.torque_length);
  // The problem's pointshell takes its torques about the reference point, scaled by the length.
  const igmp::Pointshell shell = igmp::make_scene_object_pointshell(scene.object, {});
  EXPECT_EQ(shell.reference_point(), *scene.object.reference_point);
  EXPECT_EQ(shell.torque_length(), 0.08);
}

}  // namespace
