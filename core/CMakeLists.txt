# moshape::core: concepts and shared machinery (objective matrices, problems, RNG, Pareto
# sorting, indicators, kNN entropy, point-set I/O).
file(GLOB MOSHAPE_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(moshape_core ${MOSHAPE_CORE_SOURCES})
add_library(moshape::core ALIAS moshape_core)
set_target_properties(moshape_core PROPERTIES EXPORT_NAME core OUTPUT_NAME moshape_core)
configure_file(include/moshape/core/version.hpp.in
  ${CMAKE_CURRENT_BINARY_DIR}/include/moshape/core/version.hpp @ONLY)
target_include_directories(moshape_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(moshape_core PUBLIC Eigen3::Eigen PRIVATE nanoflann::nanoflann)
target_compile_features(moshape_core PUBLIC cxx_std_20)
moshape_set_warnings(moshape_core)

install(TARGETS moshape_core EXPORT moshapeTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
install(DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
