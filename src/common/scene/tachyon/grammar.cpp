// The top level of a Tachyon scene: BEGIN_SCENE, RESOLUTION, then blocks dispatched by keyword
// from one table until END_SCENE. INCLUDE reads another file's blocks in place.
#include "common/scene/tachyon/grammar.h"

#include <filesystem>
#include <string>

#include "common/base/input_limits.h"
#include "common/base/stop_request.h"

namespace fastrt::tachyon {

namespace {

namespace fs = std::filesystem;

constexpr int kMaxIncludeDepth = 64;

// ---- keywords outside the subset whose grammar is known: read to be skipped ----

void skip_mgffile(Reader& r) {
    r.in->need("a file name after MGFFILE");
}

void read_include(Reader& r);

// ---- the keyword table ----

struct Keyword {
    const char* name;  // upper case; matched case-insensitively
    BlockReader read;  // the block after the keyword (outside the subset: skips it exactly)
    // Set for a keyword outside the subset: an error naming why, or with --lenient a warning
    // saying what it does instead, then `read`.
    const char* unsupported_because = nullptr;
    const char* lenient_does = "skips it";
    bool lenient_warns = true;  // false: another keyword's warning covers it
};

const Keyword kKeywords[] = {
    {"SPHERE", read_sphere},
    {"TRI", read_tri},
    {"STRI", read_stri},
    {"VCSTRI", read_vcstri},
    {"FCYLINDER", read_fcylinder},
    {"TEXDEF", read_texdef},
    {"TEXALIAS", read_texalias},
    {"VERTEXARRAY", read_vertex_array},
    {"CYLINDER", read_cylinder},
    {"POLYCYLINDER", read_polycylinder},
    {"RING", read_ring},
    {"PLANE", read_plane},
    {"BOX", read_box},
    {"LIGHT", read_light},
    {"SPOTLIGHT", read_spotlight},
    {"DIRECTIONAL_LIGHT", read_directional_light},
    {"CAMERA", read_camera},
    {"RESOLUTION", read_resolution},
    {"BACKGROUND", read_background},
    {"BACKGROUND_GRADIENT", read_background_gradient},
    {"FOG", read_fog},
    {"SHADER_MODE", read_shader_mode},
    {"SKY_LIGHT", read_sky_light},
    {"INCLUDE", read_include},
    {"IMAGEDEF", read_imagedef},
    {"START_CLIPGROUP", read_start_clipgroup},
    {"END_CLIPGROUP", read_end_clipgroup},
    {"SCALARVOL", read_scalarvol},
    {"SCAPE", read_scape},
    {"TPOLYFILE", read_tpolyfile},
    {"MGFFILE", skip_mgffile, "MGF files are outside the subset"},
};

const Keyword* find_keyword(std::string_view token) {
    for (const Keyword& k : kKeywords) {
        if (keyword_is(token, k.name)) return &k;
    }
    return nullptr;
}

// Blocks until END_SCENE (true) or the end of the input (false).
bool read_blocks(Reader& r, bool top) {
    TokenCursor& in = *r.in;
    while (true) {
        throw_if_stop_requested();
        // Between blocks no token is held: a streamed file's window drops what is read.
        in.compact(kWindowKeep);
        const TachyonToken t = in.next();
        if (t.end()) return false;
        if (keyword_is(t.text, "END_SCENE")) {
            check_no_open_clip_group(r, t.offset, "END_SCENE");
            return true;
        }
        if (keyword_is(t.text, "BEGIN_SCENE")) {
            in.fail(t.offset, top ? "BEGIN_SCENE twice" : "BEGIN_SCENE in an included file");
        }
        const Keyword* k = find_keyword(t.text);
        if (!k) in.fail(t.offset, "unknown keyword '" + shown(t.text) + "'");
        if (k->unsupported_because && (k->lenient_warns || !in.lenient())) {
            in.unsupported(t.offset, k->name, k->unsupported_because, k->lenient_does);
        }
        r.keyword_offset = t.offset;
        k->read(r);
    }
}

// A file's identity for cycle detection: its canonical path where it has one.
std::string canonical_key(const fs::path& path) {
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(path, ec);
    return ec ? path.string() : canonical.string();
}

// INCLUDE name: that file's blocks, read in place (up to its END_SCENE, if any).
void read_include(Reader& r) {
    TokenCursor& outer = *r.in;
    const TachyonToken name = outer.need("a file name after INCLUDE");
    fs::path path(std::string(name.text));
    if (path.is_relative() && !r.base_dir.empty()) path = fs::path(r.base_dir) / path;
    const std::string file = path.string();
    const std::string key = canonical_key(path);
    for (const std::string& open : r.include_stack) {
        if (open == key) {
            outer.fail(name.offset,
                       "include cycle: '" + shown(name.text) + "' is already being read");
        }
    }
    if (r.include_stack.size() >= static_cast<std::size_t>(kMaxIncludeDepth)) {
        outer.fail(name.offset, "INCLUDE nested deeper than " + std::to_string(kMaxIncludeDepth));
    }
    // A file may INCLUDE the same small file many times, and each of those may do the same:
    // 40 files of 4 KB can ask for 2^39 objects. Bound the expansion in all, not per file.
    if (r.includes_expanded >= kMaxIncludeExpansions) {
        outer.fail(name.offset, "INCLUDE '" + shown(name.text) + "': more than " +
                                    std::to_string(kMaxIncludeExpansions) +
                                    " INCLUDEs expanded in all (each file counts every time)");
    }
    std::string text;
    try {
        text = read_scene_text(file, "", kMaxTachyonFileBytes, "a Tachyon file");
    } catch (const SceneError& e) {
        outer.fail(name.offset, "INCLUDE '" + shown(name.text) + "': " + e.what());
    }
    ++r.includes_expanded;
    r.included_bytes += text.size();
    if (r.included_bytes > kMaxIncludedBytes) {
        outer.fail(name.offset, "INCLUDE '" + shown(name.text) +
                                    "': the INCLUDEd files add up to " + "more than " +
                                    std::to_string(kMaxIncludedBytes >> 20) +
                                    " MiB (each file counts every time)");
    }
    if (r.files_read) r.files_read->push_back(file);
    TokenCursor inner(text, file, r.diagnostics);
    const std::string outer_dir = r.base_dir;
    r.in = &inner;
    r.base_dir = path.parent_path().string();
    r.include_stack.push_back(key);
    if (!read_blocks(r, false)) check_no_open_clip_group(r, inner.offset(), "end of file");
    inner.finish();
    r.include_stack.pop_back();
    r.base_dir = outer_dir;
    r.in = &outer;
}

}  // namespace

namespace {

void read_scene_from(Reader& r, TokenCursor& in, const std::string& source) {
    r.in = &in;
    r.include_stack.push_back(canonical_key(fs::path(source)));
    TachyonToken t = in.next();
    if (!keyword_is(t.text, "BEGIN_SCENE")) {
        if (t.end()) in.fail(t.offset, "unexpected end of file, expected BEGIN_SCENE");
        in.fail(t.offset, "expected BEGIN_SCENE, got '" + shown(t.text) + "'");
    }
    t = in.next();
    if (!keyword_is(t.text, "RESOLUTION")) {
        if (t.end()) in.fail(t.offset, "unexpected end of file, expected RESOLUTION");
        in.fail(t.offset, "expected RESOLUTION after BEGIN_SCENE, got '" + shown(t.text) + "'");
    }
    read_resolution(r);
    if (!read_blocks(r, true)) in.fail(in.offset(), "unexpected end of file, expected END_SCENE");
    in.finish();
    finish_camera(r);
    r.diagnostics.report_hidden(source);
    r.in = nullptr;
}

}  // namespace

void read_scene(Reader& r, std::string_view text, const std::string& source) {
    TokenCursor in(text, source, r.diagnostics);
    read_scene_from(r, in, source);
}

void read_scene(Reader& r, StreamedText& text, const std::string& source) {
    TokenCursor in(text, source, r.diagnostics);
    read_scene_from(r, in, source);
}

}  // namespace fastrt::tachyon
