#include "app/distributed_render.h"

#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <functional>
#include <future>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "app/console_report.h"
#include "app/job_timeline.h"
#include "app/local_render.h"
#include "app/movie_loop.h"
#include "app/render_job.h"
#include "app/run_report.h"
#include "app/stop_signals.h"
#include "app/thread_policy.h"
#include "app/worker_timeline.h"
#include "common/base/build_info.h"
#include "common/base/message_text.h"
#include "common/base/stop_request.h"
#include "common/codec/scene_codec.h"
#include "common/render/render_context.h"
#include "mpi/chunk_plan.h"
#include "mpi/master_loop.h"
#include "mpi/rank_check.h"
#include "mpi/tile_message.h"
#include "mpi/worker_loop.h"
#include "worker/tile_renderer.h"

namespace fastrt {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

bool interrupted() {
    return stop_signal() != 0;
}

double thread_cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

double cpu_seconds() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return double(u.ru_utime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec) +
           double(u.ru_stime.tv_sec) + 1e-6 * double(u.ru_stime.tv_usec);
}

std::string host_name() {
    char host[256] = {};
    gethostname(host, sizeof host - 1);
    return host;
}

// Before any rendering: a tile whose result could not travel in one message would end the job
// at its first send.
void refuse_oversized_tiles(const std::vector<Tile>& tiles) {
    for (const Tile& t : tiles) {
        if (mpi::tile_message_bytes(t) > mpi::kMaxTileMessageBytes) {
            throw std::invalid_argument(
                "tiles of " + std::to_string(t.width) + "x" + std::to_string(t.height) +
                " pixels are too large to send between ranks; use a smaller --tile-rows");
        }
    }
}

// The master's streamed PNG as its frame's sink. A write error (a full disk) must not end the
// master loop, whose workers are still to be served and stopped: it is kept in `error` and the
// rows after it are dropped, to be reported once every worker has, as a failure to stage the
// film's images is. It counts the CPU that the encoding takes, the part of rank 0's CPU in the
// frame that streaming adds (--stats).
class GuardedStream : public TileSink {
  public:
    GuardedStream(StreamedPng& png, std::exception_ptr& error) : png_(png), error_(error) {}

    void add_tile(const TileResult& result) override {
        if (error_) return;
        const double cpu0 = thread_cpu_seconds();
        try {
            png_.add_tile(result);
        } catch (const ImageIoError&) {
            error_ = std::current_exception();
        }
        cpu_seconds_ += thread_cpu_seconds() - cpu0;
    }

    double cpu_seconds() const { return cpu_seconds_; }

  private:
    StreamedPng& png_;
    std::exception_ptr& error_;
    double cpu_seconds_ = 0.0;
};

// Rank 0's render, from the broadcast on: alone with threads, or as the master of the workers.
// The images go to `outputs` as soon as the frame is complete (with workers: once the idle
// ones have their stop messages, while the others still report), under their temporary names;
// a failure to write them is kept in `output_error`, so that the workers are still served to
// their end. With `stream`, the PNG was encoded as its rows came in, and only its end is left.
MasterOutcome render_frame(const CliOptions& opt, const PreparedRender& job, FrameJob& frame,
                           StreamedPng* stream, int ranks, int threads, JobTimeline& timeline,
                           double& frame_cpu_seconds, StagedOutputs& outputs,
                           std::exception_ptr& output_error) {
    auto stage = [&] {
        try {
            if (output_error) return;  // the stream failed: its error is the one to report
            if (stream) {
                stream->finish(outputs);
            } else {
                stage_images(opt, job, frame.film(), outputs);
            }
        } catch (const std::exception&) {
            output_error = std::current_exception();
        }
        timeline.mark("image_encoded");
    };
    MasterOutcome outcome;
    const double cpu_at_frame_start = cpu_seconds();
    if (ranks == 1) {
        const RenderContext context(job.scene, job.scene.settings);
        TileRenderer renderer(context, threads);
        timeline.mark("bvh_built");
        const auto t0 = Clock::now();
        outcome.complete = render_locally(frame, renderer, interrupted);
        outcome.frame_seconds = seconds_since(t0);
        frame.finish_progress();
        if (outcome.complete) {
            timeline.mark("last_tile_done");
            stage();
        }
        return outcome;
    }
    return run_master_loop(
        ranks - 1, frame, SchedulerOptions{}, interrupted, [&](const MasterOutcome& so_far) {
            frame_cpu_seconds = cpu_seconds() - cpu_at_frame_start;
            const MasterOutcome::TimePoint never{};
            if (so_far.first_tile_sent != never) {
                timeline.mark_at("first_tile_sent", so_far.first_tile_sent);
                timeline.mark_at("last_tile_received", so_far.last_tile_received);
            }
            timeline.mark_at("stops_sent", so_far.stops_sent);
            stage();
        });
}

