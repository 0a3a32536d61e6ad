// TEXTURE bodies, texture references, TEXDEF and TEXALIAS.
#include <algorithm>
#include <string>

#include "common/scene/radiometric_limits.h"
#include "common/scene/tachyon/grammar.h"

namespace fastrt::tachyon {

namespace {

constexpr const char* kTexture = "TEXTURE";

// TEXFUNC n's texture, by n.
const char* const kTexfuncNames[] = {"",
                                     "3D checker",
                                     "grit",
                                     "marble",
                                     "wood",
                                     "gradient",
                                     "cylindrical checker",
                                     "cylindrical image",
                                     "spherical image",
                                     "planar image",
                                     "volume image"};

// TEXFUNC 1..9 and its parameters: an error, or with --lenient the plain COLOR (TEXFUNC 10 is
// read_volume_texture's).
void read_texfunc_parameters(TokenCursor& in, long long func) {
    const std::size_t at = in.last_offset();
    const std::string what = std::to_string(func) + " (" + kTexfuncNames[func] + " texture";
    if (!in.lenient()) {
        in.fail(at,
                "unsupported TEXFUNC " + what +
                    "; only TEXFUNC 0 and 10 are in the subset; --lenient uses the plain COLOR)");
    }
    in.warn_once(at, "TEXFUNC " + std::to_string(func),
                 "TEXFUNC " + what + ") replaced by its plain COLOR");
    if (func >= 7) in.need("an image name after TEXFUNC");
    in.keyword_vec3("CENTER", kTexture);
    in.keyword_vec3("ROTATE", kTexture);
    in.keyword_vec3("SCALE", kTexture);
    if (func >= 9) {
        in.keyword_vec3("UAXIS", kTexture);
        in.keyword_vec3("VAXIS", kTexture);
    }
}

// A texture reference: the texture and, for a named one, its name (a key of r.textures).
struct TextureRef {
    Texture texture;
    std::string_view name;
};

// A texture by name (names are case-sensitive); an unknown one is an error, or with --lenient
// Tachyon's default texture.
TextureRef find_texture(Reader& r, const TachyonToken& name) {
    const auto it = r.textures.find(std::string(name.text));
    if (it != r.textures.end()) return {it->second, it->first};
    TokenCursor& in = *r.in;
    if (!in.lenient()) in.fail(name.offset, "unknown texture name '" + shown(name.text) + "'");
    in.warn(name.offset,
            "unknown texture name '" + shown(name.text) + "', using Tachyon's default texture");
    return {};
}

TextureRef read_texture_ref(Reader& r) {
    const TachyonToken t = r.in->need("TEXTURE or a texture name");
    if (keyword_is(t.text, "TEXTURE")) return {read_texture_body(r, false), {}};
    return find_texture(r, t);
}

// Tachyon keeps the first definition of a name and silently ignores later ones (its
// lattice.dat example relies on it: its generator cut names to six characters).
void define_texture(Reader& r, const TachyonToken& name, const Texture& texture) {
    if (!r.textures.emplace(std::string(name.text), texture).second) {
        r.in->warn(name.offset,
                   "texture '" + shown(name.text) +
                       "' is defined again; the first definition is kept, as Tachyon does");
    }
}

}  // namespace

// AMBIENT a DIFFUSE d SPECULAR s OPACITY o [TRANSMODE m] [OUTLINE o OUTLINE_WIDTH w]
// [PHONG PLASTIC|METAL p PHONG_SIZE s] then COLOR r g b TEXFUNC n [...], or VCST.
Texture read_texture_body(Reader& r, bool vcst) {
    const Bounds kCoefficient = Bounds::closed(0, kMaxReflectance);
    TokenCursor& in = *r.in;
    Texture tex;
    if (vcst && keyword_is(in.peek().text, "TEXTURE")) in.next();  // optional here
    in.expect("AMBIENT", kTexture);
    tex.ambient = in.number("AMBIENT", kCoefficient);
    in.expect("DIFFUSE", kTexture);
    tex.diffuse = in.number("DIFFUSE", kCoefficient);
    in.expect("SPECULAR", kTexture);
    tex.specular = in.number("SPECULAR", Bounds::closed(0, 1));
    in.expect("OPACITY", kTexture);
    tex.opacity = in.number("OPACITY", Bounds::closed(0, 1));
    const char* next_what = vcst ? "VCST" : "COLOR";
    TachyonToken t = in.need(next_what, " in TEXTURE");
    if (keyword_is(t.text, "TRANSMODE")) {
        // Tachyon knows one mode word, R3D; any other leaves the texture in the scene's mode.
        const TachyonToken mode = in.need("a transparency mode after TRANSMODE");
        tex.raster3d = keyword_is(mode.text, "R3D");
        if (!tex.raster3d) {
            in.warn_once(mode.offset, "TRANSMODE " + shown(mode.text),
                         "TRANSMODE '" + shown(mode.text) +
                             "' is not R3D: ignored, as Tachyon ignores it (the scene's "
                             "transparency mode applies)");
        }
        t = in.need(next_what, " in TEXTURE");
    }
    if (keyword_is(t.text, "OUTLINE")) {
        // VMD's Goodsell material writes 4: above 1 the rim goes below black, as in Tachyon.
        tex.outline = in.number("OUTLINE", Bounds::closed(0, kMaxOutline));
        in.expect("OUTLINE_WIDTH", kTexture);
        // Above 1 the edge exponent would be negative (an infinite factor face-on).
        tex.outline_width = in.number("OUTLINE_WIDTH", Bounds::closed(0, 1));
        t = in.need(next_what, " in TEXTURE");
    }
    if (keyword_is(t.text, "PHONG")) {
        const TachyonToken kind = in.need("PLASTIC or METAL after PHONG");
        if (keyword_is(kind.text, "METAL")) {
            tex.metal = true;
        } else if (!keyword_is(kind.text, "PLASTIC")) {
            in.fail(kind.offset,
                    "expected PLASTIC or METAL after PHONG, got '" + shown(kind.text) + "'");
        }
        tex.phong = in.number("PHONG", kCoefficient);
        in.expect("PHONG_SIZE", kTexture);
        tex.phong_size = in.number("PHONG_SIZE", Bounds::at_least(0));
        t = in.need(next_what, " in TEXTURE");
    }
    if (vcst) {
        if (!keyword_is(t.text, "VCST")) {
            in.fail(t.offset, "expected VCST in a VCSTRI's TEXTURE, got '" + shown(t.text) + "'");
        }
        return tex;
    }
    if (!keyword_is(t.text, "COLOR")) {
        in.fail(t.offset, "expected COLOR in TEXTURE, got '" + shown(t.text) + "'");
    }
    tex.color = in.colour("COLOR", kMaxReflectance);
    // The material's colours are coefficient x COLOR (scene_builder.cpp): bounded as a product.
    const float coefficient = std::max({tex.ambient, tex.diffuse, tex.metal ? tex.phong : 0.0f});
    const float largest = coefficient * max_component(tex.color);
    if (!(largest <= kMaxReflectance)) {
        in.fail(in.last_offset(), "COLOR times AMBIENT, DIFFUSE or PHONG must be <= " +
                                      format_number(kMaxReflectance) + ", got " +
                                      format_float(largest));
    }
    in.expect("TEXFUNC", kTexture);
    const auto func = in.integer("TEXFUNC", 0, 10);
    if (func == 10) {
        tex.map = read_volume_texture(r);
    } else if (func >= 7) {
        tex.map = read_image_texture(r, func);
    } else if (func != 0) {
        read_texfunc_parameters(in, func);
    }
    return tex;
}

// A named texture names the Material (the first name wins when several textures have the same
// value).
std::uint32_t read_material(Reader& r) {
    const TextureRef ref = read_texture_ref(r);
    return r.builder.material(ref.texture, false, ref.name);
}

void skip_texture_ref(Reader& r) {
    r.in->set_range_checks(false);
    read_texture_ref(r);
    r.in->set_range_checks(true);
}

void read_texdef(Reader& r) {
    const TachyonToken name = r.in->need("a texture name after TEXDEF");
    define_texture(r, name, read_texture_body(r, false));
}

void read_texalias(Reader& r) {
    const TachyonToken name = r.in->need("a texture name after TEXALIAS");
    const TachyonToken old = r.in->need("a texture name after TEXALIAS ", shown(name.text));
    define_texture(r, name, find_texture(r, old).texture);
}

}  // namespace fastrt::tachyon
