# moshape::reports: the report of a study directory (tables, tests, effect sizes, figures drawn
# by the shipped Python scripts) and the child-process helper that runs those scripts.
moshape_add_library(reports SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/src
  INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(moshape_reports PUBLIC moshape::studies moshape::statistics)
