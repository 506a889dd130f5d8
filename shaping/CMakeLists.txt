# moshape::shaping: the Shaper interface, the built-in rules, their registry, run-time plug-ins
# and the conformance check that user rules can run too.
file(GLOB MOSHAPE_SHAPING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(moshape_shaping ${MOSHAPE_SHAPING_SOURCES})
add_library(moshape::shaping ALIAS moshape_shaping)
set_target_properties(moshape_shaping PROPERTIES EXPORT_NAME shaping OUTPUT_NAME moshape_shaping)
target_include_directories(moshape_shaping PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(moshape_shaping PUBLIC moshape::core PRIVATE ${CMAKE_DL_LIBS})
moshape_set_warnings(moshape_shaping)

install(TARGETS moshape_shaping EXPORT moshapeTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
