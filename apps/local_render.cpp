#include "local_render.h"

namespace fastrt {

bool render_locally(FrameJob& job, TileRenderer& renderer,
                    const std::function<bool()>& interrupted) {
    for (const Tile& tile : job.todo()) {
        if (interrupted()) return false;
        job.accept(renderer.render(tile));
    }
    return true;
}

}  // namespace fastrt
