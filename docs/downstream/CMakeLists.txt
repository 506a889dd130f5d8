# A user's project: finds an installed moshape with find_package and links its targets.
cmake_minimum_required(VERSION 3.22)
project(moshape_downstream LANGUAGES CXX)
find_package(moshape 0.1 REQUIRED)
add_executable(downstream main.cpp)
target_link_libraries(downstream PRIVATE moshape::core)
