# The worker's threaded TileRenderer (TBB): threads pull pixels of a tile dynamically.
add_library(fastrt_worker STATIC tile_png_encoder.cpp tile_renderer.cpp)
target_link_libraries(fastrt_worker PUBLIC fastrt_render fastrt_image TBB::tbb PRIVATE fastrt_warnings fastrt_opt)
