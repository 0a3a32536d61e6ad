#include "mpi/master_loop.h"

#include <chrono>
#include <cstring>
#include <string>

#include "mpi/mpi_util.h"

namespace fastrt {
namespace {

constexpr int kAssignTag = static_cast<int>(protocol::Tag::Assign);
constexpr int kResultTag = static_cast<int>(protocol::Tag::Result);
constexpr int kStatsTag = static_cast<int>(protocol::Tag::Stats);

void send_assignment(MPI_Comm comm, int worker, std::int32_t tile_id, const Tile& tile) {
    protocol::AssignMsg msg;
    msg.tile_id = tile_id;
    msg.tile = tile;
    // Small enough to go eagerly: MPI_Send returns at once, no receive needs to be posted.
    FASTRT_MPI_CALL(MPI_Send(&msg, sizeof msg, MPI_BYTE, worker + 1, kAssignTag, comm));
}

// Unpacks a Result message; throws MpiError when its size does not match its header (a
// corrupt or foreign message must not write outside the film).
TileResult unpack_result(const std::vector<std::uint8_t>& buf, std::int32_t& tile_id,
                         double& render_seconds) {
    protocol::ResultHeader header;
    if (buf.size() < sizeof header) throw mpi::MpiError("short result message");
    std::memcpy(&header, buf.data(), sizeof header);
    const std::size_t n = header.tile.pixel_count();
    if (buf.size() != sizeof header + n * sizeof(Vec3) + n) {
        throw mpi::MpiError("result message of " + std::to_string(buf.size()) +
                            " bytes does not match its tile");
    }
    TileResult r;
    r.tile = header.tile;
    r.stats = header.stats;
    r.pixels.resize(n);
    r.refined.resize(n);
    std::memcpy(r.pixels.data(), buf.data() + sizeof header, n * sizeof(Vec3));
    std::memcpy(r.refined.data(), buf.data() + sizeof header + n * sizeof(Vec3), n);
    tile_id = header.tile_id;
    render_seconds = header.render_seconds;
    return r;
}

}  // namespace

MasterOutcome run_master_loop(MPI_Comm comm, int workers, FrameJob& job,
                              const SchedulerOptions& options,
                              const std::function<bool()>& interrupted,
                              const std::function<void(double)>& on_frame_complete) {
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    auto now = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };

    TileScheduler scheduler(job.todo(), workers, options);
    MasterOutcome out;
    out.workers.resize(workers);
    std::vector<bool> stopped(workers, false);
    std::vector<bool> reported(workers, false);
    int reports = 0;
    bool frame_done = false;

    // Give every worker what the scheduler allows; stop the ones with nothing left to do.
    auto serve = [&](int w) {
        if (stopped[w]) return;
        while (const std::optional<int> id = scheduler.next_tile(w, now())) {
            send_assignment(comm, w, *id, scheduler.tile(*id));
        }
        if (scheduler.finished() && scheduler.in_flight(w) == 0) {
            send_assignment(comm, w, -1, Tile{});
            stopped[w] = true;
        }
    };
    auto check_frame_done = [&] {
        if (frame_done || !scheduler.finished()) return;
        frame_done = true;
        out.frame_seconds = now();
        out.complete = true;
        job.finish_progress();
        if (on_frame_complete) on_frame_complete(out.frame_seconds);
    };

    check_frame_done();  // a resumed frame may have nothing left
    for (int w = 0; w < workers; ++w) serve(w);

    std::vector<std::uint8_t> buffer;
    while (reports < workers) {
        MPI_Message message;
        MPI_Status status;
        if (!mpi::wait_for_message(comm, MPI_ANY_SOURCE, MPI_ANY_TAG, message, status,
                                   interrupted)) {
            out.complete = frame_done;
            break;
        }
        const int w = status.MPI_SOURCE - 1;
        if (status.MPI_TAG == kResultTag) {
            buffer.resize(static_cast<std::size_t>(mpi::message_bytes(status)));
            FASTRT_MPI_CALL(MPI_Mrecv(buffer.data(), static_cast<int>(buffer.size()), MPI_BYTE,
                                      &message, MPI_STATUS_IGNORE));
            std::int32_t tile_id = -1;
            double render_seconds = 0.0;
            const TileResult result = unpack_result(buffer, tile_id, render_seconds);
            if (scheduler.complete(tile_id, w, now())) job.accept(result, render_seconds);
            check_frame_done();
            // Any worker may now be idle with something to do (a duplicate, or the stop).
            for (int v = 0; v < workers; ++v) serve(v);
        } else if (status.MPI_TAG == kStatsTag) {
            protocol::WorkerStatsMsg stats;
            FASTRT_MPI_CALL(MPI_Mrecv(&stats, sizeof stats, MPI_BYTE, &message, MPI_STATUS_IGNORE));
            if (w >= 0 && w < workers && !reported[w]) {
                out.workers[w] = stats;
                reported[w] = true;
                ++reports;
            }
        } else {
            // Not part of the protocol: drain it so it cannot block the sender.
            buffer.resize(static_cast<std::size_t>(mpi::message_bytes(status)));
            FASTRT_MPI_CALL(MPI_Mrecv(buffer.data(), static_cast<int>(buffer.size()), MPI_BYTE,
                                      &message, MPI_STATUS_IGNORE));
        }
    }
    out.duplicates_issued = scheduler.duplicates_issued();
    out.duplicates_wasted = scheduler.duplicates_wasted();
    return out;
}

}  // namespace fastrt
