# libFuzzer targets (MOSHAPE_BUILD_FUZZERS=ON, clang only): every parser a user feeds. The whole
# tree is compiled with -fsanitize=fuzzer-no-link,address,undefined (top-level CMakeLists.txt);
# the targets link libFuzzer's main. scripts/run-fuzz.sh builds and runs them on the seed
# corpora in seeds/<target>/.
function(moshape_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  # These programs lie two directories below the build tree, not one: the build tree's RPATH
  # ($ORIGIN-relative, top-level CMakeLists.txt) is made from where they are.
  file(RELATIVE_PATH to_libraries ${CMAKE_CURRENT_BINARY_DIR} ${CMAKE_LIBRARY_OUTPUT_DIRECTORY})
  set_target_properties(${name} PROPERTIES INSTALL_RPATH "$ORIGIN/${to_libraries}")
endfunction()

moshape_add_fuzzer(fuzz_point_sets LIBS moshape::core)
moshape_add_fuzzer(fuzz_rover_scenario LIBS moshape::rover)
moshape_add_fuzzer(fuzz_run_config LIBS moshape::runs)
moshape_add_fuzzer(fuzz_study_spec LIBS moshape::studies)
moshape_add_fuzzer(fuzz_specs LIBS moshape::algorithms moshape::shaping)
add_custom_target(fuzzers DEPENDS fuzz_point_sets fuzz_rover_scenario fuzz_run_config
  fuzz_study_spec fuzz_specs)
