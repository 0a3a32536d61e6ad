// The master's bookkeeping of a frame's tiles: which are still to render, which are out on
// which worker, which are done. Pure logic (no MPI, no threads, no clock of its own: the
// caller passes the time), so it is unit-tested and driven by tools/schedule_sim.cpp. The MPI
// master loop turns its answers into messages. Rules and measurements: docs/scheduling.md.
#pragma once

#include <cstddef>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "common/tile/tile.h"

namespace fastrt {

struct SchedulerOptions {
    // Tiles a worker may hold at once (the one it renders plus the ones queued behind it), so
    // that it never waits a round trip for work. Values below 1 are treated as 1.
    int max_in_flight_per_worker = 2;
    // Once no fresh tile is left, give an idle worker a second copy of the tile that has been
    // out longest; whichever copy returns first is used (the bits are identical either way).
    bool duplicate_stragglers = true;
};

// Tile ids are indices into the vector given at construction. Workers are ids 0..workers-1,
// fixed at construction (the MPI master maps rank r to worker r-1). Out-of-range tile or
// worker ids are not bugs of the scheduler but of a message: they are answered with nothing
// or false, never a crash, so one bad message cannot take the master down.
class TileScheduler {
  public:
    TileScheduler(std::vector<Tile> tiles, int workers, SchedulerOptions options = {});

    // The next tile for `worker`, or nullopt when it should get nothing now: it already holds
    // max_in_flight_per_worker tiles, it has failed, or nothing is left to give. Fresh tiles go
    // out lowest id first (top to bottom, requeued tiles before later ones); with no fresh tile
    // left, an idle worker (holding none) may get a duplicate (see SchedulerOptions). nullopt
    // for an idle worker while !finished() means "nothing until a worker fails": the caller
    // parks the request and asks again after worker_failed().
    std::optional<int> next_tile(int worker, double now_seconds);

    // Records a result. True when it is the first result for the tile (use it); false for a
    // duplicate result (counted in duplicates_wasted) or for a tile `worker` does not hold
    // (discard it). Either way `worker` no longer holds the tile.
    bool complete(int tile, int worker, double now_seconds);

    // `worker` is gone for the rest of the frame: it gets no more tiles, and its tiles that are
    // neither done nor out on another worker become fresh again. Returns those, ascending.
    std::vector<int> worker_failed(int worker);

    bool finished() const { return done_ == tiles_.size(); }
    std::size_t done_count() const { return done_; }
    std::size_t tile_count() const { return tiles_.size(); }
    int worker_count() const { return static_cast<int>(held_.size()); }
    // Tiles `worker` holds (0 for an unknown worker).
    int in_flight(int worker) const;
    bool is_done(int tile) const;
    bool has_failed(int worker) const;
    // The time of the last next_tile or complete call for `worker` (nullopt before the first):
    // lets the caller notice a worker that has gone silent and declare it failed.
    std::optional<double> last_contact(int worker) const;
    // An unknown id gives an empty tile (width and height 0).
    const Tile& tile(int id) const;
    // Second copies handed out; results thrown away because the tile was already done (either
    // copy's, so every duplicate whose both copies return adds one); tiles whose first result
    // came from the second copy (the duplicates that paid off).
    std::size_t duplicates_issued() const { return duplicates_issued_; }
    std::size_t duplicates_wasted() const { return duplicates_wasted_; }
    std::size_t duplicates_won() const { return duplicates_won_; }
    const SchedulerOptions& options() const { return options_; }

  private:
    struct Copy {
        int worker = -1;
        double issued_at = 0;
        bool duplicate = false;  // handed out while another copy was out
    };
    // At most 2 copies of a tile are ever out.
    struct TileState {
        bool done = false;
        int copies = 0;
        Copy copy[2];
    };

    bool valid_tile(int id) const { return id >= 0 && id < static_cast<int>(tiles_.size()); }
    bool valid_worker(int w) const { return w >= 0 && w < worker_count(); }
    void give(int tile, int worker, double now_seconds);
    // Drops `worker`'s copy of `tile` from both sides; false when it held none.
    bool take_back(int tile, int worker);
    // Keep single_copy_ in step with a tile's state: call unindex before changing it and
    // index after.
    void unindex(int tile);
    void index(int tile);

    std::vector<Tile> tiles_;
    SchedulerOptions options_;
    std::vector<TileState> state_;
    std::vector<std::vector<int>> held_;  // per worker, tile ids in the order they were given
    std::vector<bool> failed_;
    std::vector<std::optional<double>> last_contact_;
    std::set<int> fresh_;  // not done and no copy out
    // Undone tiles with exactly one copy out, oldest copy first: the duplication candidates.
    std::set<std::pair<double, int>> single_copy_;
    std::size_t done_ = 0;
    std::size_t duplicates_issued_ = 0;
    std::size_t duplicates_wasted_ = 0;
    std::size_t duplicates_won_ = 0;
};

// Default band height (rows per tile) for a width x height frame on `workers` worker ranks,
// in [1, height]. The rule and the simulation that chose it are in the .cpp and
// docs/scheduling.md.
int default_tile_rows(int width, int height, int workers);

// A tile geometry: bands of `rows` rows, cut into tiles `cols` pixels wide (0: full width).
struct TileShape {
    int rows = 1;
    int cols = 0;
};

// The default geometry: full-width bands of default_tile_rows while 32-row bands would still
// give every worker 16 tiles; with more workers, 16-row tiles cut to give about 16 tiles per
// worker (at least 64 pixels wide). Thin bands pay a whole extra corner row each, and a single
// heavy band can then hold up the frame (docs/scheduling.md).
TileShape default_tile_shape(int width, int height, int workers);

}  // namespace fastrt
