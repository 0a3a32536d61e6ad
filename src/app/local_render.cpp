#include "app/local_render.h"

#include <chrono>

namespace fastrt {

bool render_locally(FrameJob& job, TileRenderer& renderer,
                    const std::function<bool()>& interrupted) {
    for (const Tile& tile : job.todo()) {
        if (interrupted()) return false;
        const auto t0 = std::chrono::steady_clock::now();
        const TileResult result = renderer.render(tile);
        job.accept(result,
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    return true;
}

}  // namespace fastrt
