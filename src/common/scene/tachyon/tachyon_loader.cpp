// Tachyon's scene grammar, read the way Tachyon's parse.c reads it (keywords case-insensitive,
// whitespace-separated tokens, blocks in a fixed order), mapped onto fastrt's Scene. One
// Parser walks the token stream once; textures become interned Materials, consecutive
// triangles of one material and kind share one Mesh.
#include "common/scene/tachyon/tachyon_loader.h"

#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <unordered_map>
#include <utility>
#include <vector>

#include "common/scene/scene_limits.h"
#include "common/scene/tachyon/tachyon_tokenizer.h"

namespace fastrt {

namespace {

namespace fs = std::filesystem;

constexpr int kMaxSamples = 1024;
constexpr int kMaxTraceDepth = 64;
constexpr int kMaxIncludeDepth = 64;
constexpr long long kMaxWarnings = 20;
constexpr double kPi = 3.14159265358979323846;

// A Tachyon texture as written (before it becomes a Material).
struct Texture {
    float ambient = 0.1f;  // Tachyon's default texture: white, Ka 0.1, Kd 0.9
    float diffuse = 0.9f;
    float specular = 0.0f;
    float opacity = 1.0f;
    float phong = 0.0f;
    float phong_size = 100.0f;
    bool metal = false;
    Vec3 color{1.0f, 1.0f, 1.0f};
};

// A Material by value, for interning (names are not part of the key).
struct MaterialKey {
    std::array<std::uint32_t, 15> bits{};
    bool operator==(const MaterialKey& o) const { return bits == o.bits; }
};

struct MaterialKeyHash {
    std::size_t operator()(const MaterialKey& k) const {
        std::uint64_t h = 1469598103934665603ull;
        for (std::uint32_t b : k.bits) {
            h ^= b;
            h *= 1099511628211ull;
        }
        return static_cast<std::size_t>(h);
    }
};

MaterialKey key_of(const Material& m) {
    const float f[15] = {m.diffuse.x, m.diffuse.y,  m.diffuse.z,  m.ambient.x,  m.ambient.y,
                         m.ambient.z, m.specular.x, m.specular.y, m.specular.z, m.shininess,
                         m.reflect,   m.transmit,   m.ior,        0.0f,         0.0f};
    MaterialKey k;
    std::memcpy(k.bits.data(), f, sizeof f);
    return k;
}

Vec3 normalized(Vec3 v) {
    const glm::dvec3 d(v);
    return Vec3(d / glm::length(d));
}

bool is_zero(Vec3 v) {
    return v.x == 0.0f && v.y == 0.0f && v.z == 0.0f;
}

Vec3 geometric_normal(Vec3 a, Vec3 b, Vec3 c) {
    const glm::dvec3 n = glm::cross(glm::dvec3(b) - glm::dvec3(a), glm::dvec3(c) - glm::dvec3(a));
    const double len = glm::length(n);
    if (!(len > 0.0) || !std::isfinite(len)) return Vec3(0.0f, 0.0f, 1.0f);
    return Vec3(n / len);
}

// A vertex normal as fastrt wants it: unit length, or zero when the file's is unusable (the
// caller then uses the triangle's geometric normal).
Vec3 clean_normal(Vec3 n) {
    const double len = glm::length(glm::dvec3(n));
    if (!(len > 0.0) || !std::isfinite(len)) return Vec3(0.0f);
    return Vec3(glm::dvec3(n) / len);
}

// A token as messages show it: at most 40 bytes, control and non-ASCII bytes as \xNN, so that
// a message stays one printable line whatever the file holds.
std::string shown(std::string_view token) {
    std::string out;
    const std::size_t n = std::min<std::size_t>(token.size(), 40);
    for (std::size_t i = 0; i < n; ++i) {
        const auto c = static_cast<unsigned char>(token[i]);
        if (c >= 0x20 && c < 0x7f) {
            out += static_cast<char>(c);
        } else {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02X", c);
            out += buf;
        }
    }
    if (token.size() > n) out += "...";
    return out;
}

std::string fmt(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

class Parser {
  public:
    Parser(Scene& scene, const SceneLoadOptions& options) : scene_(scene), options_(options) {
        scene_.ambient = Vec3(1.0f);  // Tachyon has no ambient light colour: Ka alone scales it
        scene_.background = Vec3(0.0f);
        scene_.materials.clear();
        // Sphere lights get our soft shadows (--hard-shadows gives Tachyon's point-light look).
        scene_.settings.aa_samples = 1;  // ANTIALIASING 0 unless the camera says otherwise
        default_material_ = intern(Texture{}, false, "default");
    }

    void parse_top(std::string_view text, const std::string& source, const std::string& dir) {
        TachyonTokenizer tok(text, source);
        tz_ = &tok;
        base_dir_ = dir;
        TachyonToken t = tok.next();
        if (!keyword_is(t.text, "BEGIN_SCENE")) {
            if (t.end()) fail(t.offset, "unexpected end of file, expected BEGIN_SCENE");
            fail(t.offset, "expected BEGIN_SCENE, got '" + shown(t.text) + "'");
        }
        t = tok.next();
        if (!keyword_is(t.text, "RESOLUTION")) {
            if (t.end()) fail(t.offset, "unexpected end of file, expected RESOLUTION");
            fail(t.offset, "expected RESOLUTION after BEGIN_SCENE, got '" + shown(t.text) + "'");
        }
        read_resolution();
        if (!parse_objects(true)) {
            fail(tok.offset(), "unexpected end of file, expected END_SCENE");
        }
        finish();
        if (warnings_ > kMaxWarnings && options_.warn) {
            options_.warn(source + ": warning: " + std::to_string(warnings_ - kMaxWarnings) +
                          " more warnings not shown");
        }
    }

  private:
    // ---- errors and warnings ----

    [[noreturn]] void fail(std::size_t offset, const std::string& message) const {
        throw SceneError(tz_->where(offset) + ": " + message);
    }

    // At most kMaxWarnings lines (a VMD file can repeat one problem 100 000 times); the rest
    // are counted and reported in one line at the end.
    void warn(std::size_t offset, const std::string& message) {
        if (++warnings_ > kMaxWarnings || !options_.warn) return;
        options_.warn(tz_->where(offset) + ": warning: " + message);
    }

    // A keyword outside the subset whose grammar is known: an error, or with --lenient a
    // warning (the caller then skips exactly its tokens).
    void unsupported(std::size_t offset, std::string_view keyword, const std::string& why,
                     const char* lenient_does = "skips it") {
        std::string upper(keyword);
        for (char& c : upper) {
            if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
        }
        if (!options_.lenient) {
            fail(offset, "unsupported keyword '" + upper + "' (" + why + "; --lenient " +
                             lenient_does + ")");
        }
        warn(offset, "unsupported keyword '" + upper + "' (" + why + "): " + lenient_does);
    }

    // A degenerate object: an error, or with --lenient a warning and no object (returns false).
    bool degenerate(std::size_t offset, const std::string& message) {
        if (!options_.lenient) fail(offset, message);
        warn(offset, message + "; skipped");
        return false;
    }

    // ---- tokens ----

    TachyonToken need(const char* what1, std::string_view what2 = {}) {
        TachyonToken t = tz_->next();
        if (t.end()) {
            fail(t.offset,
                 "unexpected end of file, expected " + std::string(what1) + std::string(what2));
        }
        return t;
    }

    // The next token must be `keyword` (upper case); `in` names the block for the message.
    std::size_t expect(const char* keyword, const char* in) {
        const TachyonToken t = need(keyword, std::string(" in ") + in);
        if (!keyword_is(t.text, keyword)) {
            fail(t.offset, std::string("expected ") + keyword + " in " + in + ", got '" +
                               shown(t.text) + "'");
        }
        return t.offset;
    }

    float number(const char* after) {
        const TachyonToken t = need("a number after ", after);
        last_offset_ = t.offset;
        const char* first = t.text.data();
        const char* last = first + t.text.size();
        if (first != last && *first == '+') ++first;
        float v = 0.0f;
        auto [ptr, ec] = std::from_chars(first, last, v);
        if (ec == std::errc::result_out_of_range) {
            double d = 0.0;
            auto r = std::from_chars(first, last, d);
            if (r.ptr == last && std::isfinite(d) && std::fabs(d) < 1.0) {
                return static_cast<float>(d);  // underflow: as close to zero as floats get
            }
            fail(t.offset, std::string("number after ") + after +
                               " is too large for single precision, got '" + shown(t.text) + "'");
        }
        if (ec != std::errc() || ptr != last) {
            fail(t.offset,
                 std::string("expected a number after ") + after + ", got '" + shown(t.text) + "'");
        }
        if (!std::isfinite(v)) {
            fail(t.offset, std::string("expected a finite number after ") + after + ", got '" +
                               shown(t.text) + "'");
        }
        return v;
    }

    float number_at_least(const char* after, float lo) {
        const float v = number(after);
        if (skipping_) return v;
        if (v < lo)
            fail(last_offset_, std::string(after) + " must be >= " + fmt(lo) + ", got " + fmt(v));
        return v;
    }

    float number_in(const char* after, float lo, float hi) {
        const float v = number(after);
        if (skipping_) return v;
        if (v < lo || v > hi) {
            fail(last_offset_, std::string(after) + " must be in [" + fmt(lo) + ", " + fmt(hi) +
                                   "], got " + fmt(v));
        }
        return v;
    }

    long long integer(const char* after, long long lo, long long hi) {
        const TachyonToken t = need("an integer after ", after);
        last_offset_ = t.offset;
        const char* first = t.text.data();
        const char* last = first + t.text.size();
        if (first != last && *first == '+') ++first;
        long long v = 0;
        auto [ptr, ec] = std::from_chars(first, last, v);
        if (ec != std::errc() || ptr != last) {
            fail(t.offset, std::string("expected an integer after ") + after + ", got '" +
                               shown(t.text) + "'");
        }
        if (v < lo || v > hi) {
            fail(t.offset, std::string(after) + " must be in [" + std::to_string(lo) + ", " +
                               std::to_string(hi) + "], got " + shown(t.text));
        }
        return v;
    }

    Vec3 vec3(const char* after) {
        const float x = number(after);
        const std::size_t at = last_offset_;
        const float y = number(after);
        const float z = number(after);
        last_offset_ = at;
        return Vec3(x, y, z);
    }

    Vec3 color(const char* after) {
        const Vec3 c = vec3(after);
        if (c.x < 0.0f || c.y < 0.0f || c.z < 0.0f) {
            fail(last_offset_, std::string("colour after ") + after + " must be >= 0, got " +
                                   fmt(c.x) + " " + fmt(c.y) + " " + fmt(c.z));
        }
        return c;
    }

    Vec3 keyword_vec3(const char* keyword, const char* in) {
        expect(keyword, in);
        return vec3(keyword);
    }

    // ---- textures and materials ----

    std::uint32_t intern(const Texture& t, bool vertex_colored, std::string_view name) {
        const Vec3 base = vertex_colored ? Vec3(1.0f) : t.color;
        Material m;
        m.diffuse = t.diffuse * base;
        m.ambient = t.ambient * base;
        m.reflect = t.specular;
        m.transmit = 1.0f - t.opacity;
        m.ior = 1.0f;
        m.specular = t.phong * (t.metal ? base : Vec3(1.0f));
        m.shininess = t.phong > 0.0f ? t.phong_size : 50.0f;
        const MaterialKey key = key_of(m);
        const auto it = materials_.find(key);
        if (it != materials_.end()) return it->second;
        const auto index = static_cast<std::uint32_t>(scene_.materials.size());
        m.name = name.empty() ? "tachyon" + std::to_string(index) : std::string(name);
        scene_.materials.push_back(std::move(m));
        materials_.emplace(key, index);
        return index;
    }

    // AMBIENT a DIFFUSE d SPECULAR s OPACITY o [TRANSMODE m] [OUTLINE o OUTLINE_WIDTH w]
    // [PHONG PLASTIC|METAL p PHONG_SIZE s] then COLOR r g b TEXFUNC n [...], or VCST for the
    // texture of a VCSTRI.
    Texture texture_body(bool vcst) {
        static constexpr const char* kIn = "TEXTURE";
        Texture tex;
        if (vcst && keyword_is(tz_->peek().text, "TEXTURE")) tz_->next();  // optional here
        expect("AMBIENT", kIn);
        tex.ambient = number_at_least("AMBIENT", 0.0f);
        expect("DIFFUSE", kIn);
        tex.diffuse = number_at_least("DIFFUSE", 0.0f);
        expect("SPECULAR", kIn);
        tex.specular = number_in("SPECULAR", 0.0f, 1.0f);
        expect("OPACITY", kIn);
        tex.opacity = number_in("OPACITY", 0.0f, 1.0f);
        const char* next_what = vcst ? "VCST" : "COLOR";
        TachyonToken t = need(next_what, " in TEXTURE");
        if (keyword_is(t.text, "TRANSMODE")) {
            need("a transparency mode after TRANSMODE");  // R3D or other: no effect here
            t = need(next_what, " in TEXTURE");
        }
        if (keyword_is(t.text, "OUTLINE")) {
            number_at_least("OUTLINE", 0.0f);  // VMD's outline shading: not rendered
            expect("OUTLINE_WIDTH", kIn);
            number_at_least("OUTLINE_WIDTH", 0.0f);
            t = need(next_what, " in TEXTURE");
        }
        if (keyword_is(t.text, "PHONG")) {
            const TachyonToken kind = need("PLASTIC or METAL after PHONG");
            if (keyword_is(kind.text, "METAL")) {
                tex.metal = true;
            } else if (!keyword_is(kind.text, "PLASTIC")) {
                fail(kind.offset,
                     "expected PLASTIC or METAL after PHONG, got '" + shown(kind.text) + "'");
            }
            tex.phong = number_at_least("PHONG", 0.0f);
            expect("PHONG_SIZE", kIn);
            tex.phong_size = number_at_least("PHONG_SIZE", 0.0f);
            t = need(next_what, " in TEXTURE");
        }
        if (vcst) {
            if (!keyword_is(t.text, "VCST")) {
                fail(t.offset, "expected VCST in a VCSTRI's TEXTURE, got '" + shown(t.text) + "'");
            }
            return tex;
        }
        if (!keyword_is(t.text, "COLOR")) {
            fail(t.offset, "expected COLOR in TEXTURE, got '" + shown(t.text) + "'");
        }
        tex.color = color("COLOR");
        expect("TEXFUNC", kIn);
        const auto func = integer("TEXFUNC", 0, 10);
        if (func != 0) {
            const std::size_t at = last_offset_;
            static const char* const kNames[] = {"",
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
            if (!options_.lenient) {
                fail(at, "unsupported TEXFUNC " + std::to_string(func) + " (" + kNames[func] +
                             " texture; only TEXFUNC 0 is in the subset; --lenient uses the "
                             "plain COLOR)");
            }
            warn(at, "TEXFUNC " + std::to_string(func) + " (" + kNames[func] +
                         " texture) replaced by its plain COLOR");
            if (func >= 7) need("an image name after TEXFUNC");
            keyword_vec3("CENTER", kIn);
            keyword_vec3("ROTATE", kIn);
            keyword_vec3("SCALE", kIn);
            if (func >= 9) {
                keyword_vec3("UAXIS", kIn);
                keyword_vec3("VAXIS", kIn);
            }
            if (func == 10) keyword_vec3("WAXIS", kIn);
        }
        return tex;
    }

    // "TEXTURE body" or a texture name (case-sensitive).
    Texture texture_ref() {
        const TachyonToken t = need("TEXTURE or a texture name");
        ref_name_ = {};
        if (keyword_is(t.text, "TEXTURE")) return texture_body(false);
        const auto it = textures_.find(std::string(t.text));
        if (it != textures_.end()) {
            ref_name_ = it->first;  // map keys stay put
            return it->second;
        }
        if (!options_.lenient) fail(t.offset, "unknown texture name '" + shown(t.text) + "'");
        warn(t.offset,
             "unknown texture name '" + shown(t.text) + "', using Tachyon's default texture");
        return Texture{};
    }

    // The material of a texture reference; a named texture names the Material (the first name
    // wins when several textures have the same value).
    std::uint32_t material_ref() {
        const Texture tex = texture_ref();
        return intern(tex, false, ref_name_);
    }

    // ---- meshes ----

    // The mesh that collects triangles of this material and kind.
    std::size_t batch(std::uint32_t material, bool normals, bool colors) {
        const std::uint64_t key =
            (std::uint64_t{material} << 2) | (normals ? 2u : 0u) | (colors ? 1u : 0u);
        const auto it = batches_.find(key);
        if (it != batches_.end()) return it->second;
        Mesh m;
        m.material = material;
        scene_.meshes.push_back(std::move(m));
        const std::size_t index = scene_.meshes.size() - 1;
        batches_.emplace(key, index);
        return index;
    }

    void add_triangle(std::uint32_t material, const Vec3 (&v)[3], const Vec3* n, const Vec3* c) {
        Mesh& mesh = scene_.meshes[batch(material, n != nullptr, c != nullptr)];
        const auto base = static_cast<std::uint32_t>(mesh.positions.size());
        const Vec3 g = n ? geometric_normal(v[0], v[1], v[2]) : Vec3(0.0f);
        for (int i = 0; i < 3; ++i) {
            mesh.positions.push_back(v[i]);
            if (n) {
                const Vec3 clean = clean_normal(n[i]);
                mesh.normals.push_back(is_zero(clean) ? g : clean);
            }
            if (c) mesh.colors.push_back(c[i]);
        }
        mesh.triangles.emplace_back(base, base + 1, base + 2);
    }

    // ---- blocks ----

    void read_resolution() {
        const auto w = integer("RESOLUTION", 1, kMaxImageSide);
        const std::size_t at = last_offset_;
        const auto h = integer("RESOLUTION", 1, kMaxImageSide);
        if (w * h > kMaxImagePixels) {
            fail(at, "RESOLUTION " + std::to_string(w) + " x " + std::to_string(h) +
                         " is too large (at most " + std::to_string(kMaxImagePixels) + " pixels)");
        }
        scene_.width = static_cast<int>(w);
        scene_.height = static_cast<int>(h);
    }

    void read_camera() {
        static constexpr const char* kIn = "CAMERA";
        while (true) {
            const TachyonToken t = need("END_CAMERA");
            if (keyword_is(t.text, "END_CAMERA")) return;
            if (keyword_is(t.text, "PROJECTION")) {
                const TachyonToken p = need("a projection after PROJECTION");
                if (keyword_is(p.text, "PERSPECTIVE")) {
                    scene_.camera.projection = Projection::Perspective;
                } else if (keyword_is(p.text, "ORTHOGRAPHIC")) {
                    scene_.camera.projection = Projection::Orthographic;
                } else if (keyword_is(p.text, "PERSPECTIVE_DOF")) {
                    unsupported(p.offset, p.text, "depth of field is outside the subset",
                                "renders it as PERSPECTIVE");
                    scene_.camera.projection = Projection::Perspective;
                    expect("FOCALLENGTH", kIn);
                    number("FOCALLENGTH");
                    expect("APERTURE", kIn);
                    number("APERTURE");
                } else if (keyword_is(p.text, "FISHEYE")) {
                    unsupported(p.offset, p.text, "fisheye projection is outside the subset",
                                "renders it as PERSPECTIVE");
                    scene_.camera.projection = Projection::Perspective;
                } else {
                    fail(p.offset, "unknown projection '" + shown(p.text) +
                                       "' (PERSPECTIVE, ORTHOGRAPHIC, PERSPECTIVE_DOF, FISHEYE)");
                }
            } else if (keyword_is(t.text, "ZOOM")) {
                zoom_ = number("ZOOM");
                if (!(zoom_ > 0.0f)) fail(last_offset_, "ZOOM must be > 0, got " + fmt(zoom_));
            } else if (keyword_is(t.text, "ASPECTRATIO")) {
                aspect_ = number("ASPECTRATIO");
                if (!(aspect_ > 0.0f))
                    fail(last_offset_, "ASPECTRATIO must be > 0, got " + fmt(aspect_));
            } else if (keyword_is(t.text, "ANTIALIASING")) {
                const auto n = integer("ANTIALIASING", 0, kMaxSamples - 1);
                scene_.settings.aa_samples = static_cast<int>(n) + 1;
            } else if (keyword_is(t.text, "RAYDEPTH")) {
                const auto n = integer("RAYDEPTH", 1, kMaxTraceDepth + 1);
                scene_.settings.max_depth = static_cast<int>(n) - 1;
            } else if (keyword_is(t.text, "CENTER")) {
                center_ = vec3("CENTER");
            } else if (keyword_is(t.text, "VIEWDIR")) {
                view_ = vec3("VIEWDIR");
                view_offset_ = last_offset_;
                have_view_offset_ = true;
            } else if (keyword_is(t.text, "UPDIR")) {
                up_ = vec3("UPDIR");
                up_offset_ = last_offset_;
                have_up_offset_ = true;
            } else if (keyword_is(t.text, "FRUSTUM")) {
                const float l = number("FRUSTUM");
                const std::size_t at = last_offset_;
                const float r = number("FRUSTUM");
                const float b = number("FRUSTUM");
                const float tp = number("FRUSTUM");
                if (!(l < r) || !(b < tp)) {
                    fail(at, "FRUSTUM needs left < right and bottom < top, got " + fmt(l) + " " +
                                 fmt(r) + " " + fmt(b) + " " + fmt(tp));
                }
                frustum_ = {l, r, b, tp};
                have_frustum_ = true;
            } else {
                fail(t.offset, "unknown keyword '" + shown(t.text) + "' in CAMERA");
            }
        }
    }

    // ATTENUATION CONSTANT c LINEAR l QUADRATIC q, already past ATTENUATION.
    Vec3 read_attenuation(const char* in) {
        expect("CONSTANT", in);
        const float c = number_at_least("CONSTANT", 0.0f);
        const std::size_t at = last_offset_;
        expect("LINEAR", in);
        const float l = number_at_least("LINEAR", 0.0f);
        expect("QUADRATIC", in);
        const float q = number_at_least("QUADRATIC", 0.0f);
        if (c == 0.0f && l == 0.0f && q == 0.0f) {
            fail(at, "ATTENUATION must not be all zero");
        }
        return Vec3(c, l, q);
    }

    // [ATTENUATION ...] COLOR r g b, the end of LIGHT and SPOTLIGHT.
    void read_light_tail(Light& light, const char* in) {
        TachyonToken t = need("COLOR or ATTENUATION", std::string(" in ") + in);
        if (keyword_is(t.text, "ATTENUATION")) {
            light.attenuation = read_attenuation(in);
            t = need("COLOR", std::string(" in ") + in);
        }
        if (!keyword_is(t.text, "COLOR")) {
            fail(t.offset, std::string("expected COLOR or ATTENUATION in ") + in + ", got '" +
                               shown(t.text) + "'");
        }
        light.color = color("COLOR");
    }

    void read_light(bool spot) {
        const char* in = spot ? "SPOTLIGHT" : "LIGHT";
        Light light;
        light.position = keyword_vec3("CENTER", in);
        expect("RAD", in);
        light.radius = number_at_least("RAD", 0.0f);
        light.type = light.radius > 0.0f ? LightType::Sphere : LightType::Point;
        if (spot) {
            expect("DIRECTION", in);
            const Vec3 d = vec3("DIRECTION");
            const std::size_t at = last_offset_;
            if (is_zero(d)) fail(at, "DIRECTION must be non-zero");
            light.direction = normalized(d);
            expect("FALLOFF_START", in);
            const float start = number_in("FALLOFF_START", 0.0f, 180.0f);
            expect("FALLOFF_END", in);
            const float end = number_in("FALLOFF_END", 0.0f, 180.0f);
            if (start > end) {
                fail(last_offset_,
                     "FALLOFF_END must be >= FALLOFF_START, got " + fmt(end) + " < " + fmt(start));
            }
            light.spot_falloff_start_deg = start;
            light.spot_falloff_end_deg = end;
        }
        read_light_tail(light, in);
        scene_.lights.push_back(light);
    }

    void read_directional_light() {
        Light light;
        light.type = LightType::Directional;
        expect("DIRECTION", "DIRECTIONAL_LIGHT");
        const Vec3 d = vec3("DIRECTION");
        if (is_zero(d)) fail(last_offset_, "DIRECTION must be non-zero");
        light.direction = normalized(d);  // Tachyon's DIRECTION is the way the light travels
        expect("COLOR", "DIRECTIONAL_LIGHT");
        light.color = color("COLOR");
        scene_.lights.push_back(light);
    }

    void read_background_gradient() {
        static constexpr const char* kIn = "BACKGROUND_GRADIENT";
        BackgroundGradient& g = scene_.background_gradient;
        const TachyonToken t = need("SKY_SPHERE or SKY_ORTHO_PLANE");
        if (keyword_is(t.text, "SKY_SPHERE")) {
            g.mode = BackgroundMode::SkySphere;
        } else if (keyword_is(t.text, "SKY_ORTHO_PLANE")) {
            g.mode = BackgroundMode::SkyOrthoPlane;
        } else {
            fail(t.offset,
                 "expected SKY_SPHERE or SKY_ORTHO_PLANE after BACKGROUND_GRADIENT, got '" +
                     shown(t.text) + "'");
        }
        g.up = keyword_vec3("UPDIR", kIn);
        if (is_zero(g.up)) fail(last_offset_, "BACKGROUND_GRADIENT UPDIR must be non-zero");
        expect("TOPVAL", kIn);
        g.top_value = number("TOPVAL");
        expect("BOTTOMVAL", kIn);
        g.bottom_value = number("BOTTOMVAL");
        if (g.top_value == g.bottom_value) {
            fail(last_offset_, "BOTTOMVAL must differ from TOPVAL, both are " + fmt(g.top_value));
        }
        expect("TOPCOLOR", kIn);
        g.top_color = color("TOPCOLOR");
        expect("BOTTOMCOLOR", kIn);
        g.bottom_color = color("BOTTOMCOLOR");
    }

    void read_fog() {
        static constexpr const char* kIn = "FOG";
        Fog& fog = scene_.fog;
        const bool planar = fog.planar;
        const TachyonToken t = need("LINEAR, EXP, EXP2 or OFF after FOG");
        if (keyword_is(t.text, "LINEAR")) {
            fog.mode = FogMode::Linear;
        } else if (keyword_is(t.text, "EXP")) {
            fog.mode = FogMode::Exp;
        } else if (keyword_is(t.text, "EXP2")) {
            fog.mode = FogMode::Exp2;
        } else if (keyword_is(t.text, "OFF")) {
            fog.mode = FogMode::None;
        } else {
            fail(t.offset,
                 "expected LINEAR, EXP, EXP2 or OFF after FOG, got '" + shown(t.text) + "'");
        }
        expect("START", kIn);
        fog.start = number("START");
        expect("END", kIn);
        fog.end = number("END");
        if (fog.mode == FogMode::Linear && !(fog.end != fog.start)) {
            fail(last_offset_, "FOG LINEAR needs END != START, both are " + fmt(fog.start));
        }
        expect("DENSITY", kIn);
        fog.density = number_at_least("DENSITY", 0.0f);
        expect("COLOR", kIn);
        fog.color = color("COLOR");
        fog.planar = planar;
    }

    void read_shader_mode() {
        static constexpr const char* kIn = "SHADER_MODE";
        const TachyonToken q = need("FULL, MEDIUM, LOW or LOWEST after SHADER_MODE");
        if (!keyword_is(q.text, "FULL") && !keyword_is(q.text, "MEDIUM") &&
            !keyword_is(q.text, "LOW") && !keyword_is(q.text, "LOWEST")) {
            fail(q.offset, "expected FULL, MEDIUM, LOW or LOWEST after SHADER_MODE, got '" +
                               shown(q.text) + "'");
        }
        while (true) {
            const TachyonToken t = need("END_SHADER_MODE");
            if (keyword_is(t.text, "END_SHADER_MODE")) return;
            if (keyword_is(t.text, "SHADOW_FILTER_ON") || keyword_is(t.text, "SHADOW_FILTER_OFF") ||
                keyword_is(t.text, "TRANS_ORIG") || keyword_is(t.text, "TRANS_RASTER3D") ||
                keyword_is(t.text, "TRANS_VMD")) {
                continue;  // transparency and shadow-filter modes: fastrt has one look
            }
            if (keyword_is(t.text, "TRANS_MAX_SURFACES")) {
                integer("TRANS_MAX_SURFACES", 0, 1LL << 30);
            } else if (keyword_is(t.text, "FOG_VMD")) {
                scene_.fog.planar = true;
            } else if (keyword_is(t.text, "AMBIENT_OCCLUSION")) {
                AmbientOcclusion& ao = scene_.ambient_occlusion;
                expect("AMBIENT_COLOR", "AMBIENT_OCCLUSION");
                ao.color = color("AMBIENT_COLOR");
                expect("RESCALE_DIRECT", "AMBIENT_OCCLUSION");
                ao.rescale_direct = number_at_least("RESCALE_DIRECT", 0.0f);
                expect("SAMPLES", "AMBIENT_OCCLUSION");
                ao.samples = static_cast<int>(integer("SAMPLES", 0, kMaxSamples));
            } else {
                fail(t.offset, "unknown keyword '" + shown(t.text) + "' in " + kIn);
            }
        }
    }

    void read_sphere() {
        Sphere s;
        s.center = keyword_vec3("CENTER", "SPHERE");
        expect("RAD", "SPHERE");
        s.radius = number("RAD");
        const std::size_t at = last_offset_;
        s.material = material_ref();
        if (!(s.radius > 0.0f) && !degenerate(at, "SPHERE RAD must be > 0, got " + fmt(s.radius)))
            return;
        scene_.spheres.push_back(s);
    }

    void read_plane() {
        Plane p;
        p.point = keyword_vec3("CENTER", "PLANE");
        const Vec3 n = keyword_vec3("NORMAL", "PLANE");
        const std::size_t at = last_offset_;
        p.material = material_ref();
        if (is_zero(n) && !degenerate(at, "PLANE NORMAL must be non-zero")) return;
        p.normal = normalized(n);
        scene_.planes.push_back(p);
    }

    void read_ring() {
        static constexpr const char* kIn = "RING";
        Ring r;
        r.center = keyword_vec3("CENTER", kIn);
        const Vec3 n = keyword_vec3("NORMAL", kIn);
        const std::size_t normal_at = last_offset_;
        expect("INNER", kIn);
        r.inner = number("INNER");
        const std::size_t inner_at = last_offset_;
        expect("OUTER", kIn);
        r.outer = number("OUTER");
        r.material = material_ref();
        if (is_zero(n) && !degenerate(normal_at, "RING NORMAL must be non-zero")) return;
        if (!(r.inner >= 0.0f && r.inner < r.outer) &&
            !degenerate(inner_at, "RING needs 0 <= INNER < OUTER, got " + fmt(r.inner) + " and " +
                                      fmt(r.outer))) {
            return;
        }
        r.normal = normalized(n);
        scene_.rings.push_back(r);
    }

    void read_cylinder() {
        InfiniteCylinder c;
        c.point = keyword_vec3("CENTER", "CYLINDER");
        const Vec3 axis = keyword_vec3("AXIS", "CYLINDER");
        const std::size_t axis_at = last_offset_;
        expect("RAD", "CYLINDER");
        c.radius = number("RAD");
        const std::size_t rad_at = last_offset_;
        c.material = material_ref();
        if (is_zero(axis) && !degenerate(axis_at, "CYLINDER AXIS must be non-zero")) return;
        if (!(c.radius > 0.0f) &&
            !degenerate(rad_at, "CYLINDER RAD must be > 0, got " + fmt(c.radius))) {
            return;
        }
        c.axis = normalized(axis);
        scene_.infinite_cylinders.push_back(c);
    }

    void read_fcylinder() {
        Cylinder c;
        c.base = keyword_vec3("BASE", "FCYLINDER");
        const Vec3 apex = keyword_vec3("APEX", "FCYLINDER");
        const std::size_t apex_at = last_offset_;
        expect("RAD", "FCYLINDER");
        c.radius = number("RAD");
        const std::size_t rad_at = last_offset_;
        c.material = material_ref();
        c.axis = apex - c.base;
        if (is_zero(c.axis) && !degenerate(apex_at, "FCYLINDER APEX must differ from BASE")) return;
        if (!(c.radius > 0.0f) &&
            !degenerate(rad_at, "FCYLINDER RAD must be > 0, got " + fmt(c.radius))) {
            return;
        }
        scene_.cylinders.push_back(c);
    }

    // As Tachyon's rt_polycylinder: a sphere at every point, an open cylinder between each two.
    void read_polycylinder() {
        expect("POINTS", "POLYCYLINDER");
        const auto n = integer("POINTS", 0, 1LL << 28);
        std::vector<Vec3> points;
        points.reserve(static_cast<std::size_t>(std::min<long long>(n, 1 << 16)));
        for (long long i = 0; i < n; ++i) points.push_back(vec3("POINTS"));
        expect("RAD", "POLYCYLINDER");
        const float radius = number("RAD");
        const std::size_t rad_at = last_offset_;
        const std::uint32_t material = material_ref();
        if (!(radius > 0.0f) &&
            !degenerate(rad_at, "POLYCYLINDER RAD must be > 0, got " + fmt(radius))) {
            return;
        }
        for (std::size_t i = 0; i < points.size(); ++i) {
            scene_.spheres.push_back({points[i], radius, material});
            if (i > 0 && !(points[i] == points[i - 1])) {
                scene_.cylinders.push_back(
                    {points[i - 1], points[i] - points[i - 1], radius, material});
            }
        }
    }

    // An axis-aligned box as 12 flat triangles, wound outwards.
    void read_box() {
        const Vec3 a = keyword_vec3("MIN", "BOX");
        const Vec3 b = keyword_vec3("MAX", "BOX");
        const std::uint32_t material = material_ref();
        const Vec3 lo = glm::min(a, b);
        const Vec3 hi = glm::max(a, b);
        Mesh& mesh = scene_.meshes[batch(material, false, false)];
        const auto base = static_cast<std::uint32_t>(mesh.positions.size());
        for (int i = 0; i < 8; ++i) {
            mesh.positions.emplace_back(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y,
                                        i & 4 ? hi.z : lo.z);
        }
        // Corner i has x from bit 0, y from bit 1, z from bit 2.
        static constexpr std::uint32_t kFaces[6][4] = {
            {0, 4, 6, 2}, {1, 3, 7, 5},  // -x, +x
            {0, 1, 5, 4}, {2, 6, 7, 3},  // -y, +y
            {0, 2, 3, 1}, {4, 5, 7, 6},  // -z, +z
        };
        for (const auto& f : kFaces) {
            mesh.triangles.emplace_back(base + f[0], base + f[1], base + f[2]);
            mesh.triangles.emplace_back(base + f[0], base + f[2], base + f[3]);
        }
    }

    void read_triangle(int kind) {  // 0 TRI, 1 STRI, 2 VCSTRI
        static const char* const kNames[] = {"TRI", "STRI", "VCSTRI"};
        const char* in = kNames[kind];
        Vec3 v[3];
        Vec3 n[3];
        Vec3 c[3];
        v[0] = keyword_vec3("V0", in);
        v[1] = keyword_vec3("V1", in);
        v[2] = keyword_vec3("V2", in);
        if (kind >= 1) {
            n[0] = keyword_vec3("N0", in);
            n[1] = keyword_vec3("N1", in);
            n[2] = keyword_vec3("N2", in);
        }
        if (kind == 2) {
            static const char* const kC[] = {"C0", "C1", "C2"};
            for (int i = 0; i < 3; ++i) {
                expect(kC[i], in);
                c[i] = color(kC[i]);
            }
            const std::uint32_t material = intern(texture_body(true), true, {});
            add_triangle(material, v, n, c);
            return;
        }
        const std::uint32_t material = material_ref();
        add_triangle(material, v, kind == 1 ? n : nullptr, nullptr);
    }

    // Reads count*3 numbers into `out`.
    void read_vec3_array(std::vector<Vec3>& out, long long count, const char* after) {
        const std::size_t remaining = text_size_ > tz_->offset() ? text_size_ - tz_->offset() : 0;
        out.clear();
        out.reserve(static_cast<std::size_t>(
            std::min<long long>(count, static_cast<long long>(remaining / 6 + 1))));
        for (long long i = 0; i < count; ++i) out.push_back(vec3(after));
    }

    void read_vertex_array() {
        static constexpr const char* kIn = "VERTEXARRAY";
        expect("NUMVERTS", kIn);
        const auto count = integer("NUMVERTS", 0, 1LL << 31);
        std::vector<Vec3> positions;
        std::vector<Vec3> normals;
        std::vector<Vec3> colors;
        expect("COORDS", kIn);
        read_vec3_array(positions, count, "COORDS");
        expect("NORMALS", kIn);
        read_vec3_array(normals, count, "NORMALS");
        for (Vec3& nrm : normals) nrm = clean_normal(nrm);
        bool have_colors = false;
        Texture tex;  // Tachyon's default texture until a TEXTURE block
        // Where this array's vertices start in each mesh they were copied into.
        std::unordered_map<std::size_t, std::uint32_t> copied;
        while (true) {
            const TachyonToken t = need("END_VERTEXARRAY");
            if (keyword_is(t.text, "END_VERTEXARRAY")) break;
            if (keyword_is(t.text, "COLORS")) {
                read_vec3_array(colors, count, "COLORS");
                for (const Vec3& c : colors) {
                    if (c.x < 0.0f || c.y < 0.0f || c.z < 0.0f)
                        fail(t.offset, "COLORS must be >= 0");
                }
                have_colors = true;
                copied.clear();
            } else if (keyword_is(t.text, "TEXTURE")) {
                tex = texture_body(false);
            } else if (keyword_is(t.text, "TRIMESH") || keyword_is(t.text, "TRISTRIP")) {
                const bool strip = keyword_is(t.text, "TRISTRIP");
                const char* what = strip ? "TRISTRIP" : "TRIMESH";
                const auto n = integer(what, 0, 1LL << 31);
                const std::uint32_t material = intern(tex, have_colors, {});
                const std::size_t mi = batch(material, true, have_colors);
                std::uint32_t base = 0;
                const auto it = copied.find(mi);
                if (it != copied.end()) {
                    base = it->second;
                } else {
                    Mesh& mesh = scene_.meshes[mi];
                    base = static_cast<std::uint32_t>(mesh.positions.size());
                    mesh.positions.insert(mesh.positions.end(), positions.begin(), positions.end());
                    mesh.normals.insert(mesh.normals.end(), normals.begin(), normals.end());
                    if (have_colors) {
                        mesh.colors.insert(mesh.colors.end(), colors.begin(), colors.end());
                    }
                    copied.emplace(mi, base);
                }
                Mesh& mesh = scene_.meshes[mi];
                auto index = [&]() -> std::uint32_t {
                    const long long i = integer(what, 0, 1LL << 31);
                    if (i >= count) {
                        fail(last_offset_, std::string(what) + " index " + std::to_string(i) +
                                               " out of range; the array has " +
                                               std::to_string(count) + " vertices");
                    }
                    return static_cast<std::uint32_t>(i);
                };
                auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
                    a += base;
                    b += base;
                    c += base;
                    const Vec3 g =
                        geometric_normal(mesh.positions[a], mesh.positions[b], mesh.positions[c]);
                    for (std::uint32_t k : {a, b, c}) {
                        if (is_zero(mesh.normals[k])) mesh.normals[k] = g;
                    }
                    mesh.triangles.emplace_back(a, b, c);
                };
                if (!strip) {
                    for (long long f = 0; f < n; ++f) {
                        const std::uint32_t a = index();
                        const std::uint32_t b = index();
                        const std::uint32_t c = index();
                        add(a, b, c);
                    }
                } else {
                    // Winding as Tachyon: v0 v1 v2, then v2 v1 v3, v2 v3 v4, ...
                    std::uint32_t prev2 = 0;
                    std::uint32_t prev1 = 0;
                    for (long long k = 0; k < n; ++k) {
                        const std::uint32_t v = index();
                        if (k >= 2) {
                            if ((k - 2) % 2 == 0) {
                                add(prev2, prev1, v);
                            } else {
                                add(prev1, prev2, v);
                            }
                        }
                        prev2 = prev1;
                        prev1 = v;
                    }
                }
            } else {
                fail(t.offset, "unknown keyword '" + shown(t.text) + "' in VERTEXARRAY");
            }
        }
        // Normals no triangle fixed stay usable.
        for (const auto& [mi, base] : copied) {
            Mesh& mesh = scene_.meshes[mi];
            for (std::size_t k = base; k < base + positions.size(); ++k) {
                if (is_zero(mesh.normals[k])) mesh.normals[k] = Vec3(0.0f, 0.0f, 1.0f);
            }
        }
    }

    void read_texdef() {
        const TachyonToken name = need("a texture name after TEXDEF");
        Texture tex = texture_body(false);
        // Tachyon keeps the first definition of a name and silently ignores later ones (its
        // lattice.dat example relies on it: its generator cut names to six characters).
        if (!textures_.emplace(std::string(name.text), tex).second) {
            warn(name.offset,
                 "texture '" + shown(name.text) +
                     "' is defined again; the first definition is kept, as Tachyon does");
        }
    }

    void read_texalias() {
        const TachyonToken name = need("a texture name after TEXALIAS");
        const TachyonToken old = need("a texture name after TEXALIAS ", name.text);
        const auto it = textures_.find(std::string(old.text));
        Texture tex;
        if (it != textures_.end()) {
            tex = it->second;
        } else if (!options_.lenient) {
            fail(old.offset, "unknown texture name '" + shown(old.text) + "'");
        } else {
            warn(old.offset,
                 "unknown texture name '" + shown(old.text) + "', using Tachyon's default texture");
        }
        if (!textures_.emplace(std::string(name.text), tex).second) {
            warn(name.offset,
                 "texture '" + shown(name.text) +
                     "' is defined again; the first definition is kept, as Tachyon does");
        }
    }

    void read_include() {
        const TachyonToken name = need("a file name after INCLUDE");
        fs::path path(std::string(name.text));
        if (path.is_relative() && !base_dir_.empty()) path = fs::path(base_dir_) / path;
        const std::string file = path.string();
        std::error_code ec;
        const fs::path canonical = fs::weakly_canonical(path, ec);
        const std::string key = ec ? file : canonical.string();
        for (const std::string& open : include_stack_) {
            if (open == key) {
                fail(name.offset,
                     "include cycle: '" + shown(name.text) + "' is already being read");
            }
        }
        if (include_stack_.size() >= static_cast<std::size_t>(kMaxIncludeDepth)) {
            fail(name.offset, "INCLUDE nested deeper than " + std::to_string(kMaxIncludeDepth));
        }
        std::string text;
        try {
            text = read_scene_text(file, "");
        } catch (const SceneError& e) {
            fail(name.offset, "INCLUDE '" + shown(name.text) + "': " + e.what());
        }
        TachyonTokenizer* const outer = tz_;
        const std::string outer_dir = base_dir_;
        const std::size_t outer_size = text_size_;
        TachyonTokenizer inner(text, file);
        tz_ = &inner;
        text_size_ = text.size();
        base_dir_ = path.parent_path().string();
        include_stack_.push_back(key);
        parse_objects(false);
        include_stack_.pop_back();
        tz_ = outer;
        base_dir_ = outer_dir;
        text_size_ = outer_size;
    }

    // Unsupported objects with a known grammar, skipped exactly with --lenient.
    void skip_scalarvol(const TachyonToken& t) {
        unsupported(t.offset, t.text, "volume rendering is outside the subset");
        keyword_vec3("MIN", "SCALARVOL");
        keyword_vec3("MAX", "SCALARVOL");
        expect("DIM", "SCALARVOL");
        for (int i = 0; i < 3; ++i) integer("DIM", 0, 1LL << 31);
        expect("FILE", "SCALARVOL");
        need("a file name after FILE");
        skip_texture_ref();
    }

    void skip_texture_ref() {
        skipping_ = true;
        texture_ref();
        skipping_ = false;
    }

    void skip_imagedef(const TachyonToken& t) {
        unsupported(t.offset, t.text, "image textures are outside the subset");
        need("a texture name after IMAGEDEF");
        expect("FORMAT", "IMAGEDEF");
        expect("RGB24", "IMAGEDEF");
        expect("RESOLUTION", "IMAGEDEF");
        long long pixels = 1;
        for (int i = 0; i < 3; ++i) {
            pixels *= integer("RESOLUTION", 0, 1 << 16);
            if (pixels > (1LL << 32)) fail(last_offset_, "IMAGEDEF RESOLUTION is too large");
        }
        expect("ENCODING", "IMAGEDEF");
        expect("HEX", "IMAGEDEF");
        for (long long i = 0; i < pixels; ++i) need("a hexadecimal colour in IMAGEDEF");
    }

    void skip_scape(const TachyonToken& t) {
        unsupported(t.offset, t.text, "height-field landscapes are outside the subset");
        expect("RES", "SCAPE");
        integer("RES", 0, 1LL << 31);
        integer("RES", 0, 1LL << 31);
        expect("SCALE", "SCAPE");
        number("SCALE");
        number("SCALE");
        keyword_vec3("CENTER", "SCAPE");
        skip_texture_ref();
    }

    void skip_tpolyfile(const TachyonToken& t) {
        unsupported(t.offset, t.text, "external polygon files are outside the subset");
        keyword_vec3("SCALE", "TPOLYFILE");
        keyword_vec3("ROT", "TPOLYFILE");
        keyword_vec3("CENTER", "TPOLYFILE");
        expect("FILE", "TPOLYFILE");
        need("a file name after FILE");
        skip_texture_ref();
    }

    void skip_clipgroup(const TachyonToken& t) {
        unsupported(t.offset, t.text, "clip planes are outside the subset",
                    "skips it and leaves the group's objects unclipped");
        expect("NUMPLANES", "START_CLIPGROUP");
        const auto n = integer("NUMPLANES", 0, 1LL << 20);
        for (long long i = 0; i < 4 * n; ++i) number("NUMPLANES");
    }

    void skip_sky_light(const TachyonToken& t) {
        (void)t;
        // SKY_LIGHT is Tachyon's other spelling of ambient occlusion.
        AmbientOcclusion& ao = scene_.ambient_occlusion;
        expect("NUMSAMPLES", "SKY_LIGHT");
        ao.samples = static_cast<int>(integer("NUMSAMPLES", 0, kMaxSamples));
        expect("COLOR", "SKY_LIGHT");
        ao.color = color("COLOR");
    }

    // Objects until END_SCENE (true) or the end of the input (false).
    bool parse_objects(bool top) {
        while (true) {
            const TachyonToken t = tz_->next();
            if (t.end()) return false;
            const std::string_view k = t.text;
            if (keyword_is(k, "SPHERE")) {
                read_sphere();
            } else if (keyword_is(k, "TRI")) {
                read_triangle(0);
            } else if (keyword_is(k, "STRI")) {
                read_triangle(1);
            } else if (keyword_is(k, "VCSTRI")) {
                read_triangle(2);
            } else if (keyword_is(k, "FCYLINDER")) {
                read_fcylinder();
            } else if (keyword_is(k, "TEXDEF")) {
                read_texdef();
            } else if (keyword_is(k, "TEXALIAS")) {
                read_texalias();
            } else if (keyword_is(k, "VERTEXARRAY")) {
                read_vertex_array();
            } else if (keyword_is(k, "CYLINDER")) {
                read_cylinder();
            } else if (keyword_is(k, "POLYCYLINDER")) {
                read_polycylinder();
            } else if (keyword_is(k, "RING")) {
                read_ring();
            } else if (keyword_is(k, "PLANE")) {
                read_plane();
            } else if (keyword_is(k, "BOX")) {
                read_box();
            } else if (keyword_is(k, "LIGHT")) {
                read_light(false);
            } else if (keyword_is(k, "SPOTLIGHT")) {
                read_light(true);
            } else if (keyword_is(k, "DIRECTIONAL_LIGHT")) {
                read_directional_light();
            } else if (keyword_is(k, "CAMERA")) {
                read_camera();
            } else if (keyword_is(k, "RESOLUTION")) {
                read_resolution();
            } else if (keyword_is(k, "BACKGROUND")) {
                scene_.background = color("BACKGROUND");
            } else if (keyword_is(k, "BACKGROUND_GRADIENT")) {
                read_background_gradient();
            } else if (keyword_is(k, "FOG")) {
                read_fog();
            } else if (keyword_is(k, "SHADER_MODE")) {
                read_shader_mode();
            } else if (keyword_is(k, "SKY_LIGHT")) {
                skip_sky_light(t);
            } else if (keyword_is(k, "INCLUDE")) {
                read_include();
            } else if (keyword_is(k, "END_SCENE")) {
                return true;
            } else if (keyword_is(k, "SCALARVOL")) {
                skip_scalarvol(t);
            } else if (keyword_is(k, "IMAGEDEF")) {
                skip_imagedef(t);
            } else if (keyword_is(k, "SCAPE")) {
                skip_scape(t);
            } else if (keyword_is(k, "TPOLYFILE")) {
                skip_tpolyfile(t);
            } else if (keyword_is(k, "START_CLIPGROUP")) {
                skip_clipgroup(t);
            } else if (keyword_is(k, "END_CLIPGROUP")) {
                if (!options_.lenient) {
                    fail(t.offset,
                         "unsupported keyword 'END_CLIPGROUP' (clip planes are outside the "
                         "subset; --lenient skips it)");
                }
            } else if (keyword_is(k, "MGFFILE")) {
                unsupported(t.offset, k, "MGF files are outside the subset");
                need("a file name after MGFFILE");
            } else if (keyword_is(k, "BEGIN_SCENE")) {
                fail(t.offset, top ? "BEGIN_SCENE twice" : "BEGIN_SCENE in an included file");
            } else {
                fail(t.offset, "unknown keyword '" + std::string(k) + "'");
            }
        }
    }

    // The camera from ZOOM/ASPECTRATIO/FRUSTUM, as Tachyon's camera_init computes its window:
    // width (w/h)/ASPECTRATIO/ZOOM and height 1/ZOOM, centred, at distance 1 in front of the
    // eye (perspective) or in world units around the eye (orthographic).
    void finish() {
        Camera& cam = scene_.camera;
        const std::size_t view_at = have_view_offset_ ? view_offset_ : 0;
        const std::size_t up_at = have_up_offset_ ? up_offset_ : 0;
        if (is_zero(view_)) fail(view_at, "CAMERA VIEWDIR must be non-zero");
        if (is_zero(up_)) fail(up_at, "CAMERA UPDIR must be non-zero");
        const glm::dvec3 v = glm::normalize(glm::dvec3(view_));
        const glm::dvec3 u = glm::normalize(glm::dvec3(up_));
        if (glm::length(glm::cross(u, v)) < 1e-6) {
            fail(up_at, "CAMERA UPDIR must not be parallel to VIEWDIR");
        }
        cam.position = center_;
        cam.look_at = Vec3(glm::dvec3(center_) + v);
        if (cam.look_at == cam.position) {
            fail(view_at, "CAMERA CENTER is too large for single precision to look along VIEWDIR");
        }
        cam.up = up_;
        if (!have_frustum_) {
            const double px = (double(scene_.width) / scene_.height) / aspect_ / zoom_;
            const double py = 1.0 / zoom_;
            frustum_ = {float(-0.5 * px), float(0.5 * px), float(-0.5 * py), float(0.5 * py)};
        }
        cam.use_frustum = true;
        cam.frustum_left = frustum_[0];
        cam.frustum_right = frustum_[1];
        cam.frustum_bottom = frustum_[2];
        cam.frustum_top = frustum_[3];
        double fov =
            (std::atan(double(frustum_[3])) - std::atan(double(frustum_[2]))) * 180.0 / kPi;
        cam.fov_deg = static_cast<float>(std::clamp(fov, 0.001, 179.0));
        // Tachyon's pixels sit half a pixel right of and above fastrt's: measured against
        // tachyon-nox on its examples (balls at 16 spp: 26.5 dB unshifted, 34.7 dB shifted).
        cam.sample_offset_x = 0.5f;
        cam.sample_offset_y = -0.5f;
    }

    Scene& scene_;
    const SceneLoadOptions& options_;
    TachyonTokenizer* tz_ = nullptr;
    std::size_t text_size_ = 0;
    std::string base_dir_;
    std::vector<std::string> include_stack_;
    std::unordered_map<std::string, Texture> textures_;
    std::unordered_map<MaterialKey, std::uint32_t, MaterialKeyHash> materials_;
    std::unordered_map<std::uint64_t, std::size_t> batches_;
    std::uint32_t default_material_ = 0;
    std::size_t last_offset_ = 0;
    bool skipping_ = false;
    std::string_view ref_name_;  // the name texture_ref() last looked up, if any
    long long warnings_ = 0;     // reading an unsupported object's texture: no range checks

    // CAMERA, defaults as Tachyon's.
    Vec3 center_{0.0f, 0.0f, 0.0f};
    Vec3 view_{0.0f, 0.0f, 1.0f};
    Vec3 up_{0.0f, 1.0f, 0.0f};
    std::size_t view_offset_ = 0;
    std::size_t up_offset_ = 0;
    bool have_view_offset_ = false;
    bool have_up_offset_ = false;
    float zoom_ = 1.0f;
    float aspect_ = 1.0f;
    std::array<float, 4> frustum_{};
    bool have_frustum_ = false;

  public:
    void set_top(const std::string& key, std::size_t size) {
        include_stack_.push_back(key);
        text_size_ = size;
    }
};

}  // namespace

Scene parse_scene_tachyon(std::string_view text, const std::string& source_name,
                          const std::string& base_dir, const SceneLoadOptions& options) {
    Scene scene;
    Parser parser(scene, options);
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(fs::path(source_name), ec);
    parser.set_top(ec ? source_name : canonical.string(), text.size());
    parser.parse_top(text, source_name, base_dir);
    return scene;
}

Scene load_scene_tachyon_file(const std::string& path, const SceneLoadOptions& options) {
    const std::string text = read_scene_text(path, path + ": ");
    return parse_scene_tachyon(text, path, fs::path(path).parent_path().string(), options);
}

}  // namespace fastrt
