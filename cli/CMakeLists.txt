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

add_executable(moshape main.cpp)
target_link_libraries(moshape PRIVATE moshape_cli_lib)
moshape_set_warnings(moshape)
install(TARGETS moshape RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
