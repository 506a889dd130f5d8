# moshape::core: concepts and shared machinery (objective matrices, problems, RNG, Pareto
# sorting, indicators, kNN entropy, point-set I/O).
moshape_add_library(core SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/src
  INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include)
configure_file(include/moshape/core/version.hpp.in
  ${CMAKE_CURRENT_BINARY_DIR}/include/moshape/core/version.hpp @ONLY)
target_include_directories(moshape_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>)
target_link_libraries(moshape_core PUBLIC Eigen3::Eigen PRIVATE nanoflann::nanoflann)
# No fused multiply-add contraction: GCC fused the AVX-512 entropy kernel's d2 += diff * diff
# (target attributes enable FMA) but not the SSE2/AVX2 ones, so results depended on the CPU.
target_compile_options(moshape_core PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)
install(DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# No errno from the math functions of entropy.cpp (nothing reads it; values are unchanged), so
# its per-point square roots vectorise.
set_source_files_properties(src/entropy.cpp PROPERTIES
  COMPILE_OPTIONS $<$<CXX_COMPILER_ID:GNU,Clang>:-fno-math-errno>)
