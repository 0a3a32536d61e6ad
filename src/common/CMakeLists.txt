# Everything one rank needs to turn a pixel rectangle into colours; no threads, no MPI.
add_subdirectory(base)
add_subdirectory(tile)
add_subdirectory(image)
add_subdirectory(scene)
add_subdirectory(render)
add_subdirectory(codec)

# All of common/, for the tools and tests that use several of its layers.
add_library(fastrt_common INTERFACE)
target_link_libraries(fastrt_common INTERFACE fastrt_base fastrt_tile fastrt_image fastrt_scene
                                              fastrt_render fastrt_codec)
