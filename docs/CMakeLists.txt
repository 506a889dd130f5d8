# Documentation examples: every docs/examples/*.cpp is compiled and run by ctest.
file(GLOB MOSHAPE_DOC_EXAMPLES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/examples/*.cpp)
foreach(source ${MOSHAPE_DOC_EXAMPLES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(example_${name} ${source})
  target_link_libraries(example_${name} PRIVATE moshape::reports)
  moshape_set_warnings(example_${name})
  add_test(NAME example_${name} COMMAND example_${name})
  set_tests_properties(example_${name} PROPERTIES LABELS docs)
endforeach()

# The downstream project's run-API program, also built in the tree (a quick check before the
# install test below).
add_executable(example_downstream_run_api ${CMAKE_CURRENT_SOURCE_DIR}/downstream/run_api.cpp)
target_link_libraries(example_downstream_run_api PRIVATE moshape::runs)
moshape_set_warnings(example_downstream_run_api)
add_test(NAME example_downstream_run_api COMMAND example_downstream_run_api)
set_tests_properties(example_downstream_run_api PROPERTIES LABELS docs)

# The downstream project: find_package(moshape) from a temporary install of this build.
add_test(NAME downstream_find_package
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
          -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/downstream
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/downstream-work
          "-DPYTHON=$<$<TARGET_EXISTS:moshape_python>:${Python3_EXECUTABLE}>"
          "-DPYTHON_DIR=$<$<TARGET_EXISTS:moshape_python>:${MOSHAPE_PYTHON_INSTALL_DIR}>"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/downstream/run-downstream.cmake)
set_tests_properties(downstream_find_package PROPERTIES LABELS docs)

# Tutorials (docs/tutorials/*.md) and the README: every code block that names a file must equal
# its region of that file, and the files they show are built and run here.
find_program(MOSHAPE_DOCS_PYTHON NAMES python3)
find_program(MOSHAPE_DOCS_SH NAMES sh)
if(MOSHAPE_DOCS_PYTHON)
  file(GLOB MOSHAPE_TUTORIALS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tutorials/*.md)
  add_test(NAME tutorial_snippets
    COMMAND ${MOSHAPE_DOCS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tutorials/check_snippets.py
            ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/README.md ${MOSHAPE_TUTORIALS})
  set_tests_properties(tutorial_snippets PROPERTIES LABELS docs)
  # The checker itself: a drifted block and a block without its source are refused.
  add_test(NAME tutorial_snippets_detects_drift
    COMMAND ${MOSHAPE_DOCS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tutorials/check_snippets.py
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/tutorials/tests/drifted.md)
  set_tests_properties(tutorial_snippets_detects_drift PROPERTIES LABELS docs
    PASS_REGULAR_EXPRESSION
    "drifted.md:3: the block differs from docs/examples/add_a_problem.cpp region=run.*drifted.md:7: a yaml block must name its source")
endif()

# Tutorial "write your own shaping rule": the coverage-bonus plug-in, its conformance check and
# its study (listing, study and report through the moshape command).
if(MOSHAPE_SHARED_LIBS)
  add_library(coverage_bonus MODULE examples/plugins/coverage_bonus.cpp)
  target_link_libraries(coverage_bonus PRIVATE moshape::shaping)
  moshape_set_warnings(coverage_bonus)
  add_executable(check_coverage_bonus examples/plugins/check_coverage_bonus.cpp)
  target_link_libraries(check_coverage_bonus PRIVATE moshape::shaping)
  add_dependencies(check_coverage_bonus coverage_bonus)
  moshape_set_warnings(check_coverage_bonus)
  add_test(NAME tutorial_coverage_conformance
    COMMAND check_coverage_bonus $<TARGET_FILE:coverage_bonus>)
  set_tests_properties(tutorial_coverage_conformance PROPERTIES LABELS docs)
  if(TARGET moshape AND MOSHAPE_DOCS_SH)
    add_test(NAME tutorial_shaping_rule
      COMMAND ${MOSHAPE_DOCS_SH} ${CMAKE_CURRENT_SOURCE_DIR}/examples/shaping_rule_tutorial.sh
              $<TARGET_FILE:moshape> $<TARGET_FILE:coverage_bonus> ${PROJECT_SOURCE_DIR}
              ${CMAKE_CURRENT_BINARY_DIR}/tutorial-shaping-rule)
    set_tests_properties(tutorial_shaping_rule PROPERTIES LABELS docs)
  endif()
endif()

# Tutorial "reproduce the paper": the smoke study, --extend and the Slurm script run locally.
if(TARGET moshape AND MOSHAPE_DOCS_SH)
  add_test(NAME tutorial_reproduce_paper
    COMMAND ${MOSHAPE_DOCS_SH} ${CMAKE_CURRENT_SOURCE_DIR}/examples/reproduce_paper.sh
            $<TARGET_FILE:moshape> ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/tutorial-reproduce-paper)
  set_tests_properties(tutorial_reproduce_paper PROPERTIES LABELS docs)
endif()

# Tutorial "microbenchmark": moshape hv/entropy --time and the benchmark binaries, briefly.
if(TARGET moshape AND TARGET bench_hypervolume AND TARGET bench_entropy AND MOSHAPE_DOCS_SH)
  add_test(NAME tutorial_microbenchmark
    COMMAND ${MOSHAPE_DOCS_SH} ${CMAKE_CURRENT_SOURCE_DIR}/examples/microbenchmark.sh
            $<TARGET_FILE:moshape> $<TARGET_FILE_DIR:bench_hypervolume>
            ${CMAKE_CURRENT_BINARY_DIR}/tutorial-microbenchmark)
  set_tests_properties(tutorial_microbenchmark PROPERTIES LABELS docs ENVIRONMENT MIN_TIME=0.01)
endif()

# The README's library example runs Experiment 1's scenario from the source tree.
if(TARGET example_readme_example)
  target_compile_definitions(example_readme_example PRIVATE
    MOSHAPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# Tutorial "add a problem": the example reads its scenario from the source tree.
if(TARGET example_add_a_problem)
  target_compile_definitions(example_add_a_problem PRIVATE
    MOSHAPE_DOCS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endif()

# API reference: Doxygen over the public headers (docs/Doxyfile.in) into build/.../docs/api.
# Every public entity must carry a doc comment; a warning fails both the `docs-api` target and
# the `docs_api` test, so the test command keeps the headers documented.
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  set(MOSHAPE_API_HEADER_DIRS core shaping problems algorithms studies)
  set(MOSHAPE_API_INPUT "")
  foreach(folder ${MOSHAPE_API_HEADER_DIRS})
    string(APPEND MOSHAPE_API_INPUT " \"${PROJECT_SOURCE_DIR}/${folder}/include\"")
  endforeach()
  set(MOSHAPE_API_STRIP "${MOSHAPE_API_INPUT}")
  set(MOSHAPE_API_OUTPUT "\"${CMAKE_CURRENT_BINARY_DIR}/api\"")
  configure_file(Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)
  add_custom_target(docs-api
    COMMAND ${DOXYGEN_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
    COMMENT "API reference: ${CMAKE_CURRENT_BINARY_DIR}/api/html/index.html"
    VERBATIM)
  add_test(NAME docs_api COMMAND ${DOXYGEN_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile)
  set_tests_properties(docs_api PROPERTIES LABELS docs)
else()
  message(STATUS "doxygen not found: no docs-api target or docs_api test")
endif()

# The Python tutorial's code, run with the package of this build tree.
if(TARGET moshape_python)
  add_test(NAME tutorial_python
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/examples/python_tutorial.py
            ${CMAKE_CURRENT_BINARY_DIR}/python-tutorial-work)
  set_tests_properties(tutorial_python PROPERTIES LABELS "docs;python"
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python"
    FIXTURES_REQUIRED python_tutorial_clean)
  add_test(NAME tutorial_python_clean
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${CMAKE_CURRENT_BINARY_DIR}/python-tutorial-work)
  set_tests_properties(tutorial_python_clean PROPERTIES FIXTURES_SETUP python_tutorial_clean
    LABELS "docs;python")
endif()
