// How many render threads a process runs. fastrt: --threads, else the CPUs it may run on.
// fastrt-mpi, per rank: --threads, else SLURM_CPUS_PER_TASK, else OMP_NUM_THREADS, else the
// node's cores shared among the worker ranks on it, so that ranks never oversubscribe a node by
// default. The choice is a pure function of the values; only current_thread_environment reads
// the process's.
#pragma once

#include <optional>
#include <string>

namespace fastrt {

struct ThreadEnvironment {
    std::optional<std::string> slurm_cpus_per_task;  // unset: nullopt
    std::optional<std::string> omp_num_threads;
    int node_cores = 1;  // hardware threads of the node
};

ThreadEnvironment current_thread_environment();

// A thread count from an environment value: a whole number from 1 to 4096, else 0 (unset or
// malformed values do not count).
int thread_count_from(const std::optional<std::string>& value);

// fastrt-mpi's threads for one rank. `threads_option` is --threads (0: not given);
// `node_workers` the worker ranks on this rank's node (rank 0 renders nothing when there are
// workers).
int threads_per_rank(int threads_option, int node_workers, const ThreadEnvironment& env);

// fastrt's threads: --threads (0: not given), else `affinity_cpus`.
int threads_for_process(int threads_option, int affinity_cpus);

// CPUs in this process's affinity mask (what the OS lets it run on); the hardware threads
// when the mask cannot be read.
int affinity_cpu_count();

}  // namespace fastrt
