# The protocol between master and worker ranks. fastrt_protocol is plain data and logic with no
# MPI (always built, unit-tested); fastrt_mpi is every file that includes mpi.h, built only
# where MPI is found.
add_library(fastrt_protocol STATIC rank_check.cpp)
target_link_libraries(fastrt_protocol PUBLIC fastrt_tile PRIVATE fastrt_warnings fastrt_opt)

find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  add_library(fastrt_mpi STATIC master_loop.cpp mpi_util.cpp worker_loop.cpp)
  target_link_libraries(fastrt_mpi PUBLIC fastrt_protocol fastrt_master fastrt_worker MPI::MPI_CXX
                                   PRIVATE fastrt_warnings fastrt_opt)
else()
  message(STATUS "fastrt: MPI not found (apt-get install libopenmpi-dev openmpi-bin): "
                 "building without fastrt-mpi")
endif()
