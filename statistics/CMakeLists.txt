# moshape::statistics: rank tests, effect sizes, multiple-comparison corrections and empirical
# attainment functions, for any comparison of samples. Depends on core only (and on Boost.Math
# and Boost.Accumulators, header-only, in its sources), so it can be had without the study
# machinery's YAML, MPI or the rover domain.
moshape_add_library(statistics SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/src
  INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(moshape_statistics PUBLIC moshape::core)
