// The blocks whose triangles come from elsewhere than the scene text: SCAPE (a landscape that
// Tachyon generates from RES and SCALE) and TPOLYFILE (a polygon file). Both become ordinary
// meshes through the SceneBuilder, batched with the file's other triangles.
#include <filesystem>
#include <string>
#include <utility>

#include "common/base/input_limits.h"
#include "common/scene/coordinate_limits.h"
#include "common/scene/tachyon/grammar.h"
#include "common/scene/tachyon/landscape.h"
#include "common/scene/tachyon/polygon_file.h"

namespace fastrt::tachyon {

// SCAPE RES m n SCALE wx wy CENTER c <texture>
void read_scape(Reader& r) {
    static constexpr const char* kIn = "SCAPE";
    TokenCursor& in = *r.in;
    in.expect("RES", kIn);
    // Tachyon crashes on a RES below 1 (it writes the corners of an empty grid).
    const long long m = in.integer("RES", 1, kMaxLandscapeVertices);
    const std::size_t res_at = in.last_offset();
    const long long n = in.integer("RES", 1, kMaxLandscapeVertices);
    if (m * n > kMaxLandscapeVertices) {
        in.fail(res_at, "SCAPE RES " + std::to_string(m) + " " + std::to_string(n) + " is " +
                            std::to_string(m * n) + " grid points, more than the " +
                            std::to_string(kMaxLandscapeVertices) + " fastrt builds");
    }
    in.expect("SCALE", kIn);
    const float wx = in.number("SCALE", coordinate_bounds());
    const float wy = in.number("SCALE", coordinate_bounds());
    const DVec3 center = in.keyword_point("CENTER", kIn);
    const std::uint32_t material = read_material(r);
    if (m < 2 || n < 2) {
        in.warn_once(res_at, "SCAPE empty",
                     "SCAPE RES " + std::to_string(m) + " " + std::to_string(n) +
                         " has no grid cell: nothing is drawn, as in Tachyon");
        return;
    }
    LandscapeMesh land = landscape_mesh(static_cast<int>(m), static_cast<int>(n), center, wx, wy);
    VertexArray vertices(std::move(land.positions), std::move(land.normals));
    r.builder.vertex_array_triangles(vertices, material, land.triangles, false);
    r.builder.finish_vertex_array(vertices);
}

// TPOLYFILE SCALE s ROT r CENTER c FILE name <texture>
void read_tpolyfile(Reader& r) {
    namespace fs = std::filesystem;
    static constexpr const char* kIn = "TPOLYFILE";
    TokenCursor& in = *r.in;
    const Vec3 scale = in.keyword_vec3("SCALE", kIn);
    const Vec3 rotation = in.keyword_vec3("ROT", kIn);
    const DVec3 center = in.keyword_point("CENTER", kIn);
    in.expect("FILE", kIn);
    const TachyonToken name = in.need("a file name after FILE");
    const std::uint32_t material = read_material(r);
    // Relative to the folder of the file that names it, as INCLUDE (Tachyon opens it relative
    // to the current directory, the same when Tachyon runs in the scene's folder).
    fs::path path(std::string(name.text));
    if (path.is_relative() && !r.base_dir.empty()) path = fs::path(r.base_dir) / path;
    const std::string file = path.string();
    const std::string what = "TPOLYFILE '" + shown(name.text) + "': ";
    std::string text;
    try {
        // tachyon-nox stops rendering when the file cannot be opened.
        text = read_scene_text(file, "", kMaxTachyonFileBytes, "a Tachyon polygon file");
    } catch (const SceneError& e) {
        in.fail(name.offset, what + e.what());
    }
    r.included_bytes += text.size();
    if (r.included_bytes > kMaxIncludedBytes) {
        in.fail(name.offset, what + "the INCLUDEd and polygon files add up to more than " +
                                 std::to_string(kMaxIncludedBytes >> 20) +
                                 " MiB (each file counts every time)");
    }
    if (r.files_read) r.files_read->push_back(file);
    TokenCursor polygons(text, file, r.diagnostics);
    const PolygonFileTransform transform(scale, rotation, center);
    for (const auto& t : read_polygon_file(polygons, transform)) {
        // Tachyon swaps the first two vertices.
        const DVec3 v[3] = {t[1], t[0], t[2]};
        r.builder.triangle(material, v, nullptr, nullptr);
    }
    polygons.finish();
}

}  // namespace fastrt::tachyon
