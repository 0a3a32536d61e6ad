#include "mpi/worker_loop.h"

#include <chrono>
#include <cstring>
#include <deque>
#include <vector>

#include "mpi/mpi_util.h"

namespace fastrt {
namespace {

using Clock = std::chrono::steady_clock;
constexpr int kMaster = 0;
constexpr int kAssignTag = static_cast<int>(protocol::Tag::Assign);
constexpr int kResultTag = static_cast<int>(protocol::Tag::Result);
constexpr int kStatsTag = static_cast<int>(protocol::Tag::Stats);

double seconds(Clock::duration d) {
    return std::chrono::duration<double>(d).count();
}

// Header, pixels and refinement mask in one buffer: one message per tile.
std::vector<std::uint8_t> pack_result(std::int32_t tile_id, const TileResult& r,
                                      double render_seconds) {
    protocol::ResultHeader header;
    header.tile_id = tile_id;
    header.tile = r.tile;
    header.stats = r.stats;
    header.render_seconds = render_seconds;
    const std::size_t pixel_bytes = r.pixels.size() * sizeof(Vec3);
    std::vector<std::uint8_t> buf(sizeof header + pixel_bytes + r.refined.size());
    std::memcpy(buf.data(), &header, sizeof header);
    std::memcpy(buf.data() + sizeof header, r.pixels.data(), pixel_bytes);
    std::memcpy(buf.data() + sizeof header + pixel_bytes, r.refined.data(), r.refined.size());
    return buf;
}

struct PendingSend {
    MPI_Request request;
    std::vector<std::uint8_t> buffer;  // must outlive the send
};

}  // namespace

protocol::WorkerStatsMsg run_worker_loop(MPI_Comm comm, TileRenderer& renderer,
                                         const std::function<bool()>& interrupted) {
    static_assert(sizeof(Vec3) == 3 * sizeof(float), "pixels travel as packed float RGB");
    protocol::WorkerStatsMsg stats;
    std::deque<protocol::AssignMsg> queue;
    std::deque<PendingSend> sends;
    bool stopping = false;

    auto receive = [&](MPI_Message& msg) {
        protocol::AssignMsg a;
        FASTRT_MPI_CALL(MPI_Mrecv(&a, sizeof a, MPI_BYTE, &msg, MPI_STATUS_IGNORE));
        if (a.tile_id < 0) {
            stopping = true;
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
            FASTRT_MPI_CALL(MPI_Improbe(kMaster, kAssignTag, comm, &found, &msg, &status));
            if (!found) break;
            receive(msg);
        }
        if (interrupted()) break;
        if (queue.empty()) {
            if (stopping) break;
            const auto t0 = Clock::now();
            MPI_Message msg;
            MPI_Status status;
            const bool got =
                mpi::wait_for_message(comm, kMaster, kAssignTag, msg, status, interrupted);
            stats.idle_seconds += seconds(Clock::now() - t0);
            if (!got) break;
            receive(msg);
            continue;
        }

        const protocol::AssignMsg job = queue.front();
        queue.pop_front();
        const auto t0 = Clock::now();
        const TileResult result = renderer.render(job.tile);
        const double busy = seconds(Clock::now() - t0);
        stats.busy_seconds += busy;
        stats.tiles += 1;
        stats.rays += result.stats;

        // Keep at most two results in flight: completing the older one bounds memory.
        while (sends.size() >= 2) {
            FASTRT_MPI_CALL(MPI_Wait(&sends.front().request, MPI_STATUS_IGNORE));
            sends.pop_front();
        }
        sends.push_back(PendingSend{MPI_REQUEST_NULL, pack_result(job.tile_id, result, busy)});
        PendingSend& s = sends.back();
        stats.bytes_sent += s.buffer.size();
        FASTRT_MPI_CALL(MPI_Isend(s.buffer.data(), static_cast<int>(s.buffer.size()), MPI_BYTE,
                                  kMaster, kResultTag, comm, &s.request));
    }

    for (PendingSend& s : sends) {
        mpi::wait_for_request(s.request, {});  // results already rendered are never dropped
    }
    if (!stopping) return stats;  // interrupted: the master ends the job
    FASTRT_MPI_CALL(MPI_Send(&stats, sizeof stats, MPI_BYTE, kMaster, kStatsTag, comm));
    return stats;
}

}  // namespace fastrt
