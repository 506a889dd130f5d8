# moshape::problems: synthetic test problems (ZDT, DTLZ) with analytic fronts and reference
# points, and the name-based factory the CLI and study specs use.
moshape_add_library(problems SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/src
  INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(moshape_problems PUBLIC moshape::core)
add_subdirectory(rover)
# The true-front samples behind the synthetic problems' IGD, IGD+ and epsilon (fronts/README.md).
install(DIRECTORY fronts/ DESTINATION ${CMAKE_INSTALL_DATADIR}/moshape/fronts)
