// The JSON scene's "images" (RGB volumes, inline, raw files, or PPM and TGA files) and
// "textures" (how a texture maps a surface point into an image), and the names materials
// refer to them by.
#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "common/base/input_limits.h"
#include "common/base/message_text.h"
#include "common/scene/image_files.h"
#include "common/scene/json_scene_parts.h"
#include "common/scene/radiometric_limits.h"

namespace fastrt::json_scene {

namespace {

// A file that status() found missing (or could not look at: a folder without search rights).
std::string missing_file(const std::string& file, const std::filesystem::path& path,
                         const std::error_code& error) {
    return cannot_open_message(file, path.string(),
                               error ? error.message() : std::strerror(ENOENT));
}

}  // namespace

void read_raw_file(const JsonCursor& c, const std::string& base_dir,
                   std::vector<std::string>* files_read, std::uint8_t* data, std::uint64_t size,
                   const char* per_byte) {
    const std::string file = c.string();
    std::filesystem::path path(file);
    if (!base_dir.empty() && path.is_relative()) path = std::filesystem::path(base_dir) / path;
    const std::string shown = quote_text(file, kMaxQuotedPathChars);
    std::error_code error;
    const std::filesystem::file_status status = std::filesystem::status(path, error);
    if (!std::filesystem::exists(status)) c.fail(missing_file(file, path, error));
    if (!std::filesystem::is_regular_file(status)) c.fail(shown + " is not a regular file");
    const std::uintmax_t found = std::filesystem::file_size(path, error);
    if (error || found != size) {
        c.fail(shown + " is " + std::to_string(error ? 0 : found) + " bytes, expected " +
               std::to_string(size) + " (" + per_byte + ")");
    }
    errno = 0;
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        c.fail(
            cannot_open_message(file, path.string(), std::strerror(errno != 0 ? errno : ENOENT)));
    }
    if (files_read) files_read->push_back(path.string());
    in.read(reinterpret_cast<char*>(data), static_cast<std::streamsize>(size));
    if (!in) c.fail("cannot read " + shown);
}

namespace {

// Whether a "file" is a PPM or TGA image (by its name's ending, any case) rather than raw.
bool names_picture_file(std::string file) {
    for (char& ch : file) {
        if (ch >= 'A' && ch <= 'Z') ch = static_cast<char>(ch - 'A' + 'a');
    }
    auto ends_with = [&](const char* ext) {
        const std::string e(ext);
        return file.size() > e.size() && file.compare(file.size() - e.size(), e.size(), e) == 0;
    };
    return ends_with(".ppm") || ends_with(".tga");
}

// A PPM or TGA file: its header gives the size (a "size" given too must agree). Unlike a
// Tachyon file's TEXFUNC, a JSON scene gets no stand-in: an unreadable image is an error.
TextureImage read_picture_image(const JsonCursor& c, const std::string& name,
                                const std::string& base_dir, std::vector<std::string>* files_read) {
    const JsonCursor file = c.require("file");
    const std::string text = file.string();
    std::filesystem::path path(text);
    if (!base_dir.empty() && path.is_relative()) path = std::filesystem::path(base_dir) / path;
    const std::string shown = quote_text(text, kMaxQuotedPathChars);
    std::error_code error;
    const std::filesystem::file_status status = std::filesystem::status(path, error);
    if (!std::filesystem::exists(status)) file.fail(missing_file(text, path, error));
    if (!std::filesystem::is_regular_file(status)) file.fail(shown + " is not a regular file");
    if (files_read) files_read->push_back(path.string());
    // The format by the name in lower case, by Tachyon's rule (image_file_kind).
    std::string lower = text;
    for (char& ch : lower) {
        if (ch >= 'A' && ch <= 'Z') ch = static_cast<char>(ch - 'A' + 'a');
    }
    TextureImageRead read = read_texture_image_file(path.string(), lower);
    if (read.status != RasterStatus::Ok) file.fail(shown + " " + read.problem);
    read.image.name = name;
    if (const std::optional<JsonCursor> size = c.find("size")) {
        const std::vector<JsonCursor> sides = size->elements();
        if (sides.size() != 3) size->fail("expected [width, height, depth]");
        const int w = read_int(sides[0], 1, static_cast<int>(kMaxImageSide));
        const int h = read_int(sides[1], 1, static_cast<int>(kMaxImageSide));
        const int d = read_int(sides[2], 1, static_cast<int>(kMaxImageSide));
        if (w != read.image.width || h != read.image.height || d != 1) {
            size->fail("is [" + std::to_string(w) + ", " + std::to_string(h) + ", " +
                       std::to_string(d) + "], but " + shown + " is [" +
                       std::to_string(read.image.width) + ", " + std::to_string(read.image.height) +
                       ", 1]");
        }
    }
    return std::move(read.image);
}

TextureImage read_image(const JsonCursor& c, const std::string& name, const std::string& base_dir,
                        std::vector<std::string>* files_read) {
    c.expect_object();
    c.check_keys({"size", "rgb", "file"});
    if (const std::optional<JsonCursor> file = c.find("file");
        file && !c.find("rgb") && names_picture_file(file->string())) {
        return read_picture_image(c, name, base_dir, files_read);
    }
    TextureImage image;
    image.name = name;
    const JsonCursor size = c.require("size");
    const std::vector<JsonCursor> sides = size.elements();
    if (sides.size() != 3) size.fail("expected [width, height, depth]");
    image.width = read_int(sides[0], 1, static_cast<int>(kMaxImageSide));
    image.height = read_int(sides[1], 1, static_cast<int>(kMaxImageSide));
    image.depth = read_int(sides[2], 1, static_cast<int>(kMaxImageSide));
    const std::int64_t texels = std::int64_t{image.width} * image.height * image.depth;
    if (texels > kMaxTextureTexels) {
        size.fail("gives " + std::to_string(texels) + " texels, more than the limit of " +
                  std::to_string(kMaxTextureTexels));
    }
    const std::optional<JsonCursor> rgb = c.find("rgb");
    const std::optional<JsonCursor> file = c.find("file");
    if (rgb.has_value() == file.has_value()) c.fail("needs exactly one of \"rgb\" and \"file\"");
    if (rgb) {
        // The count is checked before anything is allocated for the texels.
        const std::vector<JsonCursor> codes = rgb->elements();
        if (static_cast<std::uint64_t>(codes.size()) != 3 * static_cast<std::uint64_t>(texels)) {
            rgb->fail("expected " + std::to_string(3 * texels) + " codes (3 a texel), got " +
                      std::to_string(codes.size()));
        }
        image.rgb.reserve(codes.size());
        for (const JsonCursor& code : codes) {
            image.rgb.push_back(static_cast<std::uint8_t>(read_int(code, 0, 255)));
        }
    } else {
        image.rgb.resize(3 * static_cast<std::size_t>(texels));
        read_raw_file(*file, base_dir, files_read, image.rgb.data(), image.rgb.size(), "3 a texel");
    }
    return image;
}

std::uint32_t index_of(const JsonCursor& c, std::string_view what,
                       const std::unordered_map<std::string, std::uint32_t>& names) {
    const std::string name = c.string();
    const auto it = names.find(name);
    if (it != names.end()) return it->second;
    std::vector<std::string> known;
    for (const auto& entry : names) known.push_back(entry.first);
    std::sort(known.begin(), known.end());
    c.fail(unknown_name_message(what, name, known));
}

}  // namespace

