// MPI plumbing inside src/mpi (the only header with mpi.h): checked calls that name the call
// and MPI's own error string, waits that sleep instead of spinning a core, broadcasts of any
// size.
#pragma once

#include <mpi.h>

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>

namespace fastrt::mpi {

class MpiError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// Throws MpiError("MPI_Send(...) failed at file:line: <MPI_Error_string>") unless MPI_SUCCESS.
void check(int err, const char* call, const char* file, int line);

#define FASTRT_MPI_CALL(call) ::fastrt::mpi::check((call), #call, __FILE__, __LINE__)

// Waits for a message matching (source, tag) and returns its handle for MPI_Mrecv. Open MPI's
// blocking calls spin at 100% of a core, so this probes with MPI_Improbe and sleeps between
// probes (at most ~1 ms of added latency, ~1% CPU while idle). Returns false, without a
// message, as soon as `interrupted()` is true.
bool wait_for_message(MPI_Comm comm, int source, int tag, MPI_Message& message, MPI_Status& status,
                      const std::function<bool()>& interrupted);

// Completes `request` the same way (test, then sleep). Returns false when interrupted.
bool wait_for_request(MPI_Request& request, const std::function<bool()>& interrupted);

// Number of bytes in a probed message.
int message_bytes(const MPI_Status& status);

// MPI_Bcast of `size` bytes from `root` in chunks of at most `chunk_bytes` (mpi/chunk_plan.h),
// so that no count passes INT_MAX. Every rank passes the same size and chunk.
void broadcast_bytes(MPI_Comm comm, int root, std::uint8_t* data, std::uint64_t size,
                     std::uint64_t chunk_bytes);

}  // namespace fastrt::mpi
