// Renders a scene in-process for tests, the way fastrt does (tiles through a TileRenderer).
#pragma once

#include <cstdint>
#include <cstring>
#include <vector>

#include "common/image/film.h"
#include "common/render/render_context.h"
#include "worker/tile_renderer.h"

namespace fastrt::testing {

struct Render {
    Image image;
    RayStats stats;
    std::vector<std::uint8_t> refined;
};

// Through tiles of tile_rows x tile_cols (tile_cols 0: full-width bands).
inline Render render(const Scene& scene, const RenderSettings& settings, int threads, int tile_rows,
                     int tile_cols = 0) {
    const RenderContext context(scene, settings);
    TileRenderer renderer(context, threads);
    Film film(scene.width, scene.height);
    Render out;
    for (const Tile& tile : make_tiles(scene.width, scene.height, tile_rows, tile_cols)) {
        const TileResult r = renderer.render(tile);
        out.stats += r.stats;
        film.add_tile(r);
    }
    out.image = film.image();
    out.refined = film.refined();
    return out;
}

inline bool bit_identical(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height &&
           std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(Vec3)) == 0;
}

}  // namespace fastrt::testing
