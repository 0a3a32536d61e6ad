// IMAGEDEF (an inline RGB image, 3-D for VMD's volume textures), TEXFUNC 10, the volume
// texture that maps a surface point into such an image, and TEXFUNC 7 to 9, the cylindrical,
// spherical and planar image maps. A name no IMAGEDEF defined is an image file (PPM or TGA).
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>

#include "common/base/input_limits.h"
#include "common/base/message_text.h"
#include "common/base/stop_request.h"
#include "common/scene/image_files.h"
#include "common/scene/tachyon/grammar.h"

namespace fastrt::tachyon {

namespace {

constexpr const char* kImagedef = "IMAGEDEF";

int hex_digit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

// One colour of 1 to 4 hexadecimal digits a channel (3, 6, 9 or 12 in all), as 8-bit codes:
// one digit is repeated (f = ff), more than two keep the two most significant, as Tachyon
// converts them. False for any other text.
bool parse_hex_colour(std::string_view text, std::uint8_t (&rgb)[3]) {
    if (text.size() != 3 && text.size() != 6 && text.size() != 9 && text.size() != 12) {
        return false;
    }
    const std::size_t digits = text.size() / 3;
    for (std::size_t channel = 0; channel < 3; ++channel) {
        unsigned value = 0;
        for (std::size_t i = 0; i < digits; ++i) {
            const int d = hex_digit(text[channel * digits + i]);
            if (d < 0) return false;
            value = value * 16 + static_cast<unsigned>(d);
        }
        if (digits == 1) value |= value << 4;
        if (digits > 2) value >>= 4 * (digits - 2);
        rgb[channel] = static_cast<std::uint8_t>(value);
    }
    return true;
}

// The image a TEXFUNC names: an IMAGEDEF's, else the file of that name (relative to the
// folder of the file being read, as INCLUDE's), read once. A file that cannot be read is
// rendered as Tachyon renders it, plain white, with one warning.
std::uint32_t find_image(Reader& r, const TachyonToken& name) {
    const std::string text(name.text);
    if (const auto it = r.images.find(text); it != r.images.end()) return it->second;
    std::filesystem::path path(text);
    if (path.is_relative() && !r.base_dir.empty()) path = std::filesystem::path(r.base_dir) / path;
    const std::string file = path.string();
    Scene& scene = r.builder.scene();
    if (const auto it = r.image_files.find(file); it != r.image_files.end()) return it->second;
    const auto index = static_cast<std::uint32_t>(scene.images.size());
    r.image_files.emplace(file, index);
    std::error_code error;
    const bool regular = std::filesystem::is_regular_file(path, error);
    TextureImageRead read;
    if (regular) {
        read = read_texture_image_file(file, text);
        if (r.files_read) r.files_read->push_back(file);
    } else {
        read.problem = std::filesystem::exists(path, error)
                           ? "is not a regular file"
                           : "is neither an IMAGEDEF name nor a file that exists";
    }
    const std::string shown_name = quote_text(text, kMaxQuotedPathChars);
    if (read.status == RasterStatus::Unreadable) {
        r.in->warn(name.offset, "image " + shown_name + " " + read.problem +
                                    "; it is rendered plain white, as Tachyon fakes an image it "
                                    "cannot load");
        scene.images.push_back(stand_in_texture_image(text));
        return index;
    }
    if (read.status == RasterStatus::Truncated) {
        r.in->warn(name.offset, "image " + shown_name + " " + read.problem);
    }
    scene.images.push_back(std::move(read.image));
    return index;
}

}  // namespace

void read_imagedef(Reader& r) {
    TokenCursor& in = *r.in;
    const TachyonToken name = in.need("an image name after IMAGEDEF");
    in.expect("FORMAT", kImagedef);
    const TachyonToken format = in.need("a format after FORMAT");
    if (!keyword_is(format.text, "RGB24")) {
        in.fail(format.offset,
                "IMAGEDEF FORMAT must be RGB24 (the only format of Tachyon's scene files), got '" +
                    shown(format.text) + "'");
    }
    in.expect("RESOLUTION", kImagedef);
    TextureImage image;
    image.name = std::string(name.text);
    image.width = static_cast<int>(in.integer("RESOLUTION", 1, kMaxImageSide));
    image.height = static_cast<int>(in.integer("RESOLUTION", 1, kMaxImageSide));
    image.depth = static_cast<int>(in.integer("RESOLUTION", 1, kMaxImageSide));
    const std::size_t resolution_at = in.last_offset();
    const std::int64_t texels = std::int64_t{image.width} * image.height * image.depth;
    if (texels > kMaxTextureTexels) {
        in.fail(resolution_at, "IMAGEDEF RESOLUTION gives " + std::to_string(texels) +
                                   " texels, more than the limit of " +
                                   std::to_string(kMaxTextureTexels));
    }
    in.expect("ENCODING", kImagedef);
    const TachyonToken encoding = in.need("an encoding after ENCODING");
    if (!keyword_is(encoding.text, "HEX")) {
        in.fail(encoding.offset,
                "IMAGEDEF ENCODING must be HEX (the only encoding of Tachyon's scene files), got "
                "'" +
                    shown(encoding.text) + "'");
    }
    // Each texel takes at least 4 bytes (3 digits and a separator): a large RESOLUTION over a
    // short file fails here, before anything is allocated for it.
    if (static_cast<std::uint64_t>(texels) > in.remaining() / 4) {
        in.fail(resolution_at, "IMAGEDEF RESOLUTION gives " + std::to_string(texels) +
                                   " texels, but only " + std::to_string(in.remaining()) +
                                   " bytes of the file follow (at least 4 a texel)");
    }
    image.rgb.resize(3 * static_cast<std::size_t>(texels));
    for (std::int64_t i = 0; i < texels; ++i) {
        if ((i & 0xffff) == 0xffff) throw_if_stop_requested();
        const TachyonToken t = in.need("a hexadecimal colour in IMAGEDEF");
        std::uint8_t rgb[3];
        if (!parse_hex_colour(t.text, rgb)) {
            in.fail(t.offset,
                    "expected a colour of 3, 6, 9 or 12 hexadecimal digits in IMAGEDEF, got '" +
                        shown(t.text) + "'");
        }
        for (std::size_t c = 0; c < 3; ++c) image.rgb[3 * static_cast<std::size_t>(i) + c] = rgb[c];
    }
    Scene& scene = r.builder.scene();
    const auto index = static_cast<std::uint32_t>(scene.images.size());
    // Tachyon keeps the first image of a name (its image table is looked up by name).
    if (!r.images.emplace(image.name, index).second) {
        in.warn(name.offset, "image '" + shown(name.text) +
                                 "' is defined again; the first definition is kept, as Tachyon "
                                 "does");
        return;
    }
    scene.images.push_back(std::move(image));
}

std::uint32_t read_volume_texture(Reader& r) {
    constexpr const char* kTexture = "TEXTURE";
    TokenCursor& in = *r.in;
    const TachyonToken name = in.need("an image name after TEXFUNC 10");
    TextureMap map;
    map.center = in.keyword_point("CENTER", kTexture);
    map.offset = in.keyword_vec3("ROTATE", kTexture);  // Tachyon adds it after SCALE
    map.scale = in.keyword_vec3("SCALE", kTexture);
    map.u_axis = in.keyword_vec3("UAXIS", kTexture);
    map.v_axis = in.keyword_vec3("VAXIS", kTexture);
    map.w_axis = in.keyword_vec3("WAXIS", kTexture);
    map.image = find_image(r, name);
    return r.builder.texture_map(map);
}

std::uint32_t read_image_texture(Reader& r, long long func) {
    constexpr const char* kTexture = "TEXTURE";
    TokenCursor& in = *r.in;
    const TachyonToken name = in.need("an image name after TEXFUNC ", std::to_string(func));
    TextureMap map;
    map.kind = func == 7   ? TextureKind::CylindricalImage
               : func == 8 ? TextureKind::SphericalImage
                           : TextureKind::PlanarImage;
    map.center = in.keyword_point("CENTER", kTexture);
    map.offset = in.keyword_vec3("ROTATE", kTexture);  // Tachyon adds it after SCALE
    map.scale = in.keyword_vec3("SCALE", kTexture);
    if (func == 9) {
        map.u_axis = in.keyword_vec3("UAXIS", kTexture);
        map.v_axis = in.keyword_vec3("VAXIS", kTexture);
    }
    map.image = find_image(r, name);
    return r.builder.texture_map(map);
}

}  // namespace fastrt::tachyon
