// The hello every rank sends at start (mpi/protocol.h) and what rank 0 checks in them. Pure
// functions, so the refusals are unit-tested without MPI.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "mpi/protocol.h"

namespace fastrt {

// This rank's hello: its thread count, affinity CPUs, worker ranks on its node, the hash of
// its build_id and its host name (cut to fit).
protocol::HelloMsg make_hello(int threads, int affinity_cpus, int node_workers,
                              std::string_view build_id, std::string_view host);

// Throws std::invalid_argument naming the first rank that speaks another protocol version or
// runs another build than rank 0 (hellos[0]); `build_id` is rank 0's, for the message.
void refuse_mismatched_ranks(const std::vector<protocol::HelloMsg>& hellos,
                             std::string_view build_id);

// One warning line (empty when none applies) for rendering ranks whose affinity mask holds
// fewer CPUs than they have threads: mpirun binds each rank to one core when np <= 2.
std::string pinned_ranks_warning(const std::vector<protocol::HelloMsg>& hellos);

}  // namespace fastrt
