# The Python package `moshape` (pybind11): <build>/python/moshape is importable from the build
# tree (PYTHONPATH=<build>/python), and `cmake --install` puts it in MOSHAPE_PYTHON_INSTALL_DIR
# under the prefix. The package carries its own copies of the drawing scripts, so report()
# finds them wherever the package lies.
set(moshape_python_package ${CMAKE_BINARY_DIR}/python/moshape)

pybind11_add_module(moshape_python MODULE
  src/module.cpp src/arrays.cpp src/indicators.cpp src/components.cpp src/runs.cpp
  src/studies.cpp)
target_link_libraries(moshape_python PRIVATE moshape::runs moshape::studies moshape::reports)
moshape_set_warnings(moshape_python)
# The library is found relative to the module: <build>/lib from <build>/python/moshape, and
# <prefix>/<libdir> from <prefix>/<python dir>/moshape once installed.
file(RELATIVE_PATH moshape_python_to_lib
  ${CMAKE_INSTALL_PREFIX}/${MOSHAPE_PYTHON_INSTALL_DIR}/moshape
  ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR})
set_target_properties(moshape_python PROPERTIES
  OUTPUT_NAME _moshape
  LIBRARY_OUTPUT_DIRECTORY ${moshape_python_package}
  BUILD_WITH_INSTALL_RPATH OFF
  BUILD_RPATH "$ORIGIN/../../${CMAKE_INSTALL_LIBDIR}"
  INSTALL_RPATH "$ORIGIN/${moshape_python_to_lib}")

configure_file(moshape/__init__.py ${moshape_python_package}/__init__.py COPYONLY)
foreach(script render-rover.py report-figures.py)
  configure_file(${PROJECT_SOURCE_DIR}/scripts/${script}
    ${moshape_python_package}/scripts/${script} COPYONLY)
endforeach()

install(TARGETS moshape_python LIBRARY DESTINATION ${MOSHAPE_PYTHON_INSTALL_DIR}/moshape)
install(FILES moshape/__init__.py DESTINATION ${MOSHAPE_PYTHON_INSTALL_DIR}/moshape)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/render-rover.py
  ${PROJECT_SOURCE_DIR}/scripts/report-figures.py
  DESTINATION ${MOSHAPE_PYTHON_INSTALL_DIR}/moshape/scripts)

# pytest under ctest, one test per file, label `python`, importing the package from the build
# tree and checking it against the moshape program beside it.
if(MOSHAPE_BUILD_TESTS)
  file(GLOB moshape_python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test_file ${moshape_python_tests})
    get_filename_component(test_name ${test_file} NAME_WE)
    add_test(NAME python_${test_name}
      COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(python_${test_name} PROPERTIES LABELS python
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;MOSHAPE_CLI=$<TARGET_FILE:moshape>;MOSHAPE_SOURCE=${PROJECT_SOURCE_DIR}")
  endforeach()
endif()
