#include "mpi/worker_loop.h"

#include <chrono>
#include <deque>
#include <vector>

#include "common/base/stop_request.h"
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

// The master's assignments as they arrive, and whether its stop or halt has come.
class Inbox {
  public:
    Inbox(protocol::WorkerStatsMsg& stats, Clock::time_point start)
        : stats_(stats), start_(start) {}

    void receive(MPI_Message& msg) {
        protocol::AssignMsg a;
        FASTRT_MPI_CALL(MPI_Mrecv(&a, sizeof a, MPI_BYTE, &msg, MPI_STATUS_IGNORE));
        if (a.tile_id >= 0) {
            if (!halted) queue.push_back(a);
            return;
        }
        if (a.tile_id == protocol::kHaltTile) {
            halted = true;
            queue.clear();  // the checkpoint has what was done; the rest is the next run's
        } else {
            stopping = true;
        }
        stats_.event_seconds[static_cast<int>(protocol::WorkerEvent::StopReceived)] =
            seconds(Clock::now() - start_);
    }

    // Takes every assignment that has arrived, without waiting.
    void take_arrived(MPI_Comm comm) {
        for (;;) {
            int found = 0;
            MPI_Message msg;
            MPI_Status status;
            FASTRT_MPI_CALL(MPI_Improbe(protocol::kMasterRank, protocol::tag(protocol::Tag::Assign),
                                        comm, &found, &msg, &status));
            if (!found) return;
            receive(msg);
        }
    }

    bool answered() const { return stopping || halted; }

    std::deque<protocol::AssignMsg> queue;
    bool stopping = false;  // kStopTile: the frame is done
    bool halted = false;    // kHaltTile: the job was stopped

  private:
    protocol::WorkerStatsMsg& stats_;
    Clock::time_point start_;
};

// The end of every worker: after a stop signal of its own, the notice to the master and its
// answer (the assignments before it are dropped); the results still in flight; the stats, the
// last message, which the master counts. Bounded by kMasterAnswerSeconds throughout.
WorkerEnd end_worker(MPI_Comm comm, Inbox& inbox, std::deque<PendingSend>& sends,
                     const protocol::WorkerStatsMsg& stats, int signal) {
    const auto deadline =
        Clock::now() + std::chrono::duration_cast<Clock::duration>(
                           std::chrono::duration<double>(protocol::kMasterAnswerSeconds));
    auto late = [&] { return Clock::now() >= deadline; };
    WorkerEnd end;
    end.stats = stats;
    if (!inbox.answered()) {
        protocol::StopNoticeMsg notice;
        notice.signal = signal;
        // Small enough to go eagerly, as the assignments do.
        FASTRT_MPI_CALL(MPI_Send(&notice, sizeof notice, MPI_BYTE, protocol::kMasterRank,
                                 protocol::tag(protocol::Tag::Interrupt), comm));
        while (!inbox.answered()) {
            MPI_Message msg;
            MPI_Status status;
            if (!mpi::wait_for_message(comm, protocol::kMasterRank,
                                       protocol::tag(protocol::Tag::Assign), msg, status, late)) {
                end.ending = WorkerEnd::Ending::Unanswered;
                return end;
            }
            inbox.receive(msg);
        }
        inbox.queue.clear();
    }
    // Results already rendered are never dropped: the master takes them even while it stops.
    for (PendingSend& s : sends) {
        if (!mpi::wait_for_request(s.request, late)) {
            end.ending = WorkerEnd::Ending::Unanswered;
            return end;
        }
    }
    FASTRT_MPI_CALL(MPI_Send(&end.stats, sizeof end.stats, MPI_BYTE, protocol::kMasterRank,
                             protocol::tag(protocol::Tag::Stats), comm));
    end.ending = inbox.halted ? WorkerEnd::Ending::Halted : WorkerEnd::Ending::Finished;
    return end;
}

}  // namespace

WorkerEnd run_worker_loop(TileRenderer& renderer, TilePngEncoder* png,
                          const std::function<int()>& stop_signal, protocol::WorkerStatsMsg stats,
                          Clock::time_point start) {
    const MPI_Comm comm = MPI_COMM_WORLD;
    auto mark = [&](protocol::WorkerEvent e) {
        stats.event_seconds[static_cast<int>(e)] = seconds(Clock::now() - start);
    };
    auto interrupted = [&] { return stop_signal() != 0; };
    Inbox inbox(stats, start);
    std::deque<PendingSend> sends;

    while (true) {
        inbox.take_arrived(comm);
        if (inbox.halted || interrupted()) break;
        if (inbox.queue.empty()) {
            if (inbox.stopping) break;
            const auto t0 = Clock::now();
            MPI_Message msg;
            MPI_Status status;
            const bool got = mpi::wait_for_message(comm, protocol::kMasterRank,
                                                   protocol::tag(protocol::Tag::Assign), msg,
                                                   status, interrupted);
            stats.idle_seconds += seconds(Clock::now() - t0);
            if (!got) break;
            inbox.receive(msg);
            continue;
        }

        const protocol::AssignMsg job = inbox.queue.front();
        inbox.queue.pop_front();
        if (stats.tiles == 0) mark(protocol::WorkerEvent::FirstTileStarted);
        const auto t0 = Clock::now();
        TileResult result;
        try {
            result = renderer.render(job.tile);
        } catch (const StopRequested&) {
            break;  // the tile in hand is dropped: it is not in the checkpoint
        }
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
    return end_worker(comm, inbox, sends, stats, stop_signal());
}

WorkerEnd end_stopped_worker(int signal, protocol::WorkerStatsMsg stats, Clock::time_point start) {
    Inbox inbox(stats, start);
    std::deque<PendingSend> none;
    return end_worker(MPI_COMM_WORLD, inbox, none, stats, signal);
}

}  // namespace fastrt
