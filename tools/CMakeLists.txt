# The scheduling simulator (docs/scheduling.md), image montage and comparison, PNG encoding
# settings and scene loading (docs/results.md).
# In the build folder's top, where the README, scripts and tests look for them.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# The movie mode's model is a library of its own so that tests/movie_schedule_test.cpp can
# check its invariants.
add_library(fastrt_movie_schedule STATIC movie_schedule.cpp)
target_include_directories(fastrt_movie_schedule PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fastrt_movie_schedule PRIVATE fastrt_warnings fastrt_opt)
add_executable(fastrt_schedule_sim schedule_sim.cpp)
target_link_libraries(fastrt_schedule_sim PRIVATE fastrt_master fastrt_movie_schedule CLI11::CLI11 fastrt_warnings fastrt_opt)
add_executable(fastrt_montage image_montage.cpp)
target_link_libraries(fastrt_montage PRIVATE fastrt_image CLI11::CLI11 fastrt_warnings fastrt_opt)
add_executable(fastrt_compare image_compare.cpp)
target_link_libraries(fastrt_compare PRIVATE fastrt_image CLI11::CLI11 fastrt_warnings fastrt_opt)
add_executable(fastrt_png_bench png_encode_bench.cpp)
target_link_libraries(fastrt_png_bench PRIVATE fastrt_image CLI11::CLI11 fastrt_warnings fastrt_opt)
# The acceleration structure's speed alone, per ray kind (scripts/bench/rays.py).
add_executable(fastrt_ray_speed ray_speed.cpp)
target_link_libraries(fastrt_ray_speed PRIVATE fastrt_render fastrt_scene CLI11::CLI11 TBB::tbb fastrt_warnings fastrt_opt)
add_executable(fastrt_load_bench scene_load_bench.cpp)
target_link_libraries(fastrt_load_bench PRIVATE fastrt_render CLI11::CLI11 fastrt_warnings fastrt_opt)
