#include "worker/tile_renderer.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>

#include "common/base/stop_request.h"

namespace fastrt {
namespace {

// Runs body(row) for rows [0, rows) with one row per task, so threads pull rows dynamically
// and an expensive row never holds back the others. Per-thread stats are summed at the end.
//
// `handoff` makes the ordering that TBB already guarantees visible to ThreadSanitizer, which
// cannot see inside the uninstrumented TBB library: the caller's writes before the loop happen
// before every task (release here, acquire at each task's start), and every task's writes
// happen before the caller's reads after it (release at each task's end, acquire after the
// loop). Two atomic operations per row; no other effect.
template <typename Body>
RayStats for_each_row(int rows, std::atomic<std::uint64_t>& handoff, const Body& body) {
    tbb::combinable<RayStats> stats;
    handoff.fetch_add(1, std::memory_order_release);
    tbb::parallel_for(
        tbb::blocked_range<int>(0, rows, 1),
        [&](const tbb::blocked_range<int>& r) {
            handoff.load(std::memory_order_acquire);
            RayStats& local = stats.local();
            for (int row = r.begin(); row != r.end(); ++row) body(row, local);
            handoff.fetch_add(1, std::memory_order_release);
        },
        tbb::simple_partitioner());
    handoff.load(std::memory_order_acquire);
    RayStats total;
    stats.combine_each([&](const RayStats& s) { total += s; });
    return total;
}

}  // namespace

TileRenderer::TileRenderer(const RenderContext& context, int threads)
    : context_(context), threads_(threads < 1 ? 1 : threads), arena_(threads_) {}

// A stop request is polled before every pixel (a pixel is bounded by the integrator's ray
// budget), so even a tile that would take minutes ends within a pixel's time; the exception
// leaves through TBB, which cancels the tile's other rows.
TileResult TileRenderer::render(const Tile& tile, const ProgressFn& progress) {
    TileResult out;
    out.tile = tile;
    out.pixels.assign(tile.pixel_count(), Vec3(0.0f));
    out.refined.assign(tile.pixel_count(), 0);
    std::atomic<std::uint64_t> handoff{0};
    arena_.execute([&] {
        if (context_.settings().adaptive_aa) {
            render_adaptive(tile, out, progress, handoff);
        } else {
            render_jittered(tile, out, progress, handoff);
        }
    });
    return out;
}

void TileRenderer::parallel_for(int count, const std::function<void(int)>& work) {
    arena_.execute([&] { tbb::parallel_for(0, count, [&](int i) { work(i); }); });
}

void TileRenderer::render_jittered(const Tile& tile, TileResult& out, const ProgressFn& progress,
                                   std::atomic<std::uint64_t>& handoff) {
    const AdaptiveSampler& sampler = context_.sampler();
    out.stats += for_each_row(tile.height, handoff, [&](int row, RayStats& stats) {
        const std::size_t base = static_cast<std::size_t>(row) * tile.width;
        for (int x = 0; x < tile.width; ++x) {
            throw_if_stop_requested();
            out.pixels[base + x] = sampler.jittered(tile.x0 + x, tile.y0 + row, false, stats);
        }
        if (progress) progress(static_cast<std::uint64_t>(tile.width));
    });
}

void TileRenderer::render_adaptive(const Tile& tile, TileResult& out, const ProgressFn& progress,
                                   std::atomic<std::uint64_t>& handoff) {
    const AdaptiveSampler& sampler = context_.sampler();
    const RenderSettings& settings = context_.settings();
    const float threshold = settings.aa_threshold;
    const float noise_sigmas = settings.aa_noise_sigmas;
    // The tile's share of the image's corner grid: (W+1)(R+1) rays. Border corners are traced
    // again by the neighbouring tile and give the same bits (keyed by image coordinates). The
    // curvature test also reads one ring of corners beyond those, traced only for the border
    // pixels that need them, so a pixel's test reads the same corners whatever the tile.
    const int cw = tile.width + 1;
    const int ch = tile.height + 1;
    const int gw = cw + 2;  // the grid with its ring: tile corner (x, y) is at (x + 1, y + 1)
    const int gh = ch + 2;
    std::vector<AdaptiveSampler::Corner> corners(static_cast<std::size_t>(gw) * gh);
    const auto slot = [&](int x, int y) {
        return static_cast<std::size_t>(y + 1) * gw + static_cast<std::size_t>(x + 1);
    };
    out.stats += for_each_row(ch, handoff, [&](int row, RayStats& stats) {
        for (int x = 0; x < cw; ++x) {
            throw_if_stop_requested();
            corners[slot(x, row)] = sampler.corner(tile.x0 + x, tile.y0 + row, stats);
        }
    });
    const auto own_corners = [&](int x, int row) {
        const std::size_t i = slot(x, row);
        return std::array<const AdaptiveSampler::Corner*, 4>{
            &corners[i], &corners[i + 1], &corners[i + gw], &corners[i + gw + 1]};
    };
    const auto contrast_test = [&](int x, int row) {
        const auto q = own_corners(x, row);
        const std::array<Vec3, 4> contrast{q[0]->contrast, q[1]->contrast, q[2]->contrast,
                                           q[3]->contrast};
        const std::array<Vec3, 4> noise{q[0]->noise, q[1]->noise, q[2]->noise, q[3]->noise};
        return AdaptiveSampler::needs_refinement(contrast, noise, threshold, noise_sigmas);
    };
    const auto corner_at = [&](int cx, int cy) -> const AdaptiveSampler::Corner& {
        return corners[slot(cx - tile.x0, cy - tile.y0)];
    };
    const int width = context_.width();
    const int height = context_.height();
    if (settings.aa_curvature_test) {
        // Ring corners that a border pixel passing the contrast test will read. Only the
        // runs' addresses are taken here; nothing in the ring is read before it is traced.
        std::vector<std::uint8_t> wanted(corners.size(), 0);
        std::vector<std::size_t> ring;
        const auto want_runs = [&](int x, int row) {
            if (!contrast_test(x, row)) return;
            const AdaptiveSampler::CornerRuns runs =
                AdaptiveSampler::corner_runs(tile.x0 + x, tile.y0 + row, width, height, corner_at);
            for (const AdaptiveSampler::CornerRun& run : runs) {
                for (const AdaptiveSampler::Corner* c : run) {
                    if (c == nullptr) continue;
                    const std::size_t i = static_cast<std::size_t>(c - corners.data());
                    const int gx = static_cast<int>(i % static_cast<std::size_t>(gw));
                    const int gy = static_cast<int>(i / static_cast<std::size_t>(gw));
                    const bool inner = gx >= 1 && gx <= cw && gy >= 1 && gy <= ch;
                    if (!inner && !wanted[i]) {
                        wanted[i] = 1;
                        ring.push_back(i);
                    }
                }
            }
        };
        for (int row = 0; row < tile.height; ++row) {
            const bool edge_row = row == 0 || row == tile.height - 1;
            for (int x = 0; x < tile.width; ++x) {
                if (edge_row || x == 0 || x == tile.width - 1) want_runs(x, row);
            }
        }
        constexpr int kRingChunk = 32;
        const int chunks = static_cast<int>((ring.size() + kRingChunk - 1) / kRingChunk);
        out.stats += for_each_row(chunks, handoff, [&](int chunk, RayStats& stats) {
            const std::size_t end =
                std::min(ring.size(), static_cast<std::size_t>(chunk + 1) * kRingChunk);
            for (std::size_t k = static_cast<std::size_t>(chunk) * kRingChunk; k < end; ++k) {
                throw_if_stop_requested();
                const int gx = static_cast<int>(ring[k] % static_cast<std::size_t>(gw));
                const int gy = static_cast<int>(ring[k] / static_cast<std::size_t>(gw));
                corners[ring[k]] = sampler.corner(tile.x0 + gx - 1, tile.y0 + gy - 1, stats);
            }
        });
    }

    out.stats += for_each_row(tile.height, handoff, [&](int row, RayStats& stats) {
        for (int x = 0; x < tile.width; ++x) {
            throw_if_stop_requested();
            const auto q = own_corners(x, row);
            const std::size_t p = static_cast<std::size_t>(row) * tile.width + x;
            const Vec3 corner_mean =
                0.25f * (q[0]->radiance + q[1]->radiance + q[2]->radiance + q[3]->radiance);
            const bool refine =
                contrast_test(x, row) &&
                (!settings.aa_curvature_test ||
                 AdaptiveSampler::is_curved(AdaptiveSampler::corner_runs(tile.x0 + x, tile.y0 + row,
                                                                         width, height, corner_at),
                                            threshold, noise_sigmas));
            if (refine) {
                out.pixels[p] = sampler.refined(tile.x0 + x, tile.y0 + row, corner_mean, stats);
                out.refined[p] = 1;
                ++stats.refined_pixels;
            } else {
                out.pixels[p] = corner_mean;
            }
        }
        if (progress) progress(static_cast<std::uint64_t>(tile.width));
    });
}

}  // namespace fastrt
