// Placeholder so the checker header is compiled with the test flags; the real tests follow.
#include "igmp/collision/fcl/spacejustin_checker.hpp"

#include <gtest/gtest.h>

TEST(SpaceJustinChecker, HomeIsValidInEveryScene) {
  const auto robot = igmp::spacejustin::make_robot();
  for (const auto& cell : igmp::spacejustin::SceneCell::all()) {
    igmp::fcl_backend::SpaceJustinChecker checker(robot, igmp::spacejustin::make_scene(cell));
    EXPECT_TRUE(checker.is_valid(robot.right_arm.home())) << cell.name();
  }
}
