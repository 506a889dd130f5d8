# Documentation examples: every docs/examples/*.cpp is compiled and run by ctest.
file(GLOB MOSHAPE_DOC_EXAMPLES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/examples/*.cpp)
foreach(source ${MOSHAPE_DOC_EXAMPLES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(example_${name} ${source})
  target_link_libraries(example_${name} PRIVATE moshape::studies)
  moshape_set_warnings(example_${name})
  add_test(NAME example_${name} COMMAND example_${name})
  set_tests_properties(example_${name} PROPERTIES LABELS docs)
endforeach()

# The downstream project: find_package(moshape) from a temporary install of this build.
add_test(NAME downstream_find_package
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
          -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/downstream
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/downstream-work
          -P ${CMAKE_CURRENT_SOURCE_DIR}/downstream/run-downstream.cmake)
set_tests_properties(downstream_find_package PROPERTIES LABELS docs)