// The fallback of a stop: MPI_Finalize would wait forever for a rank that is dead or stopped.
[[noreturn]] void abort_unanswered(int workers, int code) {
    std::fprintf(stderr,
                 "%s: %d worker rank(s) did not answer the stop within %.0f s; ending the job "
                 "with MPI_Abort\n",
                 kMpiProgram, workers, protocol::kHaltAnswerSeconds);
    mpi::abort_job(code);
}

void print_timelines(const char* program, const JobTimeline& master,
                     const std::vector<protocol::WorkerStatsMsg>& workers) {
    print_timeline(stderr, program, "rank 0", master.events());
    for (std::size_t w = 0; w < workers.size(); ++w) {
        print_timeline(stderr, program, "rank " + std::to_string(w + 1),
                       worker_timeline(workers[w]));
    }
}

// A movie's next frame, loaded, checked and encoded on a thread of rank 0 that never calls MPI,
// while the workers render the frame before. Rank 0 then holds two frames: the one rendering
// (its scene, its film or streamed rows, its checkpoint) and this one (its scene and bytes).
struct LoadedFrame {
    PreparedRender job;
    std::vector<std::uint8_t> scene_bytes;
    Clock::time_point started, loaded, encoded;
};

LoadedFrame load_frame(const CliOptions& opt) {
    LoadedFrame f;
    f.started = Clock::now();
    f.job = prepare_render(opt);
    f.loaded = Clock::now();
    f.scene_bytes = encode_scene(f.job.scene);
    f.encoded = Clock::now();
    return f;
}

// One frame on rank 0, as a movie's frame loop sees it. Input errors before the broadcast
// are thrown (the workers wait on for the next start message); `workers_ended` turns true when
// the frame's end has ended the workers too (a stop), so that no job end is to be sent.
struct MasterFrameContext {
    const mpi::RankInfo& info;
    int threads;
    const std::vector<protocol::HelloMsg>& hellos;
    Clock::time_point job_start;
    bool workers_ended = false;
    // A movie's frames as rendered: rank 0's events and every worker's stats, per frame.
    std::vector<int> frame_numbers;
    std::vector<std::vector<TimelineEvent>> master_events;
    std::vector<std::vector<protocol::WorkerStatsMsg>> worker_stats;
    // Starts loading the movie's next frame once this one is broadcast; empty: none.
    std::function<void()> load_next;
};

