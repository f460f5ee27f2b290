# adpack: the Marshall–Li adhesive contact law (plugin/core), its LAMMPS plugin
# (plugin/lammps -> adpackplugin.so) and the core unit tests (tests/core, ctest).
cmake_minimum_required(VERSION 3.20)
project(adpack VERSION 0.1 LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "adpack: build out of source, e.g. cmake -S . -B build")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(ADPACK_BUILD_TESTS "Build the contact-law core unit tests" ON)
option(ADPACK_BUILD_LAMMPS_PLUGIN "Build adpackplugin.so against LAMMPS_SOURCE_DIR" ON)
set(LAMMPS_SOURCE_DIR "" CACHE PATH "LAMMPS src/ folder (headers) the plugin is built against")
set(LAMMPS_BINARY_DIR "" CACHE PATH "LAMMPS cmake build folder (holds lmp and liblammps.so)")

# The host-independent contact law: header only.
add_library(adpack_core INTERFACE)
target_include_directories(adpack_core INTERFACE ${PROJECT_SOURCE_DIR}/plugin)
target_compile_features(adpack_core INTERFACE cxx_std_17)

enable_testing()
if(ADPACK_BUILD_TESTS AND EXISTS ${PROJECT_SOURCE_DIR}/tests/core/CMakeLists.txt)
  add_subdirectory(tests/core)
endif()

if(ADPACK_BUILD_LAMMPS_PLUGIN)
  if(NOT EXISTS "${LAMMPS_SOURCE_DIR}/lammps.h")
    message(FATAL_ERROR "adpack: LAMMPS_SOURCE_DIR='${LAMMPS_SOURCE_DIR}' is not a LAMMPS src/ folder "
                        "(run scripts/setup.sh, or pass -DADPACK_BUILD_LAMMPS_PLUGIN=OFF)")
  endif()
  # The oldest LAMMPS the plugin is built and tested with (docs/install.md, "Supported LAMMPS versions"). LAMMPS
  # has no compile-time version number, so read the date of its version.h; older ones lack the APIs the
  # plugin uses (Neighbor::add_request, Modify::get_fix_by_id, 4-argument Pair::transfer_history).
  file(STRINGS "${LAMMPS_SOURCE_DIR}/version.h" lammps_version_line REGEX "define LAMMPS_VERSION ")
  if(lammps_version_line MATCHES "\"([0-9]+) ([A-Z][a-z][a-z]) ([0-9]+)\"")
    set(_months Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)
    list(FIND _months "${CMAKE_MATCH_2}" lammps_month)
    math(EXPR lammps_date "${CMAKE_MATCH_3} * 10000 + (${lammps_month} + 1) * 100 + ${CMAKE_MATCH_1}")
    if(lammps_date LESS 20250204)
      message(WARNING "adpack: LAMMPS ${CMAKE_MATCH_1} ${CMAKE_MATCH_2} ${CMAKE_MATCH_3} is older than the oldest "
                      "supported version, 4 Feb 2025; the plugin will most likely not compile.")
    endif()
  endif()
  add_subdirectory(plugin/lammps)
  # docs/install.md: after a build, build/lmp is the LAMMPS executable the plugin was built for.
  if(EXISTS "${LAMMPS_BINARY_DIR}/lmp")
    file(CREATE_LINK "${LAMMPS_BINARY_DIR}/lmp" "${CMAKE_BINARY_DIR}/lmp" SYMBOLIC)
  endif()
endif()
