#include "master/frame_job.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "common/base/message_text.h"
#include "common/image/image_io.h"

namespace fastrt {
namespace {

std::vector<Tile> resume_from(const std::string& path, std::uint64_t fingerprint, int width,
                              int height, const std::string& build_id, const FrameJobOptions& o,
                              Film& film, std::vector<Tile>& done, std::uint64_t& valid_bytes) {
    const CheckpointContents contents = read_checkpoint(path);
    check_checkpoint_matches(contents, path, fingerprint, width, height, build_id);
    for (const TileResult& r : contents.tiles) {
        if (const long long bad = first_non_finite_pixel(r); bad >= 0) {
            throw CheckpointError(path + ": pixel " + pixel_place(r, bad) + " is not finite");
        }
        film.add_tile(r);
        done.push_back(r.tile);
    }
    valid_bytes = contents.valid_bytes;
    return tiles_for_missing(width, height, o.tile_rows, o.tile_cols, done);
}

}  // namespace

FrameJob::FrameJob(int width, int height, std::uint64_t fingerprint, std::string build_id,
                   FrameJobOptions options, TileSink* stream)
    : options_(std::move(options)), sink_(stream) {
    if (stream == nullptr) {
        film_.emplace(width, height);
        sink_ = &*film_;
    } else if (options_.resume || options_.preview_every_seconds > 0.0) {
        throw std::invalid_argument("a streamed frame cannot resume or write previews");
    }
    const auto total_pixels = static_cast<std::uint64_t>(width) * height;
    const bool have_file =
        !options_.checkpoint_path.empty() && std::filesystem::exists(options_.checkpoint_path);
    if (options_.resume && have_file) {
        std::vector<Tile> done;
        std::uint64_t valid_bytes = 0;
        todo_ = resume_from(options_.checkpoint_path, fingerprint, width, height, build_id,
                            options_, *film_, done, valid_bytes);
        resumed_tiles_ = done.size();
        checkpoint_.emplace(CheckpointWriter::resume(options_.checkpoint_path, valid_bytes));
        std::uint64_t todo_pixels = 0;
        for (const Tile& t : todo_) todo_pixels += t.pixel_count();
        progress_ = std::make_unique<ProgressBar>(total_pixels, "pixels", progress_display(),
                                                  todo_.size() + resumed_tiles_,
                                                  TimeLeftEstimator(height, todo_));
        progress_->advance(total_pixels - std::min(total_pixels, todo_pixels), 0, resumed_tiles_);
        return;
    }
    todo_ = make_tiles(width, height, options_.tile_rows, options_.tile_cols);
    progress_ = std::make_unique<ProgressBar>(total_pixels, "pixels", progress_display(),
                                              todo_.size(), TimeLeftEstimator(height, todo_));
    if (!options_.checkpoint_path.empty()) {
        checkpoint_.emplace(CheckpointWriter::create(options_.checkpoint_path, fingerprint, width,
                                                     height, build_id));
    }
}

void FrameJob::accept(const TileResult& result, double render_seconds) {
    if (const long long bad = first_non_finite_pixel(result); bad >= 0) {
        throw std::logic_error("rendered pixel " + pixel_place(result, bad) + " is not finite");
    }
    sink_->add_tile(result);
    timings_.push_back(TileTiming{result.tile, render_seconds});
    rays_ += result.stats;
    ++done_tiles_;
    if (checkpoint_) checkpoint_->append(result);
    progress_->tile_done(result.tile, render_seconds, result.stats.total());
    if (options_.preview_every_seconds > 0.0 && !options_.preview_path.empty()) {
        const auto now = std::chrono::steady_clock::now();
        if (std::chrono::duration<double>(now - last_preview_).count() >=
            options_.preview_every_seconds) {
            last_preview_ = now;
            write_preview();
        }
    }
}

ProgressDisplay FrameJob::progress_display() const {
    return ProgressDisplay{options_.progress, options_.progress_program,
                           options_.progress_log_seconds, options_.movie};
}

const Film& FrameJob::film() const {
    if (!film_) throw std::logic_error("FrameJob::film() of a streamed frame");
    return *film_;
}

void FrameJob::write_preview() {
    if (options_.preview_path.empty() || !film_) return;
    try {
        write_png(film_->image(), options_.preview_path);
    } catch (const ImageIoError& e) {
        // A preview is a convenience: report it and keep rendering.
        std::fprintf(stderr, "\nfastrt: warning: %s\n", one_line(e.what()).c_str());
    }
}

void FrameJob::flush_for_interruption() {
    progress_->finish();
    if (checkpoint_) checkpoint_->sync();
    write_preview();
}

}  // namespace fastrt
