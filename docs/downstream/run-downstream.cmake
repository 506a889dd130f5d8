# ctest driver: installs the current build into a temporary prefix, then configures, builds and
# runs the downstream project against it. Arguments: -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=...
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
function(run_step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE output
                  ERROR_VARIABLE output)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "step failed: ${ARGN}\n${output}")
  endif()
endfunction()
run_step(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix")
run_step(${CMAKE_COMMAND} -S "${SOURCE_DIR}" -B "${WORK_DIR}/build"
         -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_BUILD_TYPE=Release)
run_step(${CMAKE_COMMAND} --build "${WORK_DIR}/build")
run_step("${WORK_DIR}/build/downstream")
run_step("${WORK_DIR}/build/downstream_run")
# The installed moshape runs a rule from the plug-in built against the installed package.
run_step("${WORK_DIR}/prefix/bin/moshape" run --plugin "${WORK_DIR}/build/libmy_rules.so"
         --shaping inverted --problem zdt1 --population 8 --generations 3
         --out "${WORK_DIR}/run")
if(NOT EXISTS "${WORK_DIR}/run/front.csv")
  message(FATAL_ERROR "the plug-in run wrote no front.csv")
endif()
file(READ "${WORK_DIR}/run/run.yaml" run_yaml)
if(NOT run_yaml MATCHES "shaping: inverted")
  message(FATAL_ERROR "run.yaml does not record the plug-in rule:\n${run_yaml}")
endif()
# The shaping-rule tutorial as its reader runs it: the installed moshape, from the tutorial's own
# directory, with the plug-in beside the spec (named bare in the spec, ./ on the command line).
run_step(/bin/sh "${SOURCE_DIR}/../examples/shaping_rule_tutorial.sh"
         "${WORK_DIR}/prefix/bin/moshape" "${WORK_DIR}/build/libcoverage_bonus.so"
         "${SOURCE_DIR}/../.." "${WORK_DIR}/tutorial-shaping-rule")
file(READ "${WORK_DIR}/tutorial-shaping-rule/coverage-study/study.yaml" study_yaml)
if(NOT study_yaml MATCHES "plugins: \\[/")
  message(FATAL_ERROR "study.yaml does not record the plug-in by its absolute path:\n${study_yaml}")
endif()
# The installed Python package (when the build has one): imported from the prefix, a run and a
# study's report with figures, the drawing scripts found inside the package.
if(PYTHON AND PYTHON_DIR)
  set(package_dir "${WORK_DIR}/prefix/${PYTHON_DIR}")
  run_step(${CMAKE_COMMAND} -E env "PYTHONPATH=${package_dir}" ${PYTHON}
    "${SOURCE_DIR}/check_python_install.py" "${package_dir}" "${WORK_DIR}/python-study")
endif()
message(STATUS "downstream project built and ran against ${WORK_DIR}/prefix")
