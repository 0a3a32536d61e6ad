#include "app/thread_policy.h"

#include <gtest/gtest.h>

namespace fastrt {
namespace {

ThreadEnvironment env(std::optional<std::string> slurm, std::optional<std::string> omp, int cores) {
    ThreadEnvironment e;
    e.slurm_cpus_per_task = std::move(slurm);
    e.omp_num_threads = std::move(omp);
    e.node_cores = cores;
    return e;
}

TEST(ThreadPolicy, ThreadsOptionWinsOverEverything) {
    EXPECT_EQ(threads_per_rank(3, 2, env("8", "4", 16)), 3);
    EXPECT_EQ(threads_for_process(3, 16), 3);
}

TEST(ThreadPolicy, SlurmThenOmpThenCoresSharedAmongTheNodesWorkers) {
    EXPECT_EQ(threads_per_rank(0, 2, env("8", "4", 16)), 8);
    EXPECT_EQ(threads_per_rank(0, 2, env(std::nullopt, "4", 16)), 4);
    EXPECT_EQ(threads_per_rank(0, 2, env(std::nullopt, std::nullopt, 16)), 8);
    EXPECT_EQ(threads_per_rank(0, 3, env(std::nullopt, std::nullopt, 16)), 5);
    // Rank 0 alone on its node counts no workers there: it takes the whole node.
    EXPECT_EQ(threads_per_rank(0, 0, env(std::nullopt, std::nullopt, 16)), 16);
    // More workers than cores still leaves each one thread.
    EXPECT_EQ(threads_per_rank(0, 5, env(std::nullopt, std::nullopt, 2)), 1);
    EXPECT_EQ(threads_per_rank(0, 1, env(std::nullopt, std::nullopt, 0)), 1);
}

TEST(ThreadPolicy, MalformedOrOutOfRangeValuesAreSkipped) {
    EXPECT_EQ(threads_per_rank(0, 1, env("", "abc", 6)), 6);
    EXPECT_EQ(threads_per_rank(0, 1, env("0", "4x", 6)), 6);
    EXPECT_EQ(threads_per_rank(0, 1, env("-2", "4097", 6)), 6);
    EXPECT_EQ(threads_per_rank(0, 1, env("4096", std::nullopt, 6)), 4096);
    EXPECT_EQ(threads_per_rank(0, 1, env("junk", "2", 6)), 2);
    EXPECT_EQ(thread_count_from(std::nullopt), 0);
    EXPECT_EQ(thread_count_from(std::string("12")), 12);
    EXPECT_EQ(thread_count_from(std::string("1.5")), 0);
}

TEST(ThreadPolicy, FastrtUsesTheAffinityMaskWithoutTheOption) {
    EXPECT_EQ(threads_for_process(0, 6), 6);
    EXPECT_EQ(threads_for_process(0, 0), 1);
    EXPECT_GE(affinity_cpu_count(), 1);
}

}  // namespace
}  // namespace fastrt
