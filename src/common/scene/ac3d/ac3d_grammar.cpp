#include "common/scene/ac3d/ac3d_grammar.h"

#include <algorithm>
#include <cstdint>

#include "common/scene/ac3d/ac3d_cursor.h"
#include "common/scene/coordinate_limits.h"
#include "common/scene/radiometric_limits.h"
#include "common/scene/value_bounds.h"

namespace fastrt::ac3d {

namespace {

// The fewest bytes each repeated item takes, so that a count larger than the rest of the file
// could hold is refused before anything is allocated.
constexpr std::size_t kMinVertexBytes = 6;    // "0 0 0\n"
constexpr std::size_t kMinRefBytes = 6;       // "0 0 0\n"
constexpr std::size_t kMinSurfaceBytes = 14;  // "SURF 0\nrefs 0\n"
constexpr std::size_t kMinObjectBytes = 16;   // "OBJECT a\nkids 0\n"
constexpr long long kMaxCount = 0x7fffffff;

struct Transform {
    glm::dmat3 rotation{1.0};  // rotation[c][r]: glm is column-major
    glm::dvec3 location{0.0};
};

class GrammarReader {
  public:
    GrammarReader(Cursor& in, Model& model) : in_(in), model_(model) {}

    void read_file();

  private:
    void read_material();
    void read_object(const Transform& parent, int depth);
    void read_surfaces(Object& object, std::size_t vertex_count, std::size_t materials_before);
    // A count after `what`, at most what the rest of the file can hold at `min_bytes` each.
    std::uint32_t count(const char* what, std::size_t min_bytes);
    // A colour clamped to [0, max], with a warning once per keyword when it had to be.
    Vec3 clamped_colour(const char* keyword, double max);
    float clamped_number(const char* keyword, double lo, double hi);

