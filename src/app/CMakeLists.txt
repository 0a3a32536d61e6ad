# What both programs share around the renderer: options, the render job, the run report, stop
# signals, the local (threads-only) render loop.
add_library(fastrt_app STATIC cli_options.cpp local_render.cpp render_job.cpp run_report.cpp
                              stop_signals.cpp)
target_link_libraries(fastrt_app PUBLIC fastrt_master fastrt_worker CLI11::CLI11
                                        nlohmann_json::nlohmann_json PRIVATE fastrt_warnings)
