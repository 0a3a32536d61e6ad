#include "app/thread_policy.h"

#include <sched.h>

#include <algorithm>
#include <cstdlib>
#include <thread>

namespace fastrt {
namespace {

int hardware_threads() {
    const unsigned hw = std::thread::hardware_concurrency();
    return hw > 0 ? static_cast<int>(hw) : 1;
}

std::optional<std::string> environment_value(const char* name) {
    const char* v = std::getenv(name);
    if (v == nullptr) return std::nullopt;
    return std::string(v);
}

}  // namespace

ThreadEnvironment current_thread_environment() {
    ThreadEnvironment env;
    env.slurm_cpus_per_task = environment_value("SLURM_CPUS_PER_TASK");
    env.omp_num_threads = environment_value("OMP_NUM_THREADS");
    env.node_cores = hardware_threads();
    return env;
}

int thread_count_from(const std::optional<std::string>& value) {
    if (!value) return 0;
    const char* text = value->c_str();
    char* end = nullptr;
    const long n = std::strtol(text, &end, 10);
    return (end != text && *end == '\0' && n > 0 && n <= 4096) ? static_cast<int>(n) : 0;
}

int threads_per_rank(int threads_option, int node_workers, const ThreadEnvironment& env) {
    if (threads_option > 0) return threads_option;
    if (const int n = thread_count_from(env.slurm_cpus_per_task)) return n;
    if (const int n = thread_count_from(env.omp_num_threads)) return n;
    return std::max(1, std::max(1, env.node_cores) / std::max(1, node_workers));
}

int threads_for_process(int threads_option, int affinity_cpus) {
    return threads_option > 0 ? threads_option : std::max(1, affinity_cpus);
}

int affinity_cpu_count() {
    cpu_set_t set;
    CPU_ZERO(&set);
    if (sched_getaffinity(0, sizeof set, &set) == 0 && CPU_COUNT(&set) > 0) return CPU_COUNT(&set);
    return hardware_threads();
}

}  // namespace fastrt