FrameOutcome master_frame(const CliOptions& opt, MasterFrameContext& ctx, JobTimeline& timeline,
                          nlohmann::ordered_json* report, LoadedFrame* loaded = nullptr) {
    const mpi::RankInfo& info = ctx.info;
    const int threads = ctx.threads;
    const std::vector<protocol::HelloMsg>& hellos = ctx.hellos;
    // A movie's frame is timed from its own start; a single scene's from the job's.
    const Clock::time_point t_start = report != nullptr ? Clock::now() : timeline.start();
    protocol::StartMsg start;
    std::vector<std::uint8_t> scene_bytes;
    PreparedRender job;
    std::optional<StreamedPng> stream;
    std::exception_ptr output_error;
    std::optional<GuardedStream> guarded_stream;
    std::unique_ptr<FrameJob> frame;
    {
        if (loaded != nullptr) {
            job = std::move(loaded->job);
            timeline.mark_at("scene_loaded", loaded->loaded);
            timeline.mark_at("scene_encoded", loaded->encoded);
        } else {
            job = prepare_render(opt);
            timeline.mark("scene_loaded");
        }
        const std::uint64_t fingerprint =
            render_fingerprint(job.scene, job.scene.settings, build_id());
        const int workers = info.size - 1;
        // The PNG is encoded as its rows become complete, as fastrt's is, unless another output
        // needs the float film. The workers' tiles go out top to bottom and come back nearly in
        // that order, so the row assembler holds only the few tiles ahead of a gap.
        if (can_stream_png(opt)) {
            stream.emplace(job.png_path, job.scene.width, job.scene.height);
            guarded_stream.emplace(*stream, output_error);
        }
        frame = std::make_unique<FrameJob>(
            job.scene.width, job.scene.height, fingerprint, std::string(build_id()),
            frame_job_options(
                opt, default_tile_shape(job.scene.width, job.scene.height, std::max(1, workers)),
                kMpiProgram),
            guarded_stream ? &*guarded_stream : nullptr);
        if (workers > 0) refuse_oversized_tiles(frame->todo());
        scene_bytes = loaded != nullptr ? std::move(loaded->scene_bytes) : encode_scene(job.scene);
        start = mpi::start_message(scene_bytes.size());
        // The workers encode the PNG's pieces when every tile is whole pieces (the default
        // bands are): rank 0 then only writes them.
        const std::vector<Tile>& todo = frame->todo();
        if (stream && std::all_of(todo.begin(), todo.end(), [&](const Tile& t) {
                return t.width == job.scene.width &&
                       covers_whole_png_pieces(t.y0, t.height, job.scene.height);
            })) {
            start.result_form = protocol::ResultForm::PngPieces;
        }
        timeline.mark(loaded != nullptr ? "frame_opened" : "scene_encoded");
    }
    mpi::send_start(start, scene_bytes);
    if (info.size > 1) timeline.mark("scene_broadcast");
    if (ctx.load_next) ctx.load_next();
    std::vector<std::uint8_t>().swap(scene_bytes);  // the workers have it; rank 0 needs it no more
    if (opt.verbose && !opt.quiet) print_distributed_plan(kMpiProgram, job, *frame, info.size);
    const double setup_seconds = seconds_since(t_start);

    double frame_cpu_seconds = 0.0;
    StagedOutputs outputs;
    MasterOutcome outcome;
    try {
        outcome = render_frame(opt, job, *frame, stream ? &*stream : nullptr, info.size, threads,
                               timeline, frame_cpu_seconds, outputs, output_error);
    } catch (const StopRequested&) {
        outcome.complete = false;  // stopped while building the BVH, before the first tile
    }
    // A worker that got the stop signal first speaks for the job, as if rank 0 had got it.
    if (outcome.stop_signal != 0) request_stop(outcome.stop_signal);
    if (!outcome.complete) {
        frame->flush_for_interruption();
        if (stream) stream->finish_as_preview(frame->options().preview_path);
        print_interrupted(kMpiProgram, opt, *frame);
        if (outcome.unanswered > 0) abort_unanswered(outcome.unanswered, kExitInterrupted);
        // Every rank finalizes: a stop is not a crash.
        ctx.workers_ended = true;
        return FrameOutcome{kExitInterrupted, {}, seconds_since(t_start)};
    }
    if (outcome.workers_reported != MasterOutcome::TimePoint{}) {
        timeline.mark_at("workers_reported", outcome.workers_reported);
    }
    std::optional<ImageError> error;
    if (!opt.reference_path.empty()) error = reference_error(job, frame->film().image());
    // Every worker has reported: an output error is rank 0's alone to report, as fastrt does.
    try {
        if (output_error) std::rethrow_exception(output_error);
        if (!opt.stats_path.empty()) {
            timeline.mark("report");
            const int report_threads =
                info.size == 1 ? threads : static_cast<int>(hellos.back().threads);
            nlohmann::ordered_json j =
                stats_json(opt, job, *frame, report_threads, setup_seconds, outcome.frame_seconds,
                           seconds_since(t_start), error);
            ClusterReport cluster;
            cluster.ranks = info.size;
            cluster.setup_seconds = setup_seconds;
            cluster.master_cpu_seconds = cpu_seconds();
            cluster.master_cpu_seconds_during_frame = frame_cpu_seconds;
            cluster.master_png_cpu_seconds = guarded_stream ? guarded_stream->cpu_seconds() : 0.0;
            cluster.tiles = frame->done_tiles() + frame->resumed_tiles();
            cluster.tiles_resumed = frame->resumed_tiles();
            cluster.hellos = hellos;
            cluster.workers = outcome.workers;
            cluster.duplicates_issued = outcome.duplicates_issued;
            cluster.duplicates_wasted = outcome.duplicates_wasted;
            cluster.scene_bytes = start.scene_bytes;
            cluster.timeline = timeline.events();
            cluster.master_start_clock_ns = start_clock_ns(timeline.start());
            cluster.broadcast_chunks = mpi::ChunkPlan(start.scene_bytes, start.chunk_bytes).count();
            add_cluster_report(j, cluster);
            if (report != nullptr) {
                *report = std::move(j);
            } else {
                outputs.add_file(opt.stats_path, j.dump(2) + "\n");
            }
        }
        outputs.commit();
    } catch (const std::exception& e) {
        return FrameOutcome{report_error(kMpiProgram, e), {}, seconds_since(t_start)};
    }
    timeline.mark("outputs_written");
    if (outcome.unanswered > 0) abort_unanswered(outcome.unanswered, kExitOk);
    ctx.master_events.push_back(timeline.events());
    ctx.worker_stats.push_back(outcome.workers);
    if (opt.verbose && !opt.quiet) print_timelines(kMpiProgram, timeline, outcome.workers);
    if (!opt.quiet) {
        print_distributed_summary(kMpiProgram, job, *frame, outcome.frame_seconds);
        if (error) {
            print_reference_error(kMpiProgram, opt, job, *error, outcome.frame_seconds,
                                  frame->rays().total());
        }
    }
    return FrameOutcome{kExitOk, {}, seconds_since(t_start)};
}

