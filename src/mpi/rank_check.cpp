#include "mpi/rank_check.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string_view>

#include "common/base/hash.h"
#include "common/base/message_text.h"

namespace fastrt {

protocol::HelloMsg make_hello(int threads, int affinity_cpus, int node_workers,
                              std::string_view build_id, std::string_view host) {
    protocol::HelloMsg h;
    h.threads = static_cast<std::uint32_t>(threads);
    h.affinity_cpus = static_cast<std::uint32_t>(affinity_cpus);
    h.node_workers = static_cast<std::uint32_t>(node_workers);
    h.build_hash = hash_bytes(build_id.data(), build_id.size());
    host.copy(h.host, std::min(host.size(), sizeof h.host - 1));
    return h;
}

void refuse_mismatched_ranks(const std::vector<protocol::HelloMsg>& hellos,
                             std::string_view build_id) {
    for (std::size_t r = 1; r < hellos.size(); ++r) {
        // The host name arrives from the worker: bounded by its array, and escaped.
        const std::string_view host(hellos[r].host,
                                    ::strnlen(hellos[r].host, sizeof hellos[r].host));
        const std::string who = "rank " + std::to_string(r) + " on " + printable(host);
        if (hellos[r].version != protocol::kVersion) {
            throw std::invalid_argument(who + " speaks protocol " +
                                        std::to_string(hellos[r].version) + ", rank 0 speaks " +
                                        std::to_string(protocol::kVersion));
        }
        if (hellos[r].build_hash != hellos[0].build_hash) {
            throw std::invalid_argument(who + " runs another build of fastrt-mpi than rank 0 (" +
                                        std::string(build_id) +
                                        "); install one build on every node");
        }
    }
}

std::string pinned_ranks_warning(const std::vector<protocol::HelloMsg>& hellos) {
    constexpr int kListed = 4;
    std::string pinned;
    int count = 0;
    const std::size_t first = hellos.size() > 1 ? 1 : 0;  // rank 0 renders only when alone
    for (std::size_t r = first; r < hellos.size(); ++r) {
        if (hellos[r].affinity_cpus >= hellos[r].threads) continue;
        if (count++ < kListed) {
            pinned += (pinned.empty() ? "" : ", ") + std::to_string(r) + " (" +
                      std::to_string(hellos[r].affinity_cpus) + " CPU for " +
                      std::to_string(hellos[r].threads) + " threads)";
        }
    }
    if (count == 0) return {};
    return "warning: " + std::to_string(count) +
           " rank(s) may run on fewer CPUs than threads: " + pinned +
           (count > kListed ? ", ..." : "") +
           "; pass --bind-to none to mpirun (or --cpu-bind=none to srun)";
}

}  // namespace fastrt
