# A user's project: finds an installed moshape with find_package, links its targets, and builds
# a shaping-rule plug-in that the installed `moshape` loads at run time.
cmake_minimum_required(VERSION 3.22)
project(moshape_downstream LANGUAGES CXX)
# [tutorial:find-package]
find_package(moshape 0.2 REQUIRED)
add_executable(downstream main.cpp)
target_link_libraries(downstream PRIVATE moshape::core)
# [tutorial:find-package]
# [tutorial:run-target]
add_executable(downstream_run run_api.cpp)
target_link_libraries(downstream_run PRIVATE moshape::runs)
# [tutorial:run-target]
# The plug-in links the installed shared moshape::shaping, the very library the host has loaded.
if(NOT moshape_SHARED_LIBS)
  message(FATAL_ERROR "a shaping plug-in needs moshape built with MOSHAPE_SHARED_LIBS=ON")
endif()
# [tutorial:plugin]
add_library(my_rules MODULE my_rules.cpp)
target_link_libraries(my_rules PRIVATE moshape::shaping)
# [tutorial:plugin]
# The shaping-rule tutorial's plug-in, built against the installed package as its reader would.
add_library(coverage_bonus MODULE ../examples/plugins/coverage_bonus.cpp)
target_link_libraries(coverage_bonus PRIVATE moshape::shaping)
