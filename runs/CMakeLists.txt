# moshape::runs: everything one run is — the registries a run names its components in and the
# plug-ins that add to them, the run settings table (RunConfig, run.yaml), resolving and
# executing a run, and the files of a run directory.
find_package(yaml-cpp REQUIRED)
moshape_add_library(runs SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/src
  INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(moshape_runs
  PUBLIC moshape::algorithms moshape::problems moshape::rover moshape::shaping
  PRIVATE yaml-cpp)
