# moshape::shaping: the Shaper interface, the built-in rules, their registry, run-time plug-ins
# and the conformance check that user rules can run too.
moshape_add_library(shaping SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/src
  INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(moshape_shaping PUBLIC moshape::core PRIVATE ${CMAKE_DL_LIBS})
