#include "mpi/master_loop.h"

#include <chrono>

#include "mpi/mpi_util.h"
#include "mpi/tile_message.h"

namespace fastrt {
namespace {

void send_assignment(MPI_Comm comm, int worker, std::int32_t tile_id, const Tile& tile) {
    protocol::AssignMsg msg;
    msg.tile_id = tile_id;
    msg.tile = tile;
    // Small enough to go eagerly: MPI_Send returns at once, no receive needs to be posted.
    FASTRT_MPI_CALL(MPI_Send(&msg, sizeof msg, MPI_BYTE, worker + 1,
                             protocol::tag(protocol::Tag::Assign), comm));
}

}  // namespace

MasterOutcome run_master_loop(int workers, FrameJob& job, const SchedulerOptions& options,
                              const std::function<bool()>& interrupted,
                              const std::function<void(const MasterOutcome&)>& on_frame_complete) {
    using Clock = std::chrono::steady_clock;
    const MPI_Comm comm = MPI_COMM_WORLD;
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
            if (out.first_tile_sent == MasterOutcome::TimePoint{}) {
                out.first_tile_sent = Clock::now();
            }
        }
        if (scheduler.finished() && scheduler.in_flight(w) == 0) {
            send_assignment(comm, w, protocol::kStopTile, Tile{});
            stopped[w] = true;
        }
    };
    // A stop request (here or on a worker): every worker not yet stopped is told, and the loop
    // waits a bounded time for their stats, taking the results still on their way.
    bool halting = false;
    Clock::time_point halt_deadline{};
    auto halt = [&] {
        if (halting) return;
        halting = true;
        out.halted = true;
        for (int w = 0; w < workers; ++w) {
            if (stopped[w]) continue;
            send_assignment(comm, w, protocol::kHaltTile, Tile{});
            stopped[w] = true;
        }
        halt_deadline =
            Clock::now() + std::chrono::duration_cast<Clock::duration>(
                               std::chrono::duration<double>(protocol::kHaltAnswerSeconds));
    };
    auto give_up = [&] { return halting ? Clock::now() >= halt_deadline : interrupted(); };
    auto check_frame_done = [&] {
        if (frame_done || !scheduler.finished()) return;
        frame_done = true;
        out.frame_seconds = now();
        if (out.first_tile_sent != MasterOutcome::TimePoint{}) {
            out.last_tile_received = Clock::now();
        }
        out.complete = true;
        // The stops first: a worker with nothing left should not wait for rank 0's final work.
        for (int w = 0; w < workers; ++w) serve(w);
        out.stops_sent = Clock::now();
        job.finish_progress();
        if (on_frame_complete) on_frame_complete(out);
    };

    check_frame_done();  // a resumed frame may have nothing left
    for (int w = 0; w < workers; ++w) serve(w);

    std::vector<std::uint8_t> buffer;
    while (reports < workers) {
        if (!halting && interrupted()) halt();
        MPI_Message message;
        MPI_Status status;
        if (!mpi::wait_for_message(comm, MPI_ANY_SOURCE, MPI_ANY_TAG, message, status, give_up)) {
            if (!halting) {
                halt();
                continue;
            }
            out.unanswered = workers - reports;
            break;
        }
        const int w = status.MPI_SOURCE - 1;
        if (status.MPI_TAG == protocol::tag(protocol::Tag::Result)) {
            buffer.resize(static_cast<std::size_t>(mpi::message_bytes(status)));
            FASTRT_MPI_CALL(MPI_Mrecv(buffer.data(), static_cast<int>(buffer.size()), MPI_BYTE,
                                      &message, MPI_STATUS_IGNORE));
            const mpi::TileMessage m = mpi::unpack_tile_message(buffer.data(), buffer.size());
            if (scheduler.complete(m.tile_id, w, now())) job.accept(m.result, m.render_seconds);
            if (halting) continue;  // the tile joins the checkpoint; nothing more goes out
            check_frame_done();
            // Any worker may now be idle with something to do (a duplicate, or the stop).
            for (int v = 0; v < workers; ++v) serve(v);
        } else if (status.MPI_TAG == protocol::tag(protocol::Tag::Stats)) {
            protocol::WorkerStatsMsg stats;
            FASTRT_MPI_CALL(MPI_Mrecv(&stats, sizeof stats, MPI_BYTE, &message, MPI_STATUS_IGNORE));
            if (w >= 0 && w < workers && !reported[w]) {
                out.workers[w] = stats;
                reported[w] = true;
                ++reports;
                if (reports == workers) out.workers_reported = Clock::now();
            }
        } else if (status.MPI_TAG == protocol::tag(protocol::Tag::Interrupt)) {
            protocol::StopNoticeMsg notice;
            FASTRT_MPI_CALL(
                MPI_Mrecv(&notice, sizeof notice, MPI_BYTE, &message, MPI_STATUS_IGNORE));
            if (out.stop_signal == 0) out.stop_signal = notice.signal;
            halt();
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
