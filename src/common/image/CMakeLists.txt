# Float images, sRGB, PNG and EXR files, error metrics, the film and the streamed-PNG assembler.
add_library(fastrt_image STATIC film.cpp image_io.cpp image_metrics.cpp png_pieces.cpp row_assembler.cpp
                                   srgb8_table.cpp)
target_link_libraries(fastrt_image PUBLIC fastrt_tile
                                   PRIVATE fastrt_warnings fastrt_opt PNG::PNG ZLIB::ZLIB
                                           OpenEXR::OpenEXR)
