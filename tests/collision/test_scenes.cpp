// Tests of models/spacejustin/scenes.hpp: the 8 cells of Fig. 6.1, names, parsing, object sizes
// and placement.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "igmp/models/spacejustin/scenes.hpp"

namespace {

using igmp::spacejustin::ObjectKind;
using igmp::spacejustin::SceneCell;
using igmp::spacejustin::SceneKind;

TEST(Scenes, EightDistinctCellsRoundTripThroughTheirNames) {
  std::set<std::string> names;
  for (const SceneCell& cell : SceneCell::all()) {
    names.insert(cell.name());
    const auto parsed = SceneCell::parse(cell.name());
    ASSERT_TRUE(parsed.has_value()) << cell.name();
    EXPECT_EQ(*parsed, cell);
  }
  EXPECT_EQ(names.size(), 8u);
  EXPECT_EQ(SceneCell::default_cell().name(), "tabletop-free-can");
  EXPECT_EQ(SceneCell::parse("tabletop-obstacles-can"),
            (SceneCell{SceneKind::kTabletop, true, ObjectKind::kSodaCan}));
  EXPECT_EQ(SceneCell::parse("cupboard-no-obstacles-shampoo-bottle"),
            (SceneCell{SceneKind::kCupboard, false, ObjectKind::kShampooBottle}));
  EXPECT_FALSE(SceneCell::parse("kitchen-free-can").has_value());
  EXPECT_FALSE(SceneCell::parse("").has_value());
  EXPECT_FALSE(SceneCell::parse("tabletop-free-can-extra").has_value());
}

TEST(Scenes, ObjectDimensionsAreTheChapter6Objects) {
  const auto can = igmp::spacejustin::object_dimensions(ObjectKind::kSodaCan);
  EXPECT_DOUBLE_EQ(can.radius, 0.033);
  EXPECT_DOUBLE_EQ(can.size.z(), 0.122);
  const auto bottle = igmp::spacejustin::object_dimensions(ObjectKind::kShampooBottle);
  EXPECT_TRUE(bottle.size.isApprox(Eigen::Vector3d(0.048, 0.066, 0.183)));
  const auto can_shape = igmp::spacejustin::object_shape(ObjectKind::kSodaCan);
  EXPECT_NEAR(igmp::shape_volume(can_shape.geometry), std::acos(-1.0) * 0.033 * 0.033 * 0.122,
              1e-12);
}

// The object stands on its support surface: its bottom face touches a top face of some obstacle
// (table or cupboard floor) and no obstacle contains its centre.
TEST(Scenes, ObjectsStandOnTheirSupportAndObstacleCellsAddObstacles) {
  for (const SceneCell& cell : SceneCell::all()) {
    const auto scene = igmp::spacejustin::make_scene(cell);
    EXPECT_EQ(scene.cell, cell);
    EXPECT_EQ(scene.object, cell.object);
    const Eigen::Vector3d c = scene.world_T_object.translation();
    const double bottom = c.z() - 0.5 * scene.object_dimensions.size.z();
    bool supported = false;
    for (const auto& s : scene.obstacles) {
      EXPECT_NO_THROW(igmp::validate_shape(s, s.name));
      if (const auto* box = std::get_if<igmp::Box>(&s.geometry)) {
        const Eigen::Vector3d local = s.frame_T_shape.inverse() * c;
        const bool below = std::abs(local.x()) < box->half_extents.x() &&
                           std::abs(local.y()) < box->half_extents.y();
        if (below &&
            std::abs(s.frame_T_shape.translation().z() + box->half_extents.z() - bottom) < 1e-12)
          supported = true;
        EXPECT_FALSE((local.cwiseAbs().array() < box->half_extents.array()).all()) << s.name;
      }
    }
    EXPECT_TRUE(supported) << cell.name();
    // The target sits in front-right of the robot (x forward, right arm at y < 0).
    EXPECT_GT(c.x(), 0.3);
    EXPECT_LT(c.y(), 0.0);
    SceneCell free_cell = cell;
    free_cell.obstacles = false;
    const auto free_scene = igmp::spacejustin::make_scene(free_cell);
    if (cell.obstacles) {
      EXPECT_GT(scene.obstacles.size(), free_scene.obstacles.size());
    }
    if (cell.scene == SceneKind::kCupboard) {
      SceneCell table_cell = free_cell;
      table_cell.scene = SceneKind::kTabletop;
      EXPECT_GT(free_scene.obstacles.size(),
                igmp::spacejustin::make_scene(table_cell).obstacles.size());
    }
  }
}

}  // namespace
