#include "mpi/startup.h"

#include <mpi.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "mpi/chunk_plan.h"
#include "mpi/mpi_util.h"

namespace fastrt::mpi {
namespace {

// Step 2 without a spinning wait: the workers wait here while rank 0 loads the scene, and an
// MPI_Bcast would spin a core each for that time (invariant 5), taken from rank 0's load where
// ranks share cores. Every rank must use the non-blocking form: MPI matches no MPI_Ibcast with
// an MPI_Bcast. Not interruptible: a stopped worker still needs the master's verdict.
void broadcast_start(protocol::StartMsg& start) {
    MPI_Request request = MPI_REQUEST_NULL;
    FASTRT_MPI_CALL(MPI_Ibcast(&start, sizeof start, MPI_BYTE, protocol::kMasterRank,
                               MPI_COMM_WORLD, &request));
    wait_for_request(request, {});
}

// True when an Open MPI parameter file chooses a PML ("pml = ucx"; an exclusion such as Debian's
// "pml = ^ucx" chooses none).
bool file_chooses_pml(const std::string& path) {
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
        const std::size_t key = line.find_first_not_of(" \t");
        if (key == std::string::npos || line.compare(key, 3, "pml") != 0) continue;
        const std::size_t eq = line.find_first_not_of(" \t", key + 3);
        if (eq == std::string::npos || line[eq] != '=') continue;
        const std::size_t value = line.find_first_not_of(" \t", eq + 1);
        if (value != std::string::npos && line[value] != '^') return true;
    }
    return false;
}

// True when Open MPI's launcher says that every rank is on this node; other launchers (srun)
// set none of these variables.
bool every_rank_on_this_node() {
    const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
    const char* local = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE");
    return size != nullptr && local != nullptr && std::string(size) == local;
}

// Open MPI's MPI_Init opens every network component it was built with to see which one works;
// Debian's build tries PSM and PSM2 that way (through the cm PML), half of fastrt-mpi's
// start-up on a machine without them (docs/results.md, "fastrt-mpi's timeline"). On one node
// the ranks talk through shared memory whatever is found, so the ob1 PML (shared memory, TCP)
// is chosen up front and the probe is skipped. A PML the user chose (OMPI_MCA_pml, which
// mpirun --mca pml sets, or a parameter file) is left alone.
// Returns what was done, for --verbose.
std::string prefer_ob1() {
    if (const char* pml = std::getenv("OMPI_MCA_pml"))
        return "pml " + std::string(pml) + " (yours)";
    const char* home = std::getenv("HOME");
    const std::string user_file =
        home != nullptr ? std::string(home) + "/.openmpi/mca-params.conf" : "";
    for (const std::string& file :
         {user_file, std::string("/etc/openmpi/openmpi-mca-params.conf")}) {
        if (!file.empty() && file_chooses_pml(file)) return "pml as " + file + " chooses";
    }
    setenv("OMPI_MCA_pml", "ob1", 0);
    return "pml ob1";
}

// Every rank's MPI_Init has hwloc map the machine, PCI devices included, so that a network
// transport can pick the card nearest its cores; reading the devices' configuration space is
// a fifth of a rank's start-up CPU here (a virtual machine). Ranks on one node use no card,
// so hwloc skips the I/O devices; a HWLOC_COMPONENTS the user set is left alone.
std::string skip_io_topology() {
    if (const char* mine = std::getenv("HWLOC_COMPONENTS")) {
        return "HWLOC_COMPONENTS=" + std::string(mine) + " (yours)";
    }
    setenv("HWLOC_COMPONENTS", "-pci,-linuxio", 0);
    return "no hwloc I/O discovery";
}

std::string& start_up_choices() {
    static std::string choices =
        "Open MPI's own choices (ranks on several nodes, or not started by mpirun)";
    return choices;
}

}  // namespace

