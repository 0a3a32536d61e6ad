// TEXTURE bodies, texture references, TEXDEF and TEXALIAS.
#include <algorithm>
#include <string>
#include <utility>

#include "common/scene/radiometric_limits.h"
#include "common/scene/tachyon/grammar.h"

namespace fastrt::tachyon {

namespace {

constexpr const char* kTexture = "TEXTURE";

// TEXFUNC 1..6 (Tachyon's procedural textures): CENTER v ROTATE v SCALE v, as the
// scene.textures entry of its kind. `color` is the texture's COLOR, which grit and gradient
// scale; Tachyon reads ROTATE for all six and uses it in none, and CENTER in four.
std::uint32_t read_procedural_texture(Reader& r, long long func, Vec3 color) {
    static constexpr TextureKind kKinds[] = {
        TextureKind::Checker, TextureKind::Grit,     TextureKind::Marble,
        TextureKind::Wood,    TextureKind::Gradient, TextureKind::CylindricalChecker};
    TokenCursor& in = *r.in;
    TextureMap map;
    map.kind = kKinds[static_cast<std::size_t>(func - 1)];
    map.center = in.keyword_point("CENTER", kTexture);
    map.offset = in.keyword_vec3("ROTATE", kTexture);
    map.scale = in.keyword_vec3("SCALE", kTexture);
    // Only grit and gradient read COLOR: the others' blocks intern alike whatever it says.
    if (map.kind == TextureKind::Grit || map.kind == TextureKind::Gradient) map.color = color;
    // Tachyon's marble and grit take the world point, whatever CENTER says.
    if (map.kind == TextureKind::Marble || map.kind == TextureKind::Grit) map.center = DVec3(0.0);
    return r.builder.texture_map(map);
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
    // Tachyon draws the object with its default texture (and says nothing).
    in.warn_once(name.offset, "texture " + std::string(name.text),
                 "unknown texture name '" + shown(name.text) +
                     "': Tachyon's default texture is used (one warning for this name)");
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
    // Tachyon takes any OPACITY. Above 1 a surface is exactly as opaque as at 1 (Tachyon's
    // shaders and shadows test opacity < 1); below 0 Tachyon would pass more than all the
    // light behind, which fastrt does not: 0 (SceneBuilder::material clamps both). A
    // SCALARVOL takes the value as its density.
    tex.opacity = in.number("OPACITY");
    if (tex.opacity < 0.0f && !r.volume_texture) {
        in.warn_once(in.last_offset(), "OPACITY",
                     "OPACITY " + format_float(tex.opacity) +
                         " is below 0: fastrt makes the surface fully transparent (0), where "
                         "Tachyon passes more than all the light behind it");
    }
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
        // Scaled down as a whole, so the hue stays.
        tex.color *= static_cast<float>(kMaxReflectance) / largest;
        in.warn_once(in.last_offset(), "COLOR product",
                     "COLOR times AMBIENT, DIFFUSE or PHONG must be <= " +
                         format_number(kMaxReflectance) + ", got " + format_float(largest) +
                         ": COLOR is scaled down to that (one warning for all textures)");
    }
    in.expect("TEXFUNC", kTexture);
    const auto func = in.integer("TEXFUNC", 0, 10);
    if (func == 10) {
        tex.map = read_volume_texture(r);
    } else if (func >= 1 && func <= 6) {
        tex.map = read_procedural_texture(r, func, tex.color);
    } else if (func >= 7) {
        tex.map = read_image_texture(r, func);
    }
    return tex;
}

namespace {

// An inline TEXTURE body (after the keyword) as its Material: a text met before is not read
// again (InlineTextures, grammar.h).
std::uint32_t read_inline_material(Reader& r) {
    TokenCursor& in = *r.in;
    InlineTextures& memo = r.inline_textures;
    const std::uint32_t group = r.builder.clip_group();
    const bool try_memo = in.range_checks() && !r.volume_texture && memo.worth_trying();
    if (try_memo) {
        for (std::size_t i = 0; i < memo.known.size(); ++i) {
            const InlineTextures::Known& k = memo.known[i];
            if (k.clip_group != group || !in.skip_if_next(k.text)) continue;
            ++memo.hits;
            if (i > 0) std::swap(memo.known[i], memo.known[i - 1]);
            return memo.known[i > 0 ? i - 1 : 0].material;
        }
        ++memo.misses;
    }
    const std::size_t start = in.offset();
    const Texture tex = read_texture_body(r, false);
    const std::uint32_t material = r.builder.material(tex, false, {});
    // TEXFUNC 0 only: the others make texture maps and may read image files.
    if (try_memo && tex.map == kNoTexture) {
        if (memo.known.size() == InlineTextures::kMaxKnown) memo.known.pop_back();
        memo.known.insert(memo.known.begin(), {std::string(in.text_since(start)), material, group});
    }
    return material;
}

}  // namespace

// A named texture names the Material (the first name wins when several textures have the same
// value).
std::uint32_t read_material(Reader& r) {
    const TachyonToken t = r.in->need("TEXTURE or a texture name");
    if (keyword_is(t.text, "TEXTURE")) return read_inline_material(r);
    const TextureRef ref = find_texture(r, t);
    return r.builder.material(ref.texture, false, ref.name);
}

Texture read_texture(Reader& r) {
    return read_texture_ref(r).texture;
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
