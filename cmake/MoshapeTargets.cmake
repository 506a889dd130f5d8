# moshape_set_warnings(target): the project's warning policy for its own code.
function(moshape_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  # GCC 12 reports false -Wrestrict positives inside libstdc++'s std::string operator+ at -O2
  # and above (GCC bug 105329); the warning is noise there, not a finding about our code.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(MOSHAPE_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# moshape_library_properties(<target>): what every moshape library shares. As a shared library
# (MOSHAPE_SHARED_LIBS) it gets a SONAME from the project version (major.minor, since every
# minor version may change the ABI while the major one is 0) and finds its sibling libraries
# next to itself once installed; GCC is told that its exported functions are not interposed,
# so calls inside the library are still inlined and bound directly, as in a static build.
function(moshape_library_properties target)
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "SHARED_LIBRARY")
    set_target_properties(${target} PROPERTIES
      VERSION ${PROJECT_VERSION}
      SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
      INSTALL_RPATH "$ORIGIN")
    target_compile_options(${target} PRIVATE
      $<$<CXX_COMPILER_ID:GNU>:-fno-semantic-interposition>)
  endif()
endfunction()

# moshape_add_library(<name> SOURCE_DIR <dir> INCLUDE_DIR <dir>): the library moshape_<name>
# (shared when MOSHAPE_SHARED_LIBS, else static) from every .cpp in SOURCE_DIR, aliased and
# exported as moshape::<name>, with the project's warnings, C++20, and its public headers
# (INCLUDE_DIR) installed.
function(moshape_add_library name)
  cmake_parse_arguments(ARG "" "SOURCE_DIR;INCLUDE_DIR" "" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${ARG_SOURCE_DIR}/*.cpp)
  set(target moshape_${name})
  add_library(${target} ${sources})
  add_library(moshape::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME ${target})
  moshape_library_properties(${target})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${ARG_INCLUDE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(${target} PUBLIC cxx_std_20)
  moshape_set_warnings(${target})
  install(TARGETS ${target} EXPORT moshapeTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY ${ARG_INCLUDE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
    FILES_MATCHING PATTERN "*.hpp")
endfunction()
