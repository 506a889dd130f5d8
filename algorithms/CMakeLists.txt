# moshape::algorithms: NSGA-II, SPEA2, their variation operators, the batched, parallel
# population evaluation (oneTBB) and NLopt-driven local refinement (both private dependencies).
find_package(TBB REQUIRED)
find_package(NLopt REQUIRED)

file(GLOB MOSHAPE_ALGORITHMS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(moshape_algorithms ${MOSHAPE_ALGORITHMS_SOURCES})
add_library(moshape::algorithms ALIAS moshape_algorithms)
set_target_properties(moshape_algorithms PROPERTIES EXPORT_NAME algorithms
  OUTPUT_NAME moshape_algorithms)
target_include_directories(moshape_algorithms PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# moshape::shaping provides the Shaper interface the algorithms call (shaper.hpp).
target_link_libraries(moshape_algorithms PUBLIC moshape::core moshape::shaping PRIVATE TBB::tbb NLopt::nlopt)
target_compile_features(moshape_algorithms PUBLIC cxx_std_20)
moshape_set_warnings(moshape_algorithms)

install(TARGETS moshape_algorithms EXPORT moshapeTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
