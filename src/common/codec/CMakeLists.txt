# Bytes on the wire and on disk: the scene encoding and the checkpoint file.
add_library(fastrt_codec STATIC byte_stream.cpp checkpoint.cpp scene_codec.cpp)
target_link_libraries(fastrt_codec PUBLIC fastrt_scene fastrt_tile PRIVATE fastrt_warnings fastrt_opt)