// A movie's "job" block on fastrt-mpi: every rank's timeline, frame by frame, and the workers'
// idle time over the job.
nlohmann::ordered_json cluster_job_json(const MasterFrameContext& ctx, nlohmann::ordered_json job,
                                        double wall_seconds) {
    nlohmann::ordered_json ranks;
    nlohmann::ordered_json& master = ranks["rank 0"] = nlohmann::ordered_json::array();
    for (std::size_t k = 0; k < ctx.master_events.size(); ++k) {
        nlohmann::ordered_json f;
        f["frame"] = ctx.frame_numbers[k];
        f.update(timeline_json(ctx.master_events[k]));
        master.push_back(f);
    }
    const int workers = ctx.info.size - 1;
    for (int w = 0; w < workers; ++w) {
        nlohmann::ordered_json& rank = ranks["rank " + std::to_string(w + 1)] =
            nlohmann::ordered_json::array();
        for (std::size_t k = 0; k < ctx.worker_stats.size(); ++k) {
            nlohmann::ordered_json f;
            f["frame"] = ctx.frame_numbers[k];
            f.update(timeline_json(worker_timeline(ctx.worker_stats[k][std::size_t(w)])));
            rank.push_back(f);
        }
    }
    job["timeline"] = ranks;
    const double idle = movie_worker_idle_seconds(ctx.worker_stats);
    job["worker_idle_seconds"] = idle;
    job["worker_idle_fraction"] =
        workers > 0 && wall_seconds > 0.0 ? idle / (workers * wall_seconds) : 0.0;
    return job;
}

