#include "master/tile_scheduler.h"

#include <algorithm>

namespace fastrt {

TileScheduler::TileScheduler(std::vector<Tile> tiles, int workers, SchedulerOptions options)
    : tiles_(std::move(tiles)), options_(options) {
    options_.max_in_flight_per_worker = std::max(1, options_.max_in_flight_per_worker);
    const int n = std::max(0, workers);
    state_.resize(tiles_.size());
    held_.resize(n);
    failed_.assign(n, false);
    last_contact_.resize(n);
    for (int id = 0; id < static_cast<int>(tiles_.size()); ++id) fresh_.insert(fresh_.end(), id);
}

std::optional<int> TileScheduler::next_tile(int worker, double now_seconds) {
    if (!valid_worker(worker)) return std::nullopt;
    last_contact_[worker] = now_seconds;
    if (failed_[worker]) return std::nullopt;
    std::vector<int>& held = held_[worker];
    if (static_cast<int>(held.size()) >= options_.max_in_flight_per_worker) return std::nullopt;

    if (!fresh_.empty()) {
        const int id = *fresh_.begin();
        fresh_.erase(fresh_.begin());
        give(id, worker, now_seconds);
        return id;
    }

    // Only an idle worker duplicates: one that is still busy would finish its own tile first,
    // and the copy would start no earlier than a later idle worker could start it.
    if (!options_.duplicate_stragglers || !held.empty()) return std::nullopt;
    for (const auto& [issued_at, id] : single_copy_) {
        if (state_[id].copy[0].worker == worker) continue;  // never two copies on one worker
        const int tile = id;  // give() erases this entry of single_copy_
        give(tile, worker, now_seconds);
        ++duplicates_issued_;
        return tile;
    }
    return std::nullopt;
}

bool TileScheduler::complete(int tile, int worker, double now_seconds) {
    if (!valid_tile(tile) || !valid_worker(worker)) return false;
    last_contact_[worker] = now_seconds;
    const TileState& before = state_[tile];
    const bool was_duplicate =
        (before.copies > 0 && before.copy[0].worker == worker && before.copy[0].duplicate) ||
        (before.copies > 1 && before.copy[1].worker == worker && before.copy[1].duplicate);
    if (!take_back(tile, worker)) return false;
    TileState& s = state_[tile];
    if (s.done) {
        ++duplicates_wasted_;
        return false;
    }
    // A copy still out elsewhere stays held by that worker (it is still rendering it and will
    // send a result, which will be counted as wasted), but is no longer a duplication candidate.
    unindex(tile);
    s.done = true;
    ++done_;
    if (was_duplicate) ++duplicates_won_;
    return true;
}

std::vector<int> TileScheduler::worker_failed(int worker) {
    std::vector<int> requeued;
    if (!valid_worker(worker)) return requeued;
    failed_[worker] = true;
    const std::vector<int> held = held_[worker];  // a copy: take_back edits held_[worker]
    for (int id : held) {
        take_back(id, worker);
        if (!state_[id].done && state_[id].copies == 0) {
            fresh_.insert(id);
            requeued.push_back(id);
        }
    }
    std::sort(requeued.begin(), requeued.end());
    return requeued;
}

int TileScheduler::in_flight(int worker) const {
    return valid_worker(worker) ? static_cast<int>(held_[worker].size()) : 0;
}

bool TileScheduler::is_done(int tile) const {
    return valid_tile(tile) && state_[tile].done;
}

bool TileScheduler::has_failed(int worker) const {
    return valid_worker(worker) && failed_[worker];
}

std::optional<double> TileScheduler::last_contact(int worker) const {
    return valid_worker(worker) ? last_contact_[worker] : std::nullopt;
}

const Tile& TileScheduler::tile(int id) const {
    static const Tile kEmpty{};
    return valid_tile(id) ? tiles_[id] : kEmpty;
}

void TileScheduler::give(int tile, int worker, double now_seconds) {
    unindex(tile);
    TileState& s = state_[tile];
    s.copy[s.copies] = Copy{worker, now_seconds, s.copies > 0};
    ++s.copies;
    held_[worker].push_back(tile);
    index(tile);
}

bool TileScheduler::take_back(int tile, int worker) {
    std::vector<int>& held = held_[worker];
    const auto it = std::find(held.begin(), held.end(), tile);
    if (it == held.end()) return false;
    held.erase(it);

    unindex(tile);
    TileState& s = state_[tile];
    if (s.copies == 2 && s.copy[0].worker == worker) s.copy[0] = s.copy[1];
    s.copy[--s.copies] = Copy{};
    index(tile);
    return true;
}

void TileScheduler::unindex(int tile) {
    const TileState& s = state_[tile];
    if (!s.done && s.copies == 1) single_copy_.erase({s.copy[0].issued_at, tile});
}

void TileScheduler::index(int tile) {
    const TileState& s = state_[tile];
    if (!s.done && s.copies == 1) single_copy_.insert({s.copy[0].issued_at, tile});
}

// Chosen with tools/schedule_sim.cpp (docs/scheduling.md): about 8 tiles per worker, at most
// 32 rows. Balance needs many tiles per worker (the simulated efficiency drops sharply below
// ~8: the frame ends on one worker's last heavy band); each tile costs one extra row of corner
// rays, so fewer rows cost more, but below 8 tiles per worker balance loses
// more than overhead saves. The cap bounds one tile's time (progress, checkpoints, the work a
// failed worker loses). The width does not enter: both costs scale with it.
int default_tile_rows(int /*width*/, int height, int workers) {
    constexpr int kTilesPerWorker = 8;
    constexpr int kMaxRows = 32;
    if (height < 1) return 1;
    const long long tiles_wanted = static_cast<long long>(kTilesPerWorker) * std::max(1, workers);
    const long long rows = std::clamp<long long>(height / tiles_wanted, 1, kMaxRows);
    return static_cast<int>(std::min<long long>(rows, height));
}

TileShape default_tile_shape(int width, int height, int workers) {
    constexpr int kTileRows = 16;
    constexpr int kMinTileCols = 64;
    // More tiles per worker than the band rule's 8: a tile over the heaviest rows costs several
    // times the mean (docs/scheduling.md), and 16 per worker keep the last of them short.
    constexpr long long kTilesPerWorker = 16;
    constexpr long long kMinBandRows = 32;
    const long long wanted = kTilesPerWorker * std::max(1, workers);
    // Bands while 32-row bands would still give 16 tiles per worker (few workers).
    if (height / wanted >= kMinBandRows || width <= kMinTileCols || height <= kTileRows) {
        return TileShape{default_tile_rows(width, height, workers), 0};
    }
    const long long bands = (height + kTileRows - 1) / kTileRows;
    const long long cols =
        std::clamp<long long>(static_cast<long long>(width) * bands / wanted, kMinTileCols, width);
    if (cols >= width) return TileShape{kTileRows, 0};
    // Nearly equal widths across the band: no sliver tile at the right edge.
    const long long per_band = (width + cols - 1) / cols;
    return TileShape{kTileRows, static_cast<int>((width + per_band - 1) / per_band)};
}

}  // namespace fastrt
