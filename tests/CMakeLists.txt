find_package(GTest REQUIRED)
find_package(Qhull REQUIRED)  # test oracle only; never used by the headers
include(GoogleTest)

# Expensive results the tests build once (the SpaceJustin capability map), shared by every build
# tree of this checkout (the normal and the sanitizer build of scripts/test.sh).
set(IGMP_TEST_CACHE_DIR "${PROJECT_SOURCE_DIR}/build/cache" CACHE PATH "Cache of test data")

# ThreadSanitizer build (scripts/test.sh): only the thread-safety tests, in one small executable
# (a TSan build of every layer would double the suite's time and test nothing thread-related).
if(IGMP_SANITIZE MATCHES "thread")
  add_executable(igmp_tests_threads ${CMAKE_CURRENT_SOURCE_DIR}/planning/test_reliability_threads.cpp)
  target_link_libraries(igmp_tests_threads PRIVATE igmp::fcl igmp_warnings GTest::gtest
                                                   GTest::gtest_main)
  target_include_directories(igmp_tests_threads PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(igmp_tests_threads PRIVATE IGMP_TEST_CACHE_DIR="${IGMP_TEST_CACHE_DIR}")
  gtest_discover_tests(igmp_tests_threads DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 1200)
  return()
endif()

# One test executable per layer: few executables (link time on a 2-core machine), and a broken
# layer does not stop the others from building. Every tests/<layer>/*.cpp joins its layer's binary.
set(igmp_test_layers core kinematics collision grasp sampling planning)
if(IGMP_WITH_URDF)
  list(APPEND igmp_test_layers io)  # the loaders: needs igmp::urdf
endif()
if(IGMP_WITH_URDF AND IGMP_WITH_YAML)
  list(APPEND igmp_test_layers robot)  # robots and scenes from files: igmp::urdf and igmp::yaml
endif()
foreach(layer ${igmp_test_layers})
  file(GLOB layer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.cpp)
  if(NOT IGMP_WITH_MESH)
    list(FILTER layer_sources EXCLUDE REGEX "/test_mesh_file[^/]*\\.cpp$")  # needs igmp::mesh
  endif()
  if(NOT layer_sources)
    continue()
  endif()
  set(target igmp_tests_${layer})
  add_executable(${target} ${layer_sources})
  target_link_libraries(${target} PRIVATE igmp::fcl igmp_warnings GTest::gtest GTest::gtest_main
                                          Qhull::qhull_r)
  if(layer STREQUAL "io")
    target_link_libraries(${target} PRIVATE igmp::urdf)
    if(IGMP_WITH_MESH)
      target_link_libraries(${target} PRIVATE igmp::mesh)
    endif()
  endif()
  if(layer STREQUAL "robot")
    target_link_libraries(${target} PRIVATE igmp::urdf igmp::yaml)
    if(IGMP_WITH_MESH)  # the example scenes with OBJ objects
      target_link_libraries(${target} PRIVATE igmp::mesh)
      target_compile_definitions(${target} PRIVATE IGMP_TESTS_WITH_MESH)
    endif()
  endif()
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE IGMP_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp"
                                               IGMP_TEST_CACHE_DIR="${IGMP_TEST_CACHE_DIR}"
                                               IGMP_FUZZ_REGRESSIONS_DIR="${PROJECT_SOURCE_DIR}/fuzz/regressions"
                                               IGMP_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 1200)
endforeach()
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp)

# An installed igmp must be usable from a separate project through find_package(igmp).
add_test(NAME install_and_consume
         COMMAND ${CMAKE_COMMAND} -DIGMP_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DIGMP_BINARY_DIR=${PROJECT_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer/run.cmake)
set_tests_properties(install_and_consume PROPERTIES TIMEOUT 600)
