# moshape::studies: run configurations, single runs with their output files (and, later,
# study specs, resumable runners and reports).
find_package(yaml-cpp REQUIRED)
file(GLOB MOSHAPE_STUDIES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(moshape_studies ${MOSHAPE_STUDIES_SOURCES})
add_library(moshape::studies ALIAS moshape_studies)
set_target_properties(moshape_studies PROPERTIES EXPORT_NAME studies OUTPUT_NAME moshape_studies)
target_include_directories(moshape_studies PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(moshape_studies
  PUBLIC moshape::algorithms moshape::problems moshape::rover moshape::shaping PRIVATE yaml-cpp)
moshape_set_warnings(moshape_studies)

install(TARGETS moshape_studies EXPORT moshapeTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
