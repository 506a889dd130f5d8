# The `moshape` executable. Commands live in moshape_cli_lib so tests can call them directly
# with their own streams; main() only maps the returned status to the exit code.
file(GLOB MOSHAPE_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_library(moshape_cli_lib STATIC ${MOSHAPE_CLI_SOURCES})
target_include_directories(moshape_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(moshape_cli_lib PUBLIC moshape::studies PRIVATE Boost::program_options)
target_compile_definitions(moshape_cli_lib PRIVATE
  MOSHAPE_SOURCE_RENDER_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/render-rover.py"
  MOSHAPE_INSTALLED_RENDER_SCRIPT="${CMAKE_INSTALL_FULL_DATADIR}/moshape/render-rover.py"
  MOSHAPE_SOURCE_REPORT_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/report-figures.py"
  MOSHAPE_INSTALLED_REPORT_SCRIPT="${CMAKE_INSTALL_FULL_DATADIR}/moshape/report-figures.py")
moshape_set_warnings(moshape_cli_lib)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/render-rover.py
  ${PROJECT_SOURCE_DIR}/scripts/report-figures.py DESTINATION ${CMAKE_INSTALL_DATADIR}/moshape)

add_executable(moshape main.cpp)
target_link_libraries(moshape PRIVATE moshape_cli_lib)
moshape_set_warnings(moshape)
install(TARGETS moshape RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
