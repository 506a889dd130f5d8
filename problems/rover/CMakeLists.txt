# moshape::rover: the multi-rover domain (world, walls, POIs, sensors, MLP policies, scenarios).
find_package(yaml-cpp REQUIRED)
file(GLOB MOSHAPE_ROVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/../src/rover/*.cpp)
add_library(moshape_rover ${MOSHAPE_ROVER_SOURCES})
add_library(moshape::rover ALIAS moshape_rover)
set_target_properties(moshape_rover PROPERTIES EXPORT_NAME rover OUTPUT_NAME moshape_rover)
target_include_directories(moshape_rover PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/../include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(moshape_rover PUBLIC moshape::core moshape::problems PRIVATE yaml-cpp)
target_compile_features(moshape_rover PUBLIC cxx_std_20)
# No fused multiply-add contraction: the episode kernels must compute identically in their AVX2
# and baseline clones (and under -march=native), so runs are reproducible. No errno from sqrt, so
# it vectorises (its results are exactly rounded either way).
target_compile_options(moshape_rover PRIVATE -ffp-contract=off -fno-math-errno)
# The sanitizer tree builds at -O1, where clang leaves the episode kernels' lane loops rolled and
# their lanes in instrumented memory, so every test running a rover study took 2-3 times longer
# than with the kernels at -O2 (Report.StatsCsvHoldsTheTableNumbers alone: 49 and 70 s against
# 25 and 20 s; the whole `ctest -L unit` there 473 s against 235 s).
if(MOSHAPE_SANITIZE OR MOSHAPE_BUILD_FUZZERS)
  set_source_files_properties(../src/rover/rover_problem.cpp PROPERTIES COMPILE_OPTIONS -O2)
endif()
moshape_set_warnings(moshape_rover)

install(TARGETS moshape_rover EXPORT moshapeTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Headers are installed with moshape_problems (same include/ directory); scenarios as data.
install(DIRECTORY scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/moshape/scenarios)
