# The chapter-6 scenario benchmark (thesis_tables) and the baselines' tests. Included from
# benchmarks/CMakeLists.txt with add_subdirectory(baselines). Needs OMPL (libompl-dev 1.5).
find_package(ompl REQUIRED)

# OMPL 1.5 exports only variables; wrap them in an imported target.
if(NOT TARGET igmp_ompl)
  add_library(igmp_ompl INTERFACE)
  target_include_directories(igmp_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(igmp_ompl INTERFACE ${OMPL_LIBRARIES})
endif()

add_executable(thesis_tables ${CMAKE_CURRENT_SOURCE_DIR}/../thesis_tables.cpp)
target_include_directories(thesis_tables PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(thesis_tables PRIVATE igmp::fcl igmp_warnings igmp_ompl)
target_compile_definitions(thesis_tables PRIVATE IGMP_BUILD_TYPE="${CMAKE_BUILD_TYPE}")

if(IGMP_BUILD_TESTS)
  find_package(GTest REQUIRED)
  file(GLOB igmp_baselines_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*.cpp)
  add_executable(igmp_baselines_tests ${igmp_baselines_test_sources})
  target_include_directories(igmp_baselines_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(igmp_baselines_tests PRIVATE igmp::fcl igmp_warnings igmp_ompl GTest::gtest
                                                     GTest::gtest_main)
  add_test(NAME igmp_baselines_tests COMMAND igmp_baselines_tests)
endif()
