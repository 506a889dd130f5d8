# The `moshape` executable. Commands live in moshape_cli_lib so tests can call them directly
# with their own streams; main() only maps the returned status to the exit code.
file(GLOB MOSHAPE_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_library(moshape_cli_lib STATIC ${MOSHAPE_CLI_SOURCES})
target_include_directories(moshape_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(moshape_cli_lib PUBLIC moshape::reports PRIVATE Boost::program_options)
# The drawing scripts are found relative to the running binary (commands/scripts.hpp): the
# install puts them in <prefix>/share/moshape beside <prefix>/bin, and the build tree gets a copy
# at the same place relative to its programs (<build>/share/moshape beside <build>/cli and
# <build>/tests), so a moved prefix or build tree still finds its own.
file(RELATIVE_PATH moshape_scripts_from_binary ${CMAKE_INSTALL_FULL_BINDIR}
  ${CMAKE_INSTALL_FULL_DATADIR}/moshape)
foreach(script render-rover.py report-figures.py)
  configure_file(${PROJECT_SOURCE_DIR}/scripts/${script}
    ${CMAKE_CURRENT_BINARY_DIR}/${moshape_scripts_from_binary}/${script} COPYONLY)
endforeach()
target_compile_definitions(moshape_cli_lib PRIVATE
  MOSHAPE_SCRIPTS_FROM_BINARY="${moshape_scripts_from_binary}"
  MOSHAPE_SOURCE_SCRIPTS="${PROJECT_SOURCE_DIR}/scripts")
moshape_set_warnings(moshape_cli_lib)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/render-rover.py
  ${PROJECT_SOURCE_DIR}/scripts/report-figures.py DESTINATION ${CMAKE_INSTALL_DATADIR}/moshape)

# Two programs (commands/catalogue.hpp says why). moshape-commands runs every command; it lives in
# <prefix>/libexec, and in the build tree at <build>/libexec, the same place relative to
# `moshape` (so main.cpp finds it) and to share/moshape (so its scripts are found as above).
file(RELATIVE_PATH moshape_commands_from_binary ${CMAKE_INSTALL_FULL_BINDIR}
  ${CMAKE_INSTALL_FULL_LIBEXECDIR})
file(RELATIVE_PATH moshape_scripts_from_libexec ${CMAKE_INSTALL_FULL_LIBEXECDIR}
  ${CMAKE_INSTALL_FULL_DATADIR}/moshape)
if(NOT moshape_scripts_from_libexec STREQUAL moshape_scripts_from_binary)
  message(FATAL_ERROR "CMAKE_INSTALL_LIBEXECDIR (${CMAKE_INSTALL_LIBEXECDIR}) must sit at the "
                      "depth of CMAKE_INSTALL_BINDIR (${CMAKE_INSTALL_BINDIR}), e.g. libexec")
endif()
add_executable(moshape-commands commands_main.cpp)
target_link_libraries(moshape-commands PRIVATE moshape_cli_lib)
get_filename_component(moshape_commands_folder
  ${CMAKE_CURRENT_BINARY_DIR}/${moshape_commands_from_binary} ABSOLUTE)
set_target_properties(moshape-commands PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${moshape_commands_folder})
moshape_set_warnings(moshape-commands)
install(TARGETS moshape-commands RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR})

# `moshape` runs `hv` itself and execs moshape-commands for the rest. It links only what hv needs,
# statically (the core's hypervolume and point-set sources, Boost.Program_options, libstdc++):
# loading the libraries every other command needs (MPI, oneTBB, yaml-cpp, NLopt, the moshape
# libraries) cost 7 ms a launch, against 2 ms for moocore's `hv`. Sanitizer trees link it
# dynamically (their runtimes replace libstdc++'s operator new).
add_executable(moshape main.cpp commands/hv.cpp commands/inputs.cpp commands/options.cpp
  commands/catalogue.cpp)
target_include_directories(moshape PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(moshape PRIVATE
  MOSHAPE_COMMANDS_FROM_BINARY="${moshape_commands_from_binary}")
find_library(MOSHAPE_BOOST_PROGRAM_OPTIONS_ARCHIVE libboost_program_options.a)
if(MOSHAPE_BOOST_PROGRAM_OPTIONS_ARCHIVE AND NOT MOSHAPE_SANITIZE AND NOT MOSHAPE_BUILD_FUZZERS)
  target_include_directories(moshape PRIVATE ${Boost_INCLUDE_DIRS})
  target_link_libraries(moshape PRIVATE moshape_core_lean ${MOSHAPE_BOOST_PROGRAM_OPTIONS_ARCHIVE})
  # Not position-independent: PIE's 4 000 relative relocations dirty pages at every start (each
  # page fault is about 10 us on this VM): 2.8 -> 2.5 ms a `moshape --version`; the unused
  # sections of the archives dropped: 2.5 -> 2.3 ms.
  target_link_options(moshape PRIVATE -static-libstdc++ -static-libgcc -no-pie
    -Wl,--gc-sections)
else()
  target_link_libraries(moshape PRIVATE moshape_core_lean Boost::program_options)
endif()
add_dependencies(moshape moshape-commands)
moshape_set_warnings(moshape)
install(TARGETS moshape RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
