# moshape::problems: synthetic test problems (ZDT, DTLZ) with analytic fronts and reference
# points, and the name-based factory the CLI and study specs use.
file(GLOB MOSHAPE_PROBLEMS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(moshape_problems ${MOSHAPE_PROBLEMS_SOURCES})
add_library(moshape::problems ALIAS moshape_problems)
set_target_properties(moshape_problems PROPERTIES EXPORT_NAME problems OUTPUT_NAME moshape_problems)
target_include_directories(moshape_problems PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(moshape_problems PUBLIC moshape::core)
target_compile_features(moshape_problems PUBLIC cxx_std_20)
moshape_set_warnings(moshape_problems)

install(TARGETS moshape_problems EXPORT moshapeTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
add_subdirectory(rover)
