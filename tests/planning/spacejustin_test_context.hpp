// The SpaceJustin planning context the planning tests share: built once per test process, with the
// capability map from the cache every build tree of this checkout shares (IGMP_TEST_CACHE_DIR).
#pragma once

#include <filesystem>

#include "igmp/models/spacejustin/planning.hpp"

namespace igmp::test {

inline const spacejustin::PlanningContext& shared_planning_context() {
  static const spacejustin::PlanningContext instance = [] {
    spacejustin::PlanningContext::Settings settings;
    std::filesystem::create_directories(IGMP_TEST_CACHE_DIR);
    settings.capability_map_path =
        (std::filesystem::path(IGMP_TEST_CACHE_DIR) / spacejustin::kRightArmCapabilityMapFile)
            .string();
    return spacejustin::PlanningContext(settings);
  }();
  return instance;
}

}  // namespace igmp::test
