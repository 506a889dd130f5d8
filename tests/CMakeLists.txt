find_package(GTest REQUIRED)
include(GoogleTest)

# Each build tree's tests write their scratch files under its own TMPDIR, so the suites of two
# trees (say Release and the sanitizer tree) can run at the same time without sharing paths.
# (Not the MPI test: OpenMPI keeps its sockets under TMPDIR, whose path length is limited.)
set(MOSHAPE_TEST_TMPDIR ${CMAKE_BINARY_DIR}/test-tmp)
file(MAKE_DIRECTORY ${MOSHAPE_TEST_TMPDIR})

# moshape_add_test(<source> LIBS <targets...>): one test binary per unit, named after the file.
function(moshape_add_test source)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gmock GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  moshape_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS unit ENVIRONMENT "TMPDIR=${MOSHAPE_TEST_TMPDIR}")
endfunction()

# moshape_add_tests(<folder> LIBS <targets...>): a test binary for every <folder>/test_*.cpp.
# Every test may read the shipped rover scenarios.
function(moshape_add_tests folder)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/test_*.cpp)
  foreach(source ${sources})
    moshape_add_test(${source} LIBS ${ARG_LIBS})
    get_filename_component(name ${source} NAME_WE)
    target_compile_definitions(${name} PRIVATE
      MOSHAPE_ROVER_SCENARIOS="${PROJECT_SOURCE_DIR}/problems/rover/scenarios")
  endforeach()
endfunction()

moshape_add_tests(core LIBS moshape::core)
moshape_add_tests(statistics LIBS moshape::statistics)
moshape_add_tests(shaping LIBS moshape::shaping)
moshape_add_tests(problems LIBS moshape::problems)
moshape_add_tests(rover LIBS moshape::rover moshape::algorithms)
moshape_add_tests(algorithms LIBS moshape::algorithms moshape::problems)
moshape_add_tests(runs LIBS moshape::studies)
moshape_add_tests(studies LIBS moshape::reports)
moshape_add_tests(reports LIBS moshape::reports)
moshape_add_tests(cli LIBS moshape_cli_lib)
# test_cli_programs launches the two programs themselves.
target_compile_definitions(test_cli_programs PRIVATE MOSHAPE_PROGRAM="$<TARGET_FILE:moshape>")
add_dependencies(test_cli_programs moshape)
if(TARGET moshape_pagmo)
  moshape_add_tests(pagmo LIBS moshape::pagmo moshape::rover moshape::algorithms)
endif()

# Plug-ins the plugin test loads: one compatible; one recording a foreign moshape ABI version;
# one built with another Eigen alignment (EIGEN_MAX_ALIGN_BYTES=0 is Eigen's EIGEN_DONT_ALIGN);
# one with the struct layout of moshape 0.1.0; two whose second rule cannot be added.
function(moshape_add_test_plugin name source)
  add_library(${name} MODULE shaping/plugins/${source})
  target_link_libraries(${name} PRIVATE moshape::shaping)
  target_compile_definitions(${name} PRIVATE ${ARGN})
  moshape_set_warnings(${name})
endfunction()
moshape_add_test_plugin(test_plugin_rules example_rules.cpp)
moshape_add_test_plugin(test_plugin_foreign_abi example_rules.cpp MOSHAPE_PLUGIN_BUILT_ABI=999999)
moshape_add_test_plugin(test_plugin_unaligned example_rules.cpp EIGEN_MAX_ALIGN_BYTES=0)
moshape_add_test_plugin(test_plugin_old_layout old_layout.cpp)
moshape_add_test_plugin(test_plugin_invalid_second failing_rules.cpp)
moshape_add_test_plugin(test_plugin_clashing_second failing_rules.cpp MOSHAPE_TEST_CLASHING_RULE)
moshape_add_test_plugin(test_plugin_faulty faulty_rules.cpp)
if(TARGET test_study_faults)
  add_dependencies(test_study_faults test_plugin_faulty)
  target_compile_definitions(test_study_faults PRIVATE
    MOSHAPE_TEST_PLUGIN_FAULTY="$<TARGET_FILE:test_plugin_faulty>")