bool init_funneled(int& argc, char**& argv, const char* program) {
    if (every_rank_on_this_node()) {
        const std::string pml = prefer_ob1();
        start_up_choices() = "every rank on this node: " + pml + ", " + skip_io_topology();
    }
    int provided = 0;
    if (MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) {
        std::fprintf(stderr, "%s: MPI_Init_thread failed\n", program);
        return false;
    }
    // MPI is called from the main thread only; render threads never touch it.
    if (provided < MPI_THREAD_FUNNELED) {
        std::fprintf(stderr, "%s: the MPI library offers no MPI_THREAD_FUNNELED\n", program);
        abort_job(1);  // kExitFailure (app/exit_codes.h, above this layer)
    }
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
    return true;
}

RankInfo query_ranks() {
    const MPI_Comm comm = MPI_COMM_WORLD;
    RankInfo info;
    FASTRT_MPI_CALL(MPI_Comm_rank(comm, &info.rank));
    FASTRT_MPI_CALL(MPI_Comm_size(comm, &info.size));
    MPI_Comm node;
    FASTRT_MPI_CALL(MPI_Comm_split_type(comm, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node));
    int node_size = 1;
    FASTRT_MPI_CALL(MPI_Comm_size(node, &node_size));
    int is_master = info.rank == protocol::kMasterRank ? 1 : 0;
    int masters_here = 0;
    FASTRT_MPI_CALL(MPI_Allreduce(&is_master, &masters_here, 1, MPI_INT, MPI_SUM, node));
    FASTRT_MPI_CALL(MPI_Comm_free(&node));
    info.node_workers = node_size - masters_here;
    return info;
}

std::vector<protocol::HelloMsg> gather_hellos(const protocol::HelloMsg& mine) {
    const MPI_Comm comm = MPI_COMM_WORLD;
    int rank = 0, size = 1;
    FASTRT_MPI_CALL(MPI_Comm_rank(comm, &rank));
    FASTRT_MPI_CALL(MPI_Comm_size(comm, &size));
    std::vector<protocol::HelloMsg> hellos(rank == protocol::kMasterRank ? size : 0);
    FASTRT_MPI_CALL(MPI_Gather(&mine, sizeof mine, MPI_BYTE, hellos.data(), sizeof mine, MPI_BYTE,
                               protocol::kMasterRank, comm));
    return hellos;
}

protocol::StartMsg start_message(std::uint64_t scene_bytes) {
    protocol::StartMsg start;
    start.scene_bytes = scene_bytes;
    start.chunk_bytes =
        static_cast<std::uint32_t>(chunk_bytes_setting(std::getenv(kChunkBytesVariable)));
    return start;
}

void send_start(const protocol::StartMsg& start, const std::vector<std::uint8_t>& scene) {
    const MPI_Comm comm = MPI_COMM_WORLD;
    protocol::StartMsg sent = start;
    broadcast_start(sent);
    if (sent.status != protocol::kStartOk) return;
    // MPI_Bcast takes a non-const buffer even at the root, which only reads it.
    broadcast_bytes(comm, protocol::kMasterRank, const_cast<std::uint8_t*>(scene.data()),
                    scene.size(), sent.chunk_bytes);
}

protocol::StartMsg receive_start_message() {
    protocol::StartMsg start;
    broadcast_start(start);
    return start;
}

void receive_scene(const protocol::StartMsg& start, std::vector<std::uint8_t>& scene) {
    scene.resize(start.scene_bytes);
    broadcast_bytes(MPI_COMM_WORLD, protocol::kMasterRank, scene.data(), scene.size(),
                    start.chunk_bytes);
}

const std::string& start_up_settings() {
    return start_up_choices();
}

void finalize() {
    MPI_Finalize();
}

int world_rank() {
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    return rank;
}

void abort_job(int code) {
    std::fflush(stderr);
    MPI_Abort(MPI_COMM_WORLD, code);
    std::_Exit(code);  // MPI_Abort does not return; this only tells the compiler so
}

}  // namespace fastrt::mpi
