# The scene model and its loaders: JSON, OBJ meshes, Tachyon (tachyon/), AC3D (ac3d/), the
# default scene.
file(READ ${PROJECT_SOURCE_DIR}/scenes/default.json FASTRT_DEFAULT_SCENE_JSON)
configure_file(default_scene.cpp.in ${PROJECT_BINARY_DIR}/generated/default_scene.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${PROJECT_SOURCE_DIR}/scenes/default.json)

set(FASTRT_SCENE_SOURCES
    ac3d/ac3d_cursor.cpp
    ac3d/ac3d_grammar.cpp
    ac3d/ac3d_loader.cpp
    ac3d/ac3d_scene.cpp
    ../image/ppm_tga_read.cpp
    image_files.cpp
    json_objects.cpp
    json_reader.cpp
    json_scene.cpp
    json_textures.cpp
    json_volumes.cpp
    obj_mesh.cpp
    scene_loader.cpp
    tachyon/grammar.cpp
    tachyon/grammar_clip_groups.cpp
    tachyon/grammar_objects.cpp
    tachyon/grammar_settings.cpp
    tachyon/grammar_images.cpp
    tachyon/grammar_mesh_sources.cpp
    tachyon/grammar_textures.cpp
    tachyon/grammar_volumes.cpp
    tachyon/landscape.cpp
    tachyon/polygon_file.cpp
    tachyon/scene_builder.cpp
    tachyon/streamed_text.cpp
    tachyon/tachyon_loader.cpp
    tachyon/tachyon_tokenizer.cpp
    tachyon/token_cursor.cpp
    value_bounds.cpp)
list(TRANSFORM FASTRT_SCENE_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
list(APPEND FASTRT_SCENE_SOURCES ${PROJECT_BINARY_DIR}/generated/default_scene.cpp)
# fuzz/ builds these same sources instrumented.
set_property(GLOBAL PROPERTY FASTRT_SCENE_SOURCES ${FASTRT_SCENE_SOURCES})

add_library(fastrt_scene STATIC ${FASTRT_SCENE_SOURCES})
target_link_libraries(fastrt_scene PUBLIC fastrt_base
                                   PRIVATE fastrt_warnings fastrt_opt nlohmann_json::nlohmann_json
                                           tinyobjloader::tinyobjloader)
