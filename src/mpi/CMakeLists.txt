# The protocol between master and worker ranks. fastrt_protocol is plain data and logic with no
# MPI (always built, unit-tested): the hello checks, the chunk plan of large broadcasts, the
# tile result message. fastrt_mpi is every file that includes mpi.h (its public headers do
# not: callers above see no MPI), built only where MPI is found.
add_library(fastrt_protocol STATIC chunk_plan.cpp rank_check.cpp tile_message.cpp)
target_link_libraries(fastrt_protocol PUBLIC fastrt_tile PRIVATE fastrt_warnings fastrt_opt)

find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  add_library(fastrt_mpi STATIC master_loop.cpp mpi_util.cpp startup.cpp worker_loop.cpp)
  target_link_libraries(fastrt_mpi PUBLIC fastrt_protocol fastrt_master fastrt_worker MPI::MPI_CXX
                                   PRIVATE fastrt_warnings fastrt_opt)
else()
  message(STATUS "fastrt: MPI not found (apt-get install libopenmpi-dev openmpi-bin): "
                 "building without fastrt-mpi")
endif()
