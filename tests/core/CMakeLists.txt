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
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  gtest_discover_tests(${target} TEST_PREFIX "core." DISCOVERY_TIMEOUT 60)
endforeach()
