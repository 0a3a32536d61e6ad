# The two programs: fastrt (threads only) and fastrt-mpi (where MPI is found).
# In the build folder's top, where the README, scripts and tests look for them.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
add_executable(fastrt fastrt_main.cpp)
target_link_libraries(fastrt PRIVATE fastrt_app fastrt_warnings fastrt_opt)

if(TARGET fastrt_app_mpi)
  add_executable(fastrt-mpi fastrt_mpi_main.cpp)
  target_link_libraries(fastrt-mpi PRIVATE fastrt_app_mpi fastrt_warnings fastrt_opt)
endif()
