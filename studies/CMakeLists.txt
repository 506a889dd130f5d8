# moshape::studies: comparative studies — specs and their grids, the resumable runner, trial
# dispatch over threads and MPI ranks, the summary.
find_package(yaml-cpp REQUIRED)
moshape_add_library(studies SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/src
  INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(moshape_studies
  PUBLIC moshape::runs PRIVATE yaml-cpp)

# MPI for studies spread over ranks (`mpirun -np N moshape study ...`): on by default when found.
# Only MPI's C interface is used (from C++), not the deprecated C++ bindings.
set(MPI_CXX_SKIP_MPICXX ON)
if(MOSHAPE_WITH_MPI STREQUAL "AUTO")
  find_package(MPI QUIET COMPONENTS CXX)
  set(moshape_use_mpi ${MPI_CXX_FOUND})
elseif(MOSHAPE_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  set(moshape_use_mpi ON)
else()
  set(moshape_use_mpi OFF)
endif()
if(moshape_use_mpi)
  target_link_libraries(moshape_studies PRIVATE MPI::MPI_CXX)
  target_compile_definitions(moshape_studies PRIVATE MOSHAPE_WITH_MPI=1)
  message(STATUS "moshape: studies with MPI (${MPI_CXX_LIBRARIES})")
else()
  target_compile_definitions(moshape_studies PRIVATE MOSHAPE_WITH_MPI=0)
endif()
set(MOSHAPE_STUDIES_WITH_MPI ${moshape_use_mpi} PARENT_SCOPE)
