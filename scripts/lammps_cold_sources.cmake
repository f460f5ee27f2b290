# Included into LAMMPS's own CMake project by scripts/setup.sh (CMAKE_PROJECT_INCLUDE), before LAMMPS globs
# its sources. LAMMPS's core sources that a run does not spend its steps in (input parsing, setup commands,
# file readers and writers, styles adpack never uses) are compiled at -O1 instead of the Release -O3: they
# are about 60 % of the library's compile time, and compiling them at -O1 takes about half as long, which
# is what keeps a fresh machine's `scripts/main.sh` inside its 6 minutes (docs/install.md). Everything a
# deposition, a collision or a benchmark runs in its time-step loop keeps -O3: the neighbour lists, the
# communication, the atom vectors, the integrators and fixes the decks use, the computes they evaluate, the
# pair base classes, the packages (GRANULAR: `pair granular`, the peer of the benchmarks) and the plugin
# loader. A file's name decides (patterns below), so a LAMMPS version with other files gets the same rule.

get_filename_component(_adpack_lammps_src "${CMAKE_CURRENT_SOURCE_DIR}/../src" ABSOLUTE)
file(GLOB _adpack_core_sources "${_adpack_lammps_src}/[^.]*.cpp")
set(_adpack_hot_path
    "^(atom|atom_map|atom_vec.*|comm.*|domain|neighbor|neigh_.*|nbin.*|npair.*|nstencil.*|ntopo.*|my_page"
    "|my_pool_chunk|irregular|verlet|integrate|modify|fix|fix_nve.*|fix_gravity|fix_deposit|fix_pour"
    "|fix_neigh_history|fix_store.*|fix_ave_atom|fix_wall.*|fix_freeze|fix_balance|balance|rcb|compute"
    "|compute_reduce.*|compute_property.*|compute_pair_local|compute_contact_atom|compute_coord_atom"
    "|compute_ke.*|compute_temp.*|compute_erotate.*|pair|pair_hybrid.*|force|update|output|thermo|dump"
    "|dump_custom|math_.*|random_.*|region.*|group|timer|variable)$")
string(CONCAT _adpack_hot_path ${_adpack_hot_path})
foreach(_adpack_source IN LISTS _adpack_core_sources)
  get_filename_component(_adpack_name "${_adpack_source}" NAME_WE)
  if(NOT _adpack_name MATCHES "${_adpack_hot_path}")
    set_source_files_properties("${_adpack_source}" PROPERTIES COMPILE_OPTIONS "-O1")
  endif()
endforeach()
