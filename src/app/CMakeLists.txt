# What both programs share around the renderer: options, the thread policy, the render job,
# the --stats report, the stderr lines, stop signals, fastrt's local run.
add_library(fastrt_app STATIC cli_options.cpp console_report.cpp local_render.cpp option_values.cpp
                              option_suggestion.cpp output_paths.cpp frame_list.cpp
                              frame_range.cpp movie_loop.cpp movie_plan.cpp output_pattern.cpp
                              job_timeline.cpp render_job.cpp run_report.cpp stop_signals.cpp
                              thread_policy.cpp worker_timeline.cpp)
target_link_libraries(fastrt_app PUBLIC fastrt_master fastrt_worker fastrt_protocol CLI11::CLI11
                                        nlohmann_json::nlohmann_json PRIVATE fastrt_warnings)

# fastrt-mpi's rank roles, on top of fastrt_app and src/mpi's start-up and loops (whose headers
# include no mpi.h). A library of its own so that fastrt links no MPI; it exists where
# fastrt_mpi does.
if(TARGET fastrt_mpi)
  add_library(fastrt_app_mpi STATIC distributed_render.cpp)
  target_link_libraries(fastrt_app_mpi PUBLIC fastrt_app fastrt_mpi PRIVATE fastrt_warnings)
endif()
