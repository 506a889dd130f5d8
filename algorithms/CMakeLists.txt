# moshape::algorithms: NSGA-II, SPEA2, their variation operators, the batched, parallel
# population evaluation (oneTBB) and NLopt-driven local refinement (both private dependencies).
find_package(TBB REQUIRED)
find_package(NLopt REQUIRED)
moshape_add_library(algorithms SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/src
  INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include)
# moshape::shaping provides the Shaper interface the algorithms call (shaper.hpp).
target_link_libraries(moshape_algorithms PUBLIC moshape::core moshape::shaping
  PRIVATE TBB::tbb NLopt::nlopt)
