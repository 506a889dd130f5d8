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

file(GLOB MOSHAPE_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/test_*.cpp)
foreach(source ${MOSHAPE_CORE_TESTS})
  moshape_add_test(${source} LIBS moshape::core)
endforeach()

file(GLOB MOSHAPE_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_*.cpp)
foreach(source ${MOSHAPE_CLI_TESTS})
  moshape_add_test(${source} LIBS moshape_cli_lib)
  get_filename_component(name ${source} NAME_WE)
  target_compile_definitions(${name} PRIVATE
    MOSHAPE_ROVER_SCENARIOS="${PROJECT_SOURCE_DIR}/problems/rover/scenarios")
endforeach()

file(GLOB MOSHAPE_SHAPING_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shaping/test_*.cpp)
foreach(source ${MOSHAPE_SHAPING_TESTS})
  moshape_add_test(${source} LIBS moshape::shaping)
endforeach()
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

file(GLOB MOSHAPE_PROBLEMS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/problems/test_*.cpp)
foreach(source ${MOSHAPE_PROBLEMS_TESTS})
  moshape_add_test(${source} LIBS moshape::problems)
endforeach()

file(GLOB MOSHAPE_ALGORITHMS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/algorithms/test_*.cpp)
foreach(source ${MOSHAPE_ALGORITHMS_TESTS})
  moshape_add_test(${source} LIBS moshape::algorithms moshape::problems)
endforeach()

file(GLOB MOSHAPE_STUDIES_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/studies/test_*.cpp)
foreach(source ${MOSHAPE_STUDIES_TESTS})
  moshape_add_test(${source} LIBS moshape::studies)
endforeach()

file(GLOB MOSHAPE_ROVER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rover/test_*.cpp)
foreach(source ${MOSHAPE_ROVER_TESTS})
  moshape_add_test(${source} LIBS moshape::rover moshape::algorithms)
  get_filename_component(name ${source} NAME_WE)
  target_compile_definitions(${name} PRIVATE
    MOSHAPE_ROVER_SCENARIOS="${PROJECT_SOURCE_DIR}/problems/rover/scenarios")
endforeach()
