# moshape::studies: run configurations, single runs with their output files (and, later,
# study specs, resumable runners and reports).
find_package(yaml-cpp REQUIRED)
moshape_add_library(studies SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/src
  INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(moshape_studies
  PUBLIC moshape::algorithms moshape::problems moshape::rover moshape::shaping PRIVATE yaml-cpp)
