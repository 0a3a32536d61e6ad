// fastrt-mpi's start and end on MPI_COMM_WORLD: MPI's initialization, the ranks, the start-up
// collectives of mpi/protocol.h (steps 1 to 3, in this order on every rank: the hello gather,
// the start broadcast, the scene broadcast in chunks), the abort. What the ranks do with them
// (check the hellos, load or decode the scene) is the caller's. Like the loops' headers, this
// one includes no mpi.h: MPI stays inside src/mpi.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mpi/protocol.h"

namespace fastrt::mpi {

// Initializes MPI for ranks whose render threads never call it (MPI_THREAD_FUNNELED), with
// errors returned rather than fatal so that FASTRT_MPI_CALL can report them. False, after a
// line on stderr, when MPI could not start; calls MPI_Abort when the library offers no
// MPI_THREAD_FUNNELED.
bool init_funneled(int& argc, char**& argv, const char* program);

// What init_funneled chose for MPI's start-up, for --verbose: "every rank on this node: pml
// ob1, no hwloc I/O discovery", a setting of the user's kept, or Open MPI's own choices.
const std::string& start_up_settings();

// MPI_Finalize, at a clean end.
void finalize();

// This process's rank in MPI_COMM_WORLD (0 when it cannot be asked).
int world_rank();

struct RankInfo {
    int rank = 0;
    int size = 1;
    int node_workers = 0;  // worker ranks on this rank's node (rank 0 renders only alone)
};

RankInfo query_ranks();

// Step 1. Rank 0 gets every rank's hello, index = rank; the others get an empty vector.
std::vector<protocol::HelloMsg> gather_hellos(const protocol::HelloMsg& mine);

// Rank 0's start message for an encoded scene of `scene_bytes` bytes, with the chunk size of
// the scene broadcast (kMaxChunkBytes, or kChunkBytesVariable's value). Throws
// std::invalid_argument for a malformed kChunkBytesVariable.
protocol::StartMsg start_message(std::uint64_t scene_bytes);

// Steps 2 and 3 on rank 0: `start`, then, when its status is kStartOk, the scene.
void send_start(const protocol::StartMsg& start, const std::vector<std::uint8_t>& scene);

// Step 2 on every other rank: the start message (it comes once rank 0 has loaded the scene).
protocol::StartMsg receive_start_message();

// Step 3 on every other rank, after a start message with status kStartOk: the scene.
void receive_scene(const protocol::StartMsg& start, std::vector<std::uint8_t>& scene);

// Ends every rank of the job with `code` (MPI_Abort); for when a rank cannot go on or must not
// wait for the others.
[[noreturn]] void abort_job(int code);

}  // namespace fastrt::mpi
