# moshape::pagmo: the bridge to pagmo2 (Debian libpagmo-dev). Optional: built when pagmo2 is
# found; nothing else in moshape but this component and the benchmarks links pagmo2.
moshape_add_library(pagmo SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/src
  INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(moshape_pagmo PUBLIC moshape::runs moshape::shaping moshape::core Pagmo::pagmo)
