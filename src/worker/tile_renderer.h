// Renders one tile with local threads that pull work dynamically (TBB work stealing over
// rows). The colours come from AdaptiveSampler; this class only decides what runs where, so
// any thread count gives the same bits. A stop request (common/base/stop_request.h) ends a
// tile between pixels with StopRequested; the abandoned tile has no result.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>

#include <tbb/task_arena.h>

#include "common/render/render_context.h"
#include "common/tile/tile.h"

namespace fastrt {

class TileRenderer {
  public:
    // `threads` >= 1; the arena is built once and reused for every tile.
    TileRenderer(const RenderContext& context, int threads);

    // Called from render threads with the number of pixels just finished; must be thread-safe.
    using ProgressFn = std::function<void(std::uint64_t pixels_done)>;

    TileResult render(const Tile& tile, const ProgressFn& progress = {});

    int threads() const { return threads_; }

    // Runs work(i) for every i in [0, count) on the renderer's threads, in any order: for the
    // per-row work that follows a tile (its PNG rows), which one thread alone would make the
    // others wait for.
    void parallel_for(int count, const std::function<void(int)>& work);

  private:
    void render_adaptive(const Tile& tile, TileResult& out, const ProgressFn& progress,
                         std::atomic<std::uint64_t>& handoff);
    void render_jittered(const Tile& tile, TileResult& out, const ProgressFn& progress,
                         std::atomic<std::uint64_t>& handoff);

    const RenderContext& context_;
    int threads_;
    tbb::task_arena arena_;
};

}  // namespace fastrt
