# A user's project: finds an installed moshape with find_package, links its targets, and builds
# a shaping-rule plug-in that the installed `moshape` loads at run time.
cmake_minimum_required(VERSION 3.22)
project(moshape_downstream LANGUAGES CXX)
find_package(moshape 0.1 REQUIRED)
add_executable(downstream main.cpp)
target_link_libraries(downstream PRIVATE moshape::core)
add_library(my_rules MODULE my_rules.cpp)
target_link_libraries(my_rules PRIVATE moshape::shaping)