void read_images(const std::optional<JsonCursor>& c, const std::string& base_dir,
                 std::vector<std::string>* files_read, Scene& scene, NameIndex& names) {
    if (!c) return;
    for (const auto& [name, definition] : c->members()) {
        names.emplace(name, static_cast<std::uint32_t>(scene.images.size()));
        scene.images.push_back(read_image(definition, name, base_dir, files_read));
    }
}

void read_textures(const std::optional<JsonCursor>& c, const NameIndex& images, Scene& scene,
                   NameIndex& names) {
    if (!c) return;
    for (const auto& [name, t] : c->members()) {
        t.expect_object();
        TextureMap map;
        // In TextureKind's order: the index is the kind.
        map.kind = static_cast<TextureKind>(read_enum(
            t.require("type"), "texture type",
            {"volume", "checker", "grit", "marble", "wood", "gradient", "cylindrical_checker",
             "cylindrical_image", "spherical_image", "planar_image"}));
        // Each kind takes the keys it reads: a key it does not read is an error, not silently
        // ignored. Volumes take all three axes, planar maps u and v, the others none.
        const bool has_image = texture_has_image(map.kind);
        std::vector<std::string> keys{"type"};
        if (has_image) keys.emplace_back("image");
        keys.insert(keys.end(), {"center", "offset", "scale"});
        if (map.kind == TextureKind::Volume || map.kind == TextureKind::PlanarImage) {
            keys.insert(keys.end(), {"u_axis", "v_axis"});
        }
        if (map.kind == TextureKind::Volume) keys.emplace_back("w_axis");
        if (map.kind == TextureKind::Grit || map.kind == TextureKind::Gradient) {
            keys.emplace_back("color");
        }
        t.check_keys(keys);
        if (has_image) map.image = index_of(t.require("image"), "image", images);
        if (auto v = t.find("center")) map.center = read_point(*v);
        if (auto v = t.find("offset")) map.offset = read_point(*v);
        if (auto v = t.find("scale")) map.scale = read_point(*v);
        if (auto v = t.find("u_axis")) map.u_axis = read_point(*v);
        if (auto v = t.find("v_axis")) map.v_axis = read_point(*v);
        if (auto v = t.find("w_axis")) map.w_axis = read_point(*v);
        if (auto v = t.find("color")) map.color = read_color(*v, kMaxReflectance);
        names.emplace(name, static_cast<std::uint32_t>(scene.textures.size()));
        scene.textures.push_back(map);
    }
}

std::uint32_t read_texture_ref(const JsonCursor& c, const NameIndex& textures) {
    return index_of(c, "texture", textures);
}

}  // namespace fastrt::json_scene
