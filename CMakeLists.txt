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
  add_subdirectory(plugin/lammps)
  # design.md: after a build, build/lmp is the LAMMPS executable the plugin was built for.
  if(EXISTS "${LAMMPS_BINARY_DIR}/lmp")
    file(CREATE_LINK "${LAMMPS_BINARY_DIR}/lmp" "${CMAKE_BINARY_DIR}/lmp" SYMBOLIC)
  endif()
endif()
