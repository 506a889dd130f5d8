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

# What `moshape hv` needs of the core, once more as a static library for the lean `moshape`
# program (cli/CMakeLists.txt), with the core's options: not installed, not exported.
file(GLOB moshape_core_hv_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/hypervolume*.cpp)
add_library(moshape_core_lean STATIC ${moshape_core_hv_sources} src/point_set.cpp src/errors.cpp
  src/text.cpp src/paths.cpp src/types.cpp)
target_include_directories(moshape_core_lean PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  ${CMAKE_CURRENT_BINARY_DIR}/include)
target_link_libraries(moshape_core_lean PUBLIC Eigen3::Eigen)
target_compile_features(moshape_core_lean PUBLIC cxx_std_20)
target_compile_options(moshape_core_lean PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)
set_target_properties(moshape_core_lean PROPERTIES POSITION_INDEPENDENT_CODE ON)
moshape_set_warnings(moshape_core_lean)
