find_package(GTest REQUIRED)
include(GoogleTest)

# moshape_add_test(<source> LIBS <targets...>): one test binary per unit, named after the file.
function(moshape_add_test source)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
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
endforeach()
