find_package(GTest REQUIRED)
include(GoogleTest)

# moshape_add_test(<source> LIBS <targets...>): one test binary per unit, named after the file.
function(moshape_add_test source)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gmock GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  moshape_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST PROPERTIES LABELS unit)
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
moshape_add_tests(shaping LIBS moshape::shaping)
moshape_add_tests(problems LIBS moshape::problems)
moshape_add_tests(rover LIBS moshape::rover moshape::algorithms)
moshape_add_tests(algorithms LIBS moshape::algorithms moshape::problems)
moshape_add_tests(studies LIBS moshape::studies)
moshape_add_tests(cli LIBS moshape_cli_lib)

# Plug-ins the plugin test loads: one compatible, one recording a foreign ABI version.
add_library(test_plugin_rules MODULE shaping/plugins/example_rules.cpp)
target_link_libraries(test_plugin_rules PRIVATE moshape::shaping)
add_library(test_plugin_foreign_abi MODULE shaping/plugins/example_rules.cpp)
target_link_libraries(test_plugin_foreign_abi PRIVATE moshape::shaping)
target_compile_definitions(test_plugin_foreign_abi PRIVATE MOSHAPE_PLUGIN_BUILT_ABI=999999)
if(TARGET test_plugin)
  add_dependencies(test_plugin test_plugin_rules test_plugin_foreign_abi)
  target_compile_definitions(test_plugin PRIVATE
    MOSHAPE_TEST_PLUGIN="$<TARGET_FILE:test_plugin_rules>"
    MOSHAPE_TEST_FOREIGN_PLUGIN="$<TARGET_FILE:test_plugin_foreign_abi>")
endif()