    Cursor& in_;
    Model& model_;
};

void GrammarReader::read_file() {
    const Token header = in_.next();
    // Tachyon knows only this one version, spelled exactly so.
    if (header.text != "AC3Db") {
        if (header.end()) in_.fail(header.offset, "empty file, expected the AC3D header AC3Db");
        in_.fail(header.offset, "expected the AC3D header AC3Db, got " + shown(header.text));
    }
    while (true) {
        const Token t = in_.next();
        if (t.end()) return;
        if (keyword_is(t.text, "MATERIAL")) {
            read_material();
        } else if (keyword_is(t.text, "OBJECT")) {
            read_object(Transform{}, 1);
        } else {
            in_.fail(t.offset, "expected MATERIAL or OBJECT, got " + shown(t.text));
        }
    }
}

std::uint32_t GrammarReader::count(const char* what, std::size_t min_bytes) {
    const long long n = in_.integer(what, 0, kMaxCount);
    const std::size_t at = in_.last_offset();
    if (static_cast<unsigned long long>(n) > in_.remaining() / min_bytes) {
        in_.fail(at, std::string(what) + " " + std::to_string(n) +
                         " is more than the rest of the file can hold (" +
                         std::to_string(in_.remaining()) + " bytes)");
    }
    return static_cast<std::uint32_t>(n);
}

Vec3 GrammarReader::clamped_colour(const char* keyword, double max) {
    Vec3 c;
    std::size_t at = 0;
    bool clamped = false;
    for (int i = 0; i < 3; ++i) {
        const float v = in_.number(keyword);
        if (i == 0) at = in_.last_offset();
        c[i] = std::clamp(v, 0.0f, static_cast<float>(max));
        clamped = clamped || c[i] != v;
    }
    if (clamped) {
        in_.warn_once(at, std::string("clamp ") + keyword,
                      std::string("MATERIAL ") + keyword + " components must be " +
                          Bounds::closed(0, max).describe() + " for fastrt: clamped");
    }
    return c;
}

float GrammarReader::clamped_number(const char* keyword, double lo, double hi) {
    const float v = in_.number(keyword);
    const float c = std::clamp(v, static_cast<float>(lo), static_cast<float>(hi));
    if (c != v) {
        in_.warn_once(in_.last_offset(), std::string("clamp ") + keyword,
                      std::string("MATERIAL ") + keyword + " " +
                          bounds_violation(Bounds::closed(lo, hi), format_float(v)) +
                          " for fastrt: clamped");
    }
    return c;
}

// MATERIAL's fields in the one order Tachyon reads them.
void GrammarReader::read_material() {
    Material m;
    m.name = std::string(in_.string("MATERIAL's name"));
    auto expect = [this](const char* upper, const char* lower) {
        const Token t = in_.need(std::string(lower) + " in MATERIAL");
        if (!keyword_is(t.text, upper)) {
            in_.fail(t.offset,
                     std::string("expected ") + lower + " in MATERIAL, got " + shown(t.text));
        }
    };
    expect("RGB", "rgb");
    m.rgb = clamped_colour("rgb", kMaxReflectance);
    expect("AMB", "amb");
    m.amb = clamped_colour("amb", kMaxReflectance);
    expect("EMIS", "emis");
    m.emis = clamped_colour("emis", kMaxRadiance);
    if (!(m.emis == Vec3(0.0f))) {
        in_.warn_once(in_.last_offset(), "emis",
                      "MATERIAL emis is not honoured (tachyon-nox ignores it too)");
    }
    expect("SPEC", "spec");
    m.spec = clamped_colour("spec", 1.0);
    expect("SHI", "shi");
    m.shininess = in_.number("shi");  // read, unused: Tachyon's AC3D materials have no highlight
    expect("TRANS", "trans");
    m.trans = clamped_number("trans", 0.0, 1.0);
    model_.materials.push_back(std::move(m));
}

void GrammarReader::read_object(const Transform& parent, int depth) {
    const Token type = in_.need("the OBJECT's type (world, poly or group)");
    if (depth > kMaxObjectDepth) {
        in_.fail(type.offset,
                 "OBJECT nested deeper than " + std::to_string(kMaxObjectDepth) + " levels");
    }
    const std::size_t materials_before = model_.materials.size();
    Object object;
    glm::dmat3 rotation(1.0);
    glm::dvec3 location(0.0);
    std::vector<Vec3> local;
    bool have_vertices = false;
    while (true) {
        const Token t = in_.need("kids at the end of the OBJECT");
        if (keyword_is(t.text, "NAME")) {
            object.name = std::string(in_.string("name"));
        } else if (keyword_is(t.text, "DATA")) {
            const auto n = static_cast<std::size_t>(in_.integer("data", 0, kMaxCount));
            in_.skip_bytes_after_line(n, in_.last_offset());
        } else if (keyword_is(t.text, "TEXTURE")) {
            const std::string_view file = in_.string("texture");
            in_.warn_once(t.offset, "texture",
                          "AC3D texture " + shown(file) +
                              " is not applied (tachyon-nox ignores AC3D textures too)");
        } else if (keyword_is(t.text, "TEXREP") || keyword_is(t.text, "TEXOFF")) {
            in_.number("texrep");
            in_.number("texrep");
        } else if (keyword_is(t.text, "ROT")) {
            // Row by row, as Tachyon reads it; a vertex v becomes rot * v + loc.
            for (int row = 0; row < 3; ++row) {
                for (int col = 0; col < 3; ++col) rotation[col][row] = in_.number("rot");
            }
        } else if (keyword_is(t.text, "LOC")) {
            location = glm::dvec3(in_.vec3("loc"));
        } else if (keyword_is(t.text, "URL")) {
            in_.string("url");
        } else if (keyword_is(t.text, "CREASE")) {
            in_.number("crease");
            in_.warn_once(t.offset, "crease",
                          "crease is not honoured: smooth surfaces average every face's normal, "
                          "as tachyon-nox does");
        } else if (keyword_is(t.text, "NUMVERT")) {
            if (have_vertices) in_.fail(t.offset, "numvert twice in one OBJECT");
            have_vertices = true;
            const std::uint32_t n = count("numvert", kMinVertexBytes);
            local.reserve(n);
            for (std::uint32_t i = 0; i < n; ++i) local.push_back(in_.vec3("a vertex"));
        } else if (keyword_is(t.text, "NUMSURF")) {
            read_surfaces(object, local.size(), materials_before);
        } else if (keyword_is(t.text, "KIDS")) {
            const std::uint32_t kids = count("kids", kMinObjectBytes);
            Transform world;
            world.rotation = parent.rotation * rotation;
            world.location = parent.rotation * location + parent.location;
            object.vertices.reserve(local.size());
            for (const Vec3& v : local) {
                const glm::dvec3 p = world.rotation * glm::dvec3(v) + world.location;
                // rot may scale: the range each vertex was checked against holds in the world.
                if (!(glm::all(glm::lessThanEqual(glm::abs(p), glm::dvec3(kMaxCoordinate))))) {
                    in_.fail(t.offset, "a vertex of this OBJECT must be " +
                                           coordinate_bounds().describe() +
                                           " once the loc and rot of it and its parents apply");
                }
                object.vertices.emplace_back(p);
            }
            if (!object.surfaces.empty()) {
                model_.objects.push_back(std::move(object));
            }
            for (std::uint32_t k = 0; k < kids; ++k) {
                const Token o = in_.need("OBJECT (one of the kids)");
                if (!keyword_is(o.text, "OBJECT")) {
                    in_.fail(o.offset, "expected OBJECT (kid " + std::to_string(k + 1) + " of " +
                                           std::to_string(kids) + "), got " + shown(o.text));
                }
                read_object(world, depth + 1);
            }
            return;
        } else {
            in_.fail(t.offset, "unknown OBJECT line " + shown(t.text) +
                                   " (expected name, data, texture, texrep, rot, loc, url, "
                                   "crease, numvert, numsurf or kids)");
        }
    }
}

void GrammarReader::read_surfaces(Object& object, std::size_t vertex_count,
                                  std::size_t materials_before) {
    const std::uint32_t n = count("numsurf", kMinSurfaceBytes);
    object.surfaces.reserve(n);
    for (std::uint32_t s = 0; s < n; ++s) {
        Surface surface;
        const Token t = in_.need("SURF");
        if (!keyword_is(t.text, "SURF")) {
            in_.fail(t.offset, "expected SURF (" + std::to_string(s + 1) + " of " +
                                   std::to_string(n) + "), got " + shown(t.text));
        }
        surface.flags = in_.hex("SURF");
        Token next = in_.need("mat or refs after SURF");
        std::size_t material_at = t.offset;  // no mat: material 0
        if (keyword_is(next.text, "MAT")) {
            surface.material = static_cast<std::uint32_t>(in_.integer("mat", 0, kMaxCount));
            material_at = in_.last_offset();
            next = in_.need("refs after SURF");
        }
        // Tachyon looks materials up as the OBJECT ends: only those before it exist.
        if (surface.material >= materials_before) {
            in_.fail(material_at,
                     "material " + std::to_string(surface.material) +
                         " is not defined (this OBJECT follows " +
                         std::to_string(materials_before) +
                         (materials_before == 1 ? " MATERIAL line)" : " MATERIAL lines)"));
        }
        if (!keyword_is(next.text, "REFS")) {
            in_.fail(next.offset, "expected refs in SURF, got " + shown(next.text));
        }
        surface.ref_count = count("refs", kMinRefBytes);
        surface.first_ref = static_cast<std::uint32_t>(object.refs.size());
        if (object.refs.size() + surface.ref_count > 0xffffffffu) {
            in_.fail(in_.last_offset(), "more than 2^32 refs in one OBJECT");
        }
        for (std::uint32_t i = 0; i < surface.ref_count; ++i) {
            const long long v = in_.integer("a ref's vertex index", 0, kMaxCount);
            if (static_cast<std::size_t>(v) >= vertex_count) {
                in_.fail(in_.last_offset(), "ref " + std::to_string(v) +
                                                " names no vertex: the OBJECT has " +
                                                std::to_string(vertex_count) +
                                                (vertex_count == 1 ? " vertex" : " vertices"));
            }
            object.refs.push_back(static_cast<std::uint32_t>(v));
            in_.number("a ref's texture u");
            in_.number("a ref's texture v");
        }
        if (!surface.polygon()) {
            in_.warn_once(t.offset, "lines",
                          "SURF lines (kinds 1 and 2) are not drawn (tachyon-nox draws only "
                          "polygons)");
        } else if (surface.ref_count < 3) {
            in_.warn_once(t.offset, "short polygon",
                          "a polygon SURF with fewer than 3 refs has no area: skipped");
        }
        object.surfaces.push_back(surface);
    }
}

}  // namespace

Model read_model(std::string_view text, const std::string& source,
                 const SceneLoadOptions& options) {
    Cursor in(text, source, options);
    Model model;
    GrammarReader(in, model).read_file();
    return model;
}

}  // namespace fastrt::ac3d
