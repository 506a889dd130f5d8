cmake_minimum_required(VERSION 3.22)
project(moshape VERSION 0.2.0 LANGUAGES CXX)

option(MOSHAPE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(MOSHAPE_BUILD_BENCHMARKS "Build the Google Benchmark binaries (and their smoke tests)" ON)
option(MOSHAPE_BUILD_DOCS "Build and test the documentation examples and downstream project" ON)
set(MOSHAPE_WITH_MPI AUTO CACHE STRING "MPI support for studies: ON, OFF, or AUTO (on when found)")
option(MOSHAPE_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(MOSHAPE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MOSHAPE_BUILD_FUZZERS
  "Build the libFuzzer targets of tests/fuzz (clang; implies MOSHAPE_SANITIZE)" OFF)
# Shared libraries, so a run-time shaping plug-in links the very moshape (and Eigen code) the
# host runs instead of carrying its own copy.
option(MOSHAPE_SHARED_LIBS "Build the moshape libraries as shared libraries" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(MoshapeTargets)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# Libraries whose add_library() names no type follow BUILD_SHARED_LIBS. Programs find the
# libraries relative to themselves, installed and in the build tree alike: every library (and
# plug-in) of the build tree is put in <build>/<libdir> and every program lies one directory
# below <build> (the fuzz targets, two below, set their own), so the build tree uses the
# install RPATH ($ORIGIN/../<libdir>, libraries $ORIGIN). CMake's own build RPATH would be absolute and padded with an empty entry for editing
# at install time, and an empty entry makes the loader search the current directory.
set(BUILD_SHARED_LIBS ${MOSHAPE_SHARED_LIBS})
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
set(CMAKE_BUILD_WITH_INSTALL_RPATH ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nanoflann REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)

# One sanitizer tree can serve both the unit tests and the fuzz targets: with
# MOSHAPE_BUILD_FUZZERS everything is also compiled with libFuzzer's coverage instrumentation
# (fuzzer-no-link), the fuzz targets link libFuzzer's main (tests/fuzz), and the unit tests
# (MOSHAPE_BUILD_TESTS) link without it, the ASan runtime defining the coverage callbacks.
if(MOSHAPE_SANITIZE OR MOSHAPE_BUILD_FUZZERS)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(MOSHAPE_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MOSHAPE_BUILD_FUZZERS needs clang (libFuzzer): configure with "
      "CC=clang CXX=clang++, as scripts/run-fuzz.sh does")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

add_subdirectory(core)
add_subdirectory(statistics)
add_subdirectory(shaping)
add_subdirectory(problems)
moshape_library_properties(moshape_rover)  # defined in problems/rover without the helper
add_subdirectory(algorithms)
add_subdirectory(runs)
add_subdirectory(studies)
add_subdirectory(reports)
add_subdirectory(cli)
# The pagmo2 bridge (pagmo/): built when pagmo2 is found, unless MOSHAPE_WITH_PAGMO=OFF.
set(MOSHAPE_WITH_PAGMO AUTO CACHE STRING "Build the pagmo2 bridge moshape::pagmo (AUTO, ON, OFF)")
set(moshape_WITH_PAGMO OFF)
if(NOT MOSHAPE_WITH_PAGMO STREQUAL "OFF")
  if(MOSHAPE_WITH_PAGMO STREQUAL "ON")
    find_package(pagmo REQUIRED)
  else()
    find_package(pagmo QUIET)
  endif()
  if(pagmo_FOUND)
    add_subdirectory(pagmo)
    set(moshape_WITH_PAGMO ON)
  else()
    message(STATUS "pagmo2 not found: the pagmo2 bridge (moshape::pagmo) is not built")
  endif()
endif()

if(MOSHAPE_BUILD_TESTS OR MOSHAPE_BUILD_BENCHMARKS OR MOSHAPE_BUILD_DOCS)
  enable_testing()
endif()

# The Python package (python/): built when Python 3 and pybind11 are found, unless
# MOSHAPE_WITH_PYTHON=OFF; never in a sanitizer tree, whose libraries Python cannot load
# without preloading the sanitizer runtime. The system interpreter is preferred over one that
# merely comes first on PATH (a pyenv shim, say), since numpy and pytest are its packages.
set(MOSHAPE_WITH_PYTHON AUTO CACHE STRING "Build the Python package (AUTO, ON, OFF)")
set(moshape_WITH_PYTHON OFF)
if(NOT MOSHAPE_WITH_PYTHON STREQUAL "OFF" AND NOT MOSHAPE_SANITIZE AND NOT MOSHAPE_BUILD_FUZZERS)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  if(MOSHAPE_WITH_PYTHON STREQUAL "ON")
    find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
    find_package(pybind11 CONFIG REQUIRED)
  else()
    find_package(Python3 QUIET COMPONENTS Interpreter Development.Module)
    find_package(pybind11 CONFIG QUIET)
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    set(MOSHAPE_PYTHON_INSTALL_DIR
      "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
      CACHE STRING "Where `cmake --install` puts the Python package, relative to the prefix")
    add_subdirectory(python)
    set(moshape_WITH_PYTHON ON)
  else()
    message(STATUS "Python 3 development files or pybind11 not found: the Python package is not built")
  endif()
endif()
if(MOSHAPE_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(MOSHAPE_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
if(MOSHAPE_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(MOSHAPE_BUILD_DOCS)
  add_subdirectory(docs)
endif()

# Exported package: find_package(moshape) from an installed prefix.
install(EXPORT moshapeTargets NAMESPACE moshape:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/moshape)
configure_package_config_file(cmake/moshapeConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/moshapeConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/moshape)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/moshapeConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/moshapeConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/moshapeConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/moshape)
