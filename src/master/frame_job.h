// One frame being assembled on the master: the film, the checkpoint it appends to, the
// preview it rewrites, the progress it shows. Knows nothing of MPI or threads: the MPI master
// loop and the single-process loop both feed it finished tiles.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/codec/checkpoint.h"
#include "common/image/film.h"
#include "common/tile/tile.h"
#include "master/progress_bar.h"

namespace fastrt {

struct FrameJobOptions {
    int tile_rows = 16;                  // height of the tiles still to render
    int tile_cols = 0;                   // their width (0: full-width bands)
    std::string checkpoint_path;         // empty: no checkpoint
    bool resume = false;                 // continue checkpoint_path (a missing file starts afresh)
    std::string preview_path;            // where previews go (empty: none)
    double preview_every_seconds = 0.0;  // 0: only on interruption
    bool progress = true;                // progress on stderr (master/progress_bar.h)
    std::string progress_program = "fastrt";  // names the plain progress lines
    double progress_log_seconds = 10.0;       // their least interval (off a terminal)
    MovieProgress movie;                      // a movie's frame: named, the movie's time left
};

class FrameJob {
  public:
    // Reads and checks the checkpoint when resuming; throws CheckpointError on a mismatch.
    // Finished tiles go to the job's own film, or, given `stream`, to that sink alone as they
    // arrive (fastrt's streamed PNG; the sink outlives the job). A streamed job holds no film,
    // so it can neither resume (std::invalid_argument) nor write previews (none is written).
    FrameJob(int width, int height, std::uint64_t fingerprint, std::string build_id,
             FrameJobOptions options, TileSink* stream = nullptr);
    FrameJob(const FrameJob&) = delete;  // sink_ may point into the job itself
    FrameJob& operator=(const FrameJob&) = delete;

    // The tiles still to render: all of them, or the rows a resumed checkpoint lacks.
    const std::vector<Tile>& todo() const { return todo_; }
    std::size_t resumed_tiles() const { return resumed_tiles_; }

    // Stores a finished tile (the first copy of it): film, checkpoint, progress, and the
    // preview when one is due. `render_seconds` is how long the tile took to render.
    void accept(const TileResult& result, double render_seconds = 0.0);

    // Each tile rendered in this run and its render seconds, in arrival order (--stats).
    struct TileTiming {
        Tile tile;
        double seconds;
    };
    const std::vector<TileTiming>& timings() const { return timings_; }

    // Makes the checkpoint durable and writes the preview of what is done (on interruption;
    // a streamed job's preview is its sink's business).
    void flush_for_interruption();

    // Closes the progress bar line.
    void finish_progress() { progress_->finish(); }

    // The assembled image; only for a job made without a stream (std::logic_error otherwise).
    bool has_film() const { return film_.has_value(); }
    const Film& film() const;
    const RayStats& rays() const { return rays_; }  // of the tiles rendered in this run
    std::size_t done_tiles() const { return done_tiles_; }
    const FrameJobOptions& options() const { return options_; }

  private:
    void write_preview();
    ProgressDisplay progress_display() const;

    FrameJobOptions options_;
    std::optional<Film> film_;  // none when streamed
    TileSink* sink_;            // &*film_, or the stream
    std::vector<Tile> todo_;
    std::size_t resumed_tiles_ = 0;
    std::size_t done_tiles_ = 0;
    RayStats rays_;
    std::vector<TileTiming> timings_;
    std::optional<CheckpointWriter> checkpoint_;
    std::unique_ptr<ProgressBar> progress_;  // made once the tiles to render are known
    std::chrono::steady_clock::time_point last_preview_ = std::chrono::steady_clock::now();
};

}  // namespace fastrt
