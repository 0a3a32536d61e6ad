# The master's logic without MPI: the tile scheduler, the frame job (film, checkpoint,
# progress), the progress bar and its time-left estimate.
add_library(fastrt_master STATIC frame_job.cpp progress_bar.cpp tile_scheduler.cpp
                          time_left_estimator.cpp)
target_link_libraries(fastrt_master PUBLIC fastrt_tile fastrt_image fastrt_codec
                                    PRIVATE fastrt_warnings fastrt_opt)
