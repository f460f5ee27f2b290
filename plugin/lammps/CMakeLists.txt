# adpackplugin.so: pair style jkr/marshall and fix wall/jkr/marshall, loaded with `plugin load`.
# Symbols of LAMMPS itself are resolved from the lmp executable / liblammps.so at load time.
set(MPI_CXX_SKIP_MPICXX TRUE)
find_package(MPI REQUIRED COMPONENTS CXX)

file(GLOB ADPACK_LAMMPS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT ADPACK_LAMMPS_SOURCES)
  message(FATAL_ERROR "adpack: plugin/lammps holds no sources")
endif()
add_library(adpackplugin MODULE ${ADPACK_LAMMPS_SOURCES})
target_include_directories(adpackplugin PRIVATE ${LAMMPS_SOURCE_DIR})
target_link_libraries(adpackplugin PRIVATE adpack_core MPI::MPI_CXX)
target_compile_options(adpackplugin PRIVATE -Wall -Wextra -Werror)
set_target_properties(adpackplugin PROPERTIES PREFIX "" SUFFIX ".so"
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
