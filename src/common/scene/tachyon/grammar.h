// Tachyon's scene grammar, read the way Tachyon's parse.c reads it: keywords case-insensitive,
// whitespace-separated tokens, each block's keywords in a fixed order. One function reads one
// block (the keyword itself already read) and hands its values to the SceneBuilder; grammar.cpp
// dispatches to them from its keyword table.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "common/scene/scene.h"
#include "common/scene/scene_loader.h"
#include "common/scene/tachyon/scene_builder.h"
#include "common/scene/tachyon/token_cursor.h"

namespace fastrt::tachyon {

// What INCLUDE may expand in one load, counting a file again each time it is included.
inline constexpr std::size_t kMaxIncludeExpansions = 4096;
inline constexpr std::uint64_t kMaxIncludedBytes = std::uint64_t{256} << 20;

// Inline TEXTURE bodies read so far, by their text, with their Materials: VMD writes a texture
// inline on every atom, alike for all atoms of one colour, so most bodies are a few texts over
// and over. A body of a known text is its Material again without being read: its values and
// its Material would be the first's, and its warnings are each said once, at the first.
struct InlineTextures {
    struct Known {
        std::string text;  // from after TEXTURE to the end of its last token (TEXFUNC 0)
        std::uint32_t material = 0;
        std::uint32_t clip_group = 0;  // the material's clip group
    };
    static constexpr std::size_t kMaxKnown = 8;
    std::vector<Known> known;  // the most recently met first
    std::size_t hits = 0;
    std::size_t misses = 0;
    // Once a file's textures are mostly new, comparing is time lost: stop.
    bool worth_trying() const { return misses < 64 || 4 * hits >= misses; }
};

// What a streamed file's window keeps behind the read position when it drops what is read
// (TokenCursor::compact): between blocks, and within a block's long arrays of numbers (a
// VERTEXARRAY of a molecular surface is one block of 100 MB).
inline constexpr std::size_t kWindowKeep = std::size_t{4} << 20;
// Elements of an array read between two such drops.
inline constexpr long long kElementsPerCompact = 1 << 16;

// Everything one load reads into, across INCLUDEd files.
struct Reader {
    Reader(Scene& scene, const SceneLoadOptions& options) : builder(scene), diagnostics(options) {}

    SceneBuilder builder;
    Diagnostics diagnostics;
    TokenCursor* in = nullptr;  // the file being read; an INCLUDE swaps in its own
    std::string base_dir;       // INCLUDE paths are relative to it
    std::vector<std::string>* files_read = nullptr;     // SceneLoadOptions::files_read
    std::vector<std::string> include_stack;             // canonical paths of the files being read
    std::size_t includes_expanded = 0;                  // INCLUDEs read so far, each time counted
    std::uint64_t included_bytes = 0;                   // their text, each time counted
    std::unordered_map<std::string, Texture> textures;  // TEXDEF and TEXALIAS names
    std::unordered_map<std::string, std::uint32_t> images;  // IMAGEDEF names: scene.images
    // Image files TEXFUNC 7 to 10 have read (or stood in for), by resolved path: each once.
    std::unordered_map<std::string, std::uint32_t> image_files;
    CameraKeywords camera;
    // Where VIEWDIR and UPDIR were last given, for the camera's errors (in the file being read
    // when the camera is built: the top one).
    std::optional<std::size_t> view_offset;
    std::optional<std::size_t> up_offset;
    std::size_t keyword_offset = 0;  // of the block being read, in the file being read
    // The open clip group: the include depth (include_stack.size()) of the file that started
    // it, 0 for none, and where its START_CLIPGROUP is in that file.
    std::size_t clip_group_file = 0;
    std::size_t clip_group_offset = 0;
    // A SCALARVOL's texture is being read: its OPACITY is a density scale, any value.
    bool volume_texture = false;
    InlineTextures inline_textures;
};

// Reads the whole scene: BEGIN_SCENE RESOLUTION w h, blocks, END_SCENE.
void read_scene(Reader& r, std::string_view text, const std::string& source);
// The same for a file read as it goes (StreamedText), in a window that drops what is read.
void read_scene(Reader& r, StreamedText& text, const std::string& source);

// A block after its keyword.
using BlockReader = void (*)(Reader&);

// ---- grammar_objects.cpp ----
void read_sphere(Reader& r);
void read_plane(Reader& r);
void read_ring(Reader& r);
void read_cylinder(Reader& r);
void read_fcylinder(Reader& r);
void read_polycylinder(Reader& r);
void read_box(Reader& r);
void read_tri(Reader& r);
void read_stri(Reader& r);
void read_vcstri(Reader& r);
void read_vertex_array(Reader& r);

// ---- grammar_mesh_sources.cpp ----
void read_scape(Reader& r);
void read_tpolyfile(Reader& r);

// ---- grammar_settings.cpp ----
void read_resolution(Reader& r);
void read_camera(Reader& r);
void read_light(Reader& r);
void read_spotlight(Reader& r);
void read_directional_light(Reader& r);
void read_background(Reader& r);
void read_background_gradient(Reader& r);
void read_fog(Reader& r);
void read_shader_mode(Reader& r);
void read_sky_light(Reader& r);
// After END_SCENE: the camera from everything CAMERA blocks said.
void finish_camera(Reader& r);

// ---- grammar_clip_groups.cpp ----
void read_start_clipgroup(Reader& r);
void read_end_clipgroup(Reader& r);
// At END_SCENE or the end of a file (`end` names which, at `at`): refuses a clip group that
// this file started and did not end.
void check_no_open_clip_group(Reader& r, std::size_t at, const char* end);

// ---- grammar_textures.cpp ----
// AMBIENT ... OPACITY ... then COLOR and TEXFUNC, or VCST for the texture of a VCSTRI.
Texture read_texture_body(Reader& r, bool vcst);
// "TEXTURE body" or a texture name, as the Material it becomes.
std::uint32_t read_material(Reader& r);
// "TEXTURE body" or a texture name, as written (not made a Material).
Texture read_texture(Reader& r);
// A texture reference of an object that is skipped: read, unchecked, not made a Material.
void skip_texture_ref(Reader& r);
void read_texdef(Reader& r);
void read_texalias(Reader& r);

// ---- grammar_volumes.cpp ----
// SCALARVOL MIN v MAX v DIM x y z FILE name, then a texture.
void read_scalarvol(Reader& r);

// ---- grammar_images.cpp ----
// IMAGEDEF name FORMAT RGB24 RESOLUTION x y z ENCODING HEX, then x*y*z hexadecimal colours.
void read_imagedef(Reader& r);
// TEXFUNC 10's parameters after the number: image name, CENTER, ROTATE, SCALE, UAXIS, VAXIS,
// WAXIS; the scene.textures index (a name no IMAGEDEF defined is an image file).
std::uint32_t read_volume_texture(Reader& r);
// TEXFUNC 7 (cylindrical), 8 (spherical) or 9 (planar image) after the number: image name,
// CENTER, ROTATE, SCALE and for 9 UAXIS, VAXIS; the scene.textures index.
std::uint32_t read_image_texture(Reader& r, long long func);

}  // namespace fastrt::tachyon
