# Core unit tests of the contact law (plugin/core), GoogleTest through ctest.
find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per test file, so that each file's tests build and run on their own.
set(ADPACK_CORE_TEST_FILES
  test_material.cpp
  test_jkr.cpp
  test_collision.cpp
  test_limits.cpp
  test_invariants.cpp
  test_effects.cpp
  test_timescales.cpp
  test_reduced_stiffness.cpp
  test_settings.cpp
  test_host_rules.cpp
  test_walls.cpp
  test_rolling_damping.cpp
  test_mobilisation.cpp
  test_events.cpp
  test_scene_numerics.cpp
)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_property.cpp)
  list(APPEND ADPACK_CORE_TEST_FILES test_property.cpp)
endif()

foreach(test_file IN LISTS ADPACK_CORE_TEST_FILES)
  get_filename_component(test_name ${test_file} NAME_WE)
  set(target adpack_core_${test_name})
  add_executable(${target} ${test_file})
  target_link_libraries(${target} PRIVATE adpack_core GTest::gtest_main)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
  gtest_discover_tests(${target} TEST_PREFIX "core." DISCOVERY_TIMEOUT 60)
endforeach()

# Golden forces (tests/core/golden.hpp): the generator writes tests/golden/golden_forces.txt when the law is
# meant to change; test_golden checks the core against the committed file.
set(ADPACK_GOLDEN_FILE ${PROJECT_SOURCE_DIR}/tests/golden/golden_forces.txt)
add_executable(adpack_golden_generate golden_generate.cpp)
target_link_libraries(adpack_golden_generate PRIVATE adpack_core)
target_compile_options(adpack_golden_generate PRIVATE -Wall -Wextra -Werror)
add_executable(adpack_core_test_golden test_golden.cpp)
target_link_libraries(adpack_core_test_golden PRIVATE adpack_core GTest::gtest_main)
target_compile_definitions(adpack_core_test_golden PRIVATE ADPACK_GOLDEN_FILE="${ADPACK_GOLDEN_FILE}")
target_compile_options(adpack_core_test_golden PRIVATE -Wall -Wextra -Werror)
gtest_discover_tests(adpack_core_test_golden TEST_PREFIX "core." DISCOVERY_TIMEOUT 60)
