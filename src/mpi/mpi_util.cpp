#include "mpi/mpi_util.h"

#include <time.h>

#include "mpi/chunk_plan.h"

namespace fastrt::mpi {
namespace {

// First probes come back quickly (a reply is often already on its way), later ones back off
// to 2 ms so an idle rank costs about 1% of a core. Workers hold two tiles, so the added
// latency is hidden behind the tile they are rendering.
void backoff_sleep(int attempt) {
    const long ns = attempt < 10 ? 100'000L : 2'000'000L;
    const timespec ts{0, ns};
    nanosleep(&ts, nullptr);
}

}  // namespace

void check(int err, const char* call, const char* file, int line) {
    if (err == MPI_SUCCESS) return;
    char text[MPI_MAX_ERROR_STRING] = {};
    int len = 0;
    MPI_Error_string(err, text, &len);
    throw MpiError(std::string(call) + " failed at " + file + ":" + std::to_string(line) + ": " +
                   std::string(text, static_cast<std::size_t>(len)));
}

bool wait_for_message(MPI_Comm comm, int source, int tag, MPI_Message& message, MPI_Status& status,
                      const std::function<bool()>& interrupted) {
    for (int attempt = 0;; ++attempt) {
        int found = 0;
        FASTRT_MPI_CALL(MPI_Improbe(source, tag, comm, &found, &message, &status));
        if (found) return true;
        if (interrupted && interrupted()) return false;
        backoff_sleep(attempt);
    }
}

bool wait_for_request(MPI_Request& request, const std::function<bool()>& interrupted) {
    for (int attempt = 0;; ++attempt) {
        int done = 0;
        FASTRT_MPI_CALL(MPI_Test(&request, &done, MPI_STATUS_IGNORE));
        if (done) return true;
        if (interrupted && interrupted()) return false;
        backoff_sleep(attempt);
    }
}

int message_bytes(const MPI_Status& status) {
    int count = 0;
    FASTRT_MPI_CALL(MPI_Get_count(&status, MPI_BYTE, &count));
    return count;
}

void broadcast_bytes(MPI_Comm comm, int root, std::uint8_t* data, std::uint64_t size,
                     std::uint64_t chunk_bytes) {
    const ChunkPlan plan(size, chunk_bytes);
    for (std::uint64_t i = 0; i < plan.count(); ++i) {
        const Chunk c = plan.chunk(i);
        FASTRT_MPI_CALL(MPI_Bcast(data + c.offset, c.bytes, MPI_BYTE, root, comm));
    }
}

}  // namespace fastrt::mpi
