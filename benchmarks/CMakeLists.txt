find_package(benchmark REQUIRED)
find_package(Qhull REQUIRED)  # baseline for the hull benchmark only

file(GLOB igmp_micro_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/micro/*.cpp)
add_executable(igmp_micro_benchmarks ${igmp_micro_sources})
target_link_libraries(igmp_micro_benchmarks PRIVATE igmp::fcl igmp_warnings benchmark::benchmark
                                                    benchmark::benchmark_main Qhull::qhull_r)

# Baselines (Grasp-RRT, sequential OMPL pipeline) and the chapter-6 scenario benchmark.
add_subdirectory(baselines)

# The scenario benchmark for any robot (URDF + hand file + scene files).
if(IGMP_WITH_URDF AND IGMP_WITH_YAML)
  add_executable(robot_tables ${CMAKE_CURRENT_SOURCE_DIR}/robot_tables.cpp)
  target_link_libraries(robot_tables PRIVATE igmp::fcl igmp::urdf igmp::yaml igmp_warnings)
  # Precision and recall of a robot's capability map against IK and the collision check.
  add_executable(capability_map_recall ${CMAKE_CURRENT_SOURCE_DIR}/capability_map_recall.cpp)
  target_link_libraries(capability_map_recall PRIVATE igmp::fcl igmp::urdf igmp::yaml
                                                      igmp_warnings)
  if(TARGET igmp::mesh)  # object meshes in OBJ, PLY and more besides STL
    foreach(tool robot_tables capability_map_recall)
      target_link_libraries(${tool} PRIVATE igmp::mesh)
      target_compile_definitions(${tool} PRIVATE IGMP_BENCHMARKS_WITH_MESH)
    endforeach()
  endif()
endif()