// A job's end for the workers waiting for a frame: they exit with `code`.
void send_job_end(int code) {
    protocol::StartMsg end;
    end.status = protocol::kStartJobDone;
    end.job_exit_code = code;
    mpi::send_start(end, {});
}

int run_master(const CliOptions& opt, const mpi::RankInfo& info, int threads,
               const std::vector<protocol::HelloMsg>& hellos, JobTimeline& timeline) {
    MasterFrameContext ctx{info, threads, hellos, timeline.start(), false, {}, {}, {}, {}};
    MoviePlan plan;
    try {
        refuse_mismatched_ranks(hellos, build_id());
        const std::string warning = pinned_ranks_warning(hellos);
        if (!warning.empty() && !opt.quiet)
            std::fprintf(stderr, "%s: %s\n", kMpiProgram, one_line(warning).c_str());
        plan = plan_movie(opt);
    } catch (const std::exception& e) {
        const int code = report_error(kMpiProgram, e);
        send_job_end(code);
        return code;
    }
    // With workers, a movie's next frame is loaded while they render the one before: asked for
    // by the frame loop, started once the frame before is broadcast, taken up in its turn (its
    // errors too, which the loop reports then, naming that frame).
    std::optional<std::pair<CliOptions, int>> next_asked;
    std::future<LoadedFrame> next_loading;
    int next_loading_number = 0;
    if (info.size > 1 && plan.movie) {
        ctx.load_next = [&] {
            if (!next_asked || next_loading.valid()) return;
            next_loading_number = next_asked->second;
            next_loading = std::async(std::launch::async, load_frame, next_asked->first);
            next_asked.reset();
        };
    }
    auto render = [&](const CliOptions& f, int number, nlohmann::ordered_json* report) {
        if (report == nullptr) return master_frame(f, ctx, timeline, report);
        // Each frame of a movie has a timeline of its own, from the job's start.
        JobTimeline frame_timeline(ctx.job_start);
        std::optional<LoadedFrame> loaded;
        if (next_loading.valid() && next_loading_number == number) {
            std::future<LoadedFrame> taken = std::move(next_loading);
            loaded = taken.get();  // its input error is this frame's
            frame_timeline.mark_at("frame_started", loaded->started);
        } else {
            frame_timeline.mark("frame_started");
        }
        const std::size_t before = ctx.master_events.size();
        FrameOutcome out =
            master_frame(f, ctx, frame_timeline, report, loaded ? &*loaded : nullptr);
        if (ctx.master_events.size() > before) ctx.frame_numbers.push_back(number);
        return out;
    };
    const MovieOutcome movie =
        run_movie_frames(opt, plan, kMpiProgram, render, [&](const CliOptions& next, int number) {
            if (ctx.load_next) next_asked.emplace(next, number);
        });
    // A frame loaded ahead for a job that ended first: waited for (its load stops at a stop
    // signal), its outcome dropped.
    if (next_loading.valid()) {
        try {
            next_loading.get();
        } catch (...) {  // NOLINT(bugprone-empty-catch): a frame not rendered has no error
        }
    }
    if (!ctx.workers_ended) send_job_end(movie.code);
    if (plan.movie && movie.finished && !opt.stats_path.empty()) {
        const double wall = seconds_since(ctx.job_start);
        try {
            write_movie_stats(opt.stats_path, movie.frames,
                              cluster_job_json(ctx, movie_job_json(movie, plan, wall), wall));
        } catch (const std::exception& e) {
            return report_error(kMpiProgram, e);
        }
    }
    return movie.code;
}