endif()
# A plug-in adding an algorithm and a problem (MOSHAPE_PLUGIN), which the registry tests run
# through studies and reports next to the built-ins.
add_library(test_plugin_components MODULE studies/plugins/components.cpp)
target_link_libraries(test_plugin_components PRIVATE moshape::runs)
moshape_set_warnings(test_plugin_components)
if(TARGET test_stepping)
  target_compile_definitions(test_stepping PRIVATE
    MOSHAPE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/runs/data"
    MOSHAPE_STUDY_SPECS="${PROJECT_SOURCE_DIR}/studies/specs")
endif()
if(TARGET test_cli_registries)
  add_dependencies(test_cli_registries test_plugin_components)
  target_compile_definitions(test_cli_registries PRIVATE
    MOSHAPE_TEST_PLUGIN_COMPONENTS="$<TARGET_FILE:test_plugin_components>")
endif()
if(TARGET test_registries)
  add_dependencies(test_registries test_plugin_components test_plugin_rules)
  target_compile_definitions(test_registries PRIVATE
    MOSHAPE_TEST_PLUGIN_COMPONENTS="$<TARGET_FILE:test_plugin_components>"
    MOSHAPE_TEST_PLUGIN_RULES="$<TARGET_FILE:test_plugin_rules>"
    MOSHAPE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/studies/data"
    MOSHAPE_STUDY_SPECS="${PROJECT_SOURCE_DIR}/studies/specs")
endif()
if(TARGET test_plugin)
  set(plugins rules foreign_abi unaligned old_layout invalid_second clashing_second)
  foreach(plugin ${plugins})
    add_dependencies(test_plugin test_plugin_${plugin})
    string(TOUPPER ${plugin} upper)
    target_compile_definitions(test_plugin PRIVATE
      MOSHAPE_TEST_PLUGIN_${upper}="$<TARGET_FILE:test_plugin_${plugin}>")
  endforeach()
endif()

# The MPI study test starts `mpirun -np 2 moshape study ...`; labelled mpi, not unit, so the
# sanitizer pass (which runs the unit label) does not put OpenMPI under LeakSanitizer.
if(MOSHAPE_STUDIES_WITH_MPI AND TARGET moshape)
  find_program(MOSHAPE_MPIEXEC NAMES mpiexec mpirun REQUIRED)
  add_executable(test_study_mpi mpi/test_study_mpi.cpp)
  target_link_libraries(test_study_mpi PRIVATE moshape::core GTest::gtest GTest::gtest_main)
  target_include_directories(test_study_mpi PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_study_mpi PRIVATE MOSHAPE_CLI="$<TARGET_FILE:moshape>"
    MOSHAPE_MPIEXEC="${MOSHAPE_MPIEXEC}"
    MOSHAPE_ROVER_SCENARIOS="${PROJECT_SOURCE_DIR}/problems/rover/scenarios")
  add_dependencies(test_study_mpi moshape)
  moshape_set_warnings(test_study_mpi)
  gtest_discover_tests(test_study_mpi DISCOVERY_MODE PRE_TEST PROPERTIES LABELS mpi)
endif()

# The build tree's programs and libraries find their libraries relative to themselves, with no
# empty RUNPATH entry (which would load libraries from the current directory).
if(MOSHAPE_SHARED_LIBS AND TARGET moshape)
  add_test(NAME build_tree_runpath
    COMMAND ${CMAKE_COMMAND}
            "-DFILES=$<TARGET_FILE:moshape-commands>;$<TARGET_FILE:moshape_runs>;$<TARGET_FILE:test_metrics>"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check-runpath.cmake)
  set_tests_properties(build_tree_runpath PROPERTIES LABELS unit)
endif()
