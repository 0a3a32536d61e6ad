# The unit of work master and worker exchange: a pixel rectangle, its result, its ray counts.
add_library(fastrt_tile STATIC tile.cpp)
target_link_libraries(fastrt_tile PUBLIC fastrt_base PRIVATE fastrt_warnings fastrt_opt)
