find_package(benchmark REQUIRED)
# pagmo2 is a comparison peer inside benchmarks only, never a dependency of the library.
find_package(pagmo QUIET)
if(NOT pagmo_FOUND)
  message(STATUS "pagmo2 not found: benchmarks run without the pagmo2 comparison cases")
endif()

# Each benchmark binary doubles as a quick smoke test (tiny min-time).
function(moshape_add_benchmark source)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE moshape::reports benchmark::benchmark)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  if(pagmo_FOUND)
    target_link_libraries(${name} PRIVATE Pagmo::pagmo)
    target_compile_definitions(${name} PRIVATE MOSHAPE_HAVE_PAGMO=1)
  endif()
  moshape_set_warnings(${name})
  add_test(NAME ${name}_smoke COMMAND ${name} --benchmark_min_time=0.001)
  set_tests_properties(${name}_smoke PROPERTIES LABELS benchmark)
endfunction()

file(GLOB MOSHAPE_BENCHMARKS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
list(REMOVE_ITEM MOSHAPE_BENCHMARKS ${CMAKE_CURRENT_SOURCE_DIR}/bench_pagmo_bridge.cpp)
foreach(source ${MOSHAPE_BENCHMARKS})
  moshape_add_benchmark(${source})
endforeach()
# The pagmo2 bridge against direct pagmo2 UDPs, when the bridge is built.
if(TARGET moshape_pagmo)
  moshape_add_benchmark(${CMAKE_CURRENT_SOURCE_DIR}/bench_pagmo_bridge.cpp)
  target_link_libraries(bench_pagmo_bridge PRIVATE moshape::pagmo)
  target_compile_definitions(bench_pagmo_bridge PRIVATE
    MOSHAPE_ROVER_SCENARIOS="${PROJECT_SOURCE_DIR}/problems/rover/scenarios")
endif()

# Side-by-side NSGA-II runs against pagmo2 (hypervolume over seeds, whole-process time).
if(pagmo_FOUND)
  add_executable(compare_nsga2_pagmo compare_nsga2_pagmo.cpp)
  target_link_libraries(compare_nsga2_pagmo PRIVATE moshape::algorithms moshape::problems
                        moshape::shaping Pagmo::pagmo Boost::program_options)
  target_compile_definitions(compare_nsga2_pagmo PRIVATE MOSHAPE_BINARY="$<TARGET_FILE:moshape>")
  add_dependencies(compare_nsga2_pagmo moshape)
  moshape_set_warnings(compare_nsga2_pagmo)
  add_test(NAME compare_nsga2_pagmo_smoke COMMAND compare_nsga2_pagmo --seeds 1)
  set_tests_properties(compare_nsga2_pagmo_smoke PROPERTIES LABELS benchmark)
  add_test(NAME compare_nsga2_pagmo_bad_option COMMAND compare_nsga2_pagmo --seeds 0)
  set_tests_properties(compare_nsga2_pagmo_bad_option PROPERTIES LABELS benchmark
    PASS_REGULAR_EXPRESSION "--seeds 0 is invalid. expected an integer in .1, 4294967295.")
endif()

# Population-sized hypervolume, optionally beside moocore's fpli_hv from the user's own build of
# moocore (its c/ directory after `make hv`): never a dependency, never copied here.
set(MOSHAPE_MOOCORE_DIR "" CACHE PATH "a built moocore c/ directory for bench_small_hypervolume")
if(TARGET bench_small_hypervolume)
  target_link_libraries(bench_small_hypervolume PRIVATE moshape_cli_lib)
  if(MOSHAPE_MOOCORE_DIR)
    foreach(object hv hv3dplus hv4d hvc3d hv_contrib)
      if(NOT EXISTS ${MOSHAPE_MOOCORE_DIR}/${object}.o)
        message(FATAL_ERROR "MOSHAPE_MOOCORE_DIR=${MOSHAPE_MOOCORE_DIR} has no ${object}.o; "
                            "expected moocore's c/ directory after `make hv`")
      endif()
      target_link_libraries(bench_small_hypervolume PRIVATE ${MOSHAPE_MOOCORE_DIR}/${object}.o)
    endforeach()
    target_compile_definitions(bench_small_hypervolume PRIVATE MOSHAPE_HAVE_MOOCORE=1)
  endif()
endif()

if(TARGET bench_evaluation)
  target_compile_definitions(bench_evaluation PRIVATE
    MOSHAPE_ROVER_SCENARIOS="${PROJECT_SOURCE_DIR}/problems/rover/scenarios")
endif()

# The rover benchmark runs NSGA-II with shaping on the rover problem.
if(TARGET bench_rover)
  target_link_libraries(bench_rover PRIVATE moshape::rover moshape::algorithms moshape::shaping)
  target_compile_definitions(bench_rover PRIVATE
    MOSHAPE_ROVER_SCENARIOS="${PROJECT_SOURCE_DIR}/problems/rover/scenarios")
endif()

# The paper's whole study (2 experiments x 5 betas x seeds), timed on every core.
find_package(TBB REQUIRED)
add_executable(time_rover_study time_rover_study.cpp)
target_link_libraries(time_rover_study PRIVATE moshape::rover moshape::algorithms
                      moshape::shaping TBB::tbb Boost::program_options)
target_compile_definitions(time_rover_study PRIVATE
  MOSHAPE_ROVER_SCENARIOS="${PROJECT_SOURCE_DIR}/problems/rover/scenarios")
moshape_set_warnings(time_rover_study)
add_test(NAME time_rover_study_smoke COMMAND time_rover_study --seeds 1 --generations 5)
set_tests_properties(time_rover_study_smoke PROPERTIES LABELS benchmark)
# A negative count is refused by name (an unsigned read would take it as a huge number).
add_test(NAME time_rover_study_bad_option COMMAND time_rover_study --seeds -1)
set_tests_properties(time_rover_study_bad_option PROPERTIES LABELS benchmark
  PASS_REGULAR_EXPRESSION "--seeds -1 is invalid. expected a positive integer")

# NSGA-II with NLopt refinement against NSGA-II alone at equal evaluations (docs/results/refinement.md).
add_executable(compare_refinement compare_refinement.cpp)
target_link_libraries(compare_refinement PRIVATE moshape::algorithms moshape::problems
                      moshape::shaping Boost::program_options)
moshape_set_warnings(compare_refinement)
add_test(NAME compare_refinement_smoke COMMAND compare_refinement --seeds 1 --evaluations 3000)
set_tests_properties(compare_refinement_smoke PROPERTIES LABELS benchmark)
add_test(NAME compare_refinement_bad_option COMMAND compare_refinement --evaluations -5)
set_tests_properties(compare_refinement_bad_option PROPERTIES LABELS benchmark
  PASS_REGULAR_EXPRESSION "--evaluations -5 is invalid. expected a positive integer")