// One frame on a worker, from its start message on: the scene, the BVH, the tiles. The scene is
// dropped before the next frame's start message is awaited: one frame is held at a time.
WorkerEnd::Ending worker_frame(const protocol::StartMsg& start, int threads,
                               JobTimeline& timeline) {
    auto mark = [&](protocol::WorkerEvent e) {
        timeline.mark(protocol::kWorkerEventNames[static_cast<int>(e)]);
    };
    mark(protocol::WorkerEvent::StartReceived);
    std::vector<std::uint8_t> bytes;
    mpi::receive_scene(start, bytes);
    mark(protocol::WorkerEvent::SceneReceived);
    WorkerEnd::Ending ending = WorkerEnd::Ending::Finished;
    try {
        Scene scene = decode_scene(bytes);
        std::vector<std::uint8_t>().swap(bytes);  // the scene is held once, by the context
        mark(protocol::WorkerEvent::SceneDecoded);
        const RenderSettings settings = scene.settings;
        const int width = scene.width;
        const int height = scene.height;
        const RenderContext context(std::move(scene), settings);
        TileRenderer renderer(context, threads);
        mark(protocol::WorkerEvent::BvhBuilt);
        std::optional<TilePngEncoder> png;
        if (start.result_form == protocol::ResultForm::PngPieces)
            png.emplace(width, height, renderer);
        protocol::WorkerStatsMsg stats = worker_stats_from(timeline);
        // The frame before's tile and stop moments are not this frame's.
        for (const protocol::WorkerEvent e :
             {protocol::WorkerEvent::FirstTileStarted, protocol::WorkerEvent::LastTileSent,
              protocol::WorkerEvent::StopReceived}) {
            stats.event_seconds[static_cast<int>(e)] = -1.0;
        }
        ending =
            run_worker_loop(renderer, png ? &*png : nullptr, stop_signal, stats, timeline.start())
                .ending;
    } catch (const StopRequested& stop) {
        // Stopped while decoding or building the BVH: the master still decides how the job
        // ends, and counts this worker's stats.
        ending =
            end_stopped_worker(stop.signal(), worker_stats_from(timeline), timeline.start()).ending;
    }
    return ending;
}

int run_worker(const mpi::RankInfo& info, int threads, JobTimeline& timeline) {
    WorkerEnd::Ending ending = WorkerEnd::Ending::Finished;
    for (;;) {
        const protocol::StartMsg start = mpi::receive_start_message();
        if (start.status == protocol::kStartJobDone) return start.job_exit_code;
        if (start.status != protocol::kStartOk) return start.status;
        ending = worker_frame(start, threads, timeline);
        if (ending != WorkerEnd::Ending::Finished) break;
    }
    if (ending == WorkerEnd::Ending::Unanswered) {
        std::fprintf(stderr,
                     "%s: rank %d: stopped by %s; rank 0 did not answer within %.0f s; ending "
                     "the job with MPI_Abort\n",
                     kMpiProgram, info.rank, signal_name(stop_signal()),
                     protocol::kMasterAnswerSeconds);
        mpi::abort_job(kExitInterrupted);
    }
    return kExitInterrupted;  // halted
}

}  // namespace

int run_rank(const CliOptions& opt, const mpi::RankInfo& info, JobTimeline& timeline) {
    install_stop_signal_handlers();
    const int threads =
        threads_per_rank(opt.threads, info.node_workers, current_thread_environment());
    const protocol::HelloMsg hello =
        make_hello(threads, affinity_cpu_count(), info.node_workers, build_id(), host_name());
    const std::vector<protocol::HelloMsg> hellos = mpi::gather_hellos(hello);
    timeline.mark(protocol::kWorkerEventNames[static_cast<int>(protocol::WorkerEvent::Hellos)]);
    return info.rank == protocol::kMasterRank ? run_master(opt, info, threads, hellos, timeline)
                                              : run_worker(info, threads, timeline);
}

}  // namespace fastrt
