#include "mpi/worker_loop.h"

#include <chrono>
#include <deque>
#include <vector>

#include "mpi/mpi_util.h"
#include "mpi/tile_message.h"

namespace fastrt {
namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::duration d) {
    return std::chrono::duration<double>(d).count();
}

struct PendingSend {
    MPI_Request request;
    std::vector<std::uint8_t> buffer;  // must outlive the send
};

}  // namespace

protocol::WorkerStatsMsg run_worker_loop(TileRenderer& renderer, TilePngEncoder* png,
                                         const std::function<bool()>& interrupted,
                                         protocol::WorkerStatsMsg stats, Clock::time_point start) {
    const MPI_Comm comm = MPI_COMM_WORLD;
    auto mark = [&](protocol::WorkerEvent e) {
        stats.event_seconds[static_cast<int>(e)] = seconds(Clock::now() - start);
    };
    std::deque<protocol::AssignMsg> queue;
    std::deque<PendingSend> sends;
    bool stopping = false;

    auto receive = [&](MPI_Message& msg) {
        protocol::AssignMsg a;
        FASTRT_MPI_CALL(MPI_Mrecv(&a, sizeof a, MPI_BYTE, &msg, MPI_STATUS_IGNORE));
        if (a.tile_id < 0) {
            stopping = true;
            mark(protocol::WorkerEvent::StopReceived);
        } else {
            queue.push_back(a);
        }
    };

    while (true) {
        // Take every assignment that has arrived, without waiting.
        for (;;) {
            int found = 0;
            MPI_Message msg;
            MPI_Status status;
            FASTRT_MPI_CALL(MPI_Improbe(protocol::kMasterRank, protocol::tag(protocol::Tag::Assign),
                                        comm, &found, &msg, &status));
            if (!found) break;
            receive(msg);
        }
        if (interrupted()) break;
        if (queue.empty()) {
            if (stopping) break;
            const auto t0 = Clock::now();
            MPI_Message msg;
            MPI_Status status;
            const bool got = mpi::wait_for_message(comm, protocol::kMasterRank,
                                                   protocol::tag(protocol::Tag::Assign), msg,
                                                   status, interrupted);
            stats.idle_seconds += seconds(Clock::now() - t0);
            if (!got) break;
            receive(msg);
            continue;
        }

        const protocol::AssignMsg job = queue.front();
        queue.pop_front();
        if (stats.tiles == 0) mark(protocol::WorkerEvent::FirstTileStarted);
        const auto t0 = Clock::now();
        TileResult result = renderer.render(job.tile);
        if (png) png->encode(result);
        const double busy = seconds(Clock::now() - t0);
        stats.busy_seconds += busy;
        stats.tiles += 1;
        stats.rays += result.stats;

        // Keep at most two results in flight: completing the older one bounds memory.
        while (sends.size() >= 2) {
            FASTRT_MPI_CALL(MPI_Wait(&sends.front().request, MPI_STATUS_IGNORE));
            sends.pop_front();
        }
        sends.push_back(
            PendingSend{MPI_REQUEST_NULL, mpi::pack_tile_message(job.tile_id, result, busy)});
        PendingSend& s = sends.back();
        stats.bytes_sent += s.buffer.size();
        FASTRT_MPI_CALL(MPI_Isend(s.buffer.data(), static_cast<int>(s.buffer.size()), MPI_BYTE,
                                  protocol::kMasterRank, protocol::tag(protocol::Tag::Result), comm,
                                  &s.request));
        mark(protocol::WorkerEvent::LastTileSent);
    }

    for (PendingSend& s : sends) {
        mpi::wait_for_request(s.request, {});  // results already rendered are never dropped
    }
    if (!stopping) return stats;  // interrupted: the master ends the job
    FASTRT_MPI_CALL(MPI_Send(&stats, sizeof stats, MPI_BYTE, protocol::kMasterRank,
                             protocol::tag(protocol::Tag::Stats), comm));
    return stats;
}

}  // namespace fastrt
