#include "mpi/rank_check.h"

#include <cstring>

#include <gtest/gtest.h>

namespace fastrt {
namespace {

protocol::HelloMsg hello(std::uint64_t build, unsigned threads, unsigned cpus) {
    protocol::HelloMsg h;
    h.build_hash = build;
    h.threads = threads;
    h.affinity_cpus = cpus;
    std::strcpy(h.host, "node7");
    return h;
}

TEST(RankCheck, HelloCarriesTheRanksFactsAndFitsALongHostName) {
    const protocol::HelloMsg h = make_hello(6, 4, 2, "fastrt 0.1.0 src:abc", "node7");
    EXPECT_EQ(h.version, protocol::kVersion);
    EXPECT_EQ(h.threads, 6u);
    EXPECT_EQ(h.affinity_cpus, 4u);
    EXPECT_EQ(h.node_workers, 2u);
    EXPECT_STREQ(h.host, "node7");
    EXPECT_EQ(h.build_hash, make_hello(1, 1, 1, "fastrt 0.1.0 src:abc", "x").build_hash);
    EXPECT_NE(h.build_hash, make_hello(6, 4, 2, "fastrt 0.1.0 src:abd", "node7").build_hash);
    const std::string long_host(200, 'h');
    const protocol::HelloMsg cut = make_hello(1, 1, 1, "id", long_host);
    EXPECT_EQ(std::string(cut.host), long_host.substr(0, sizeof cut.host - 1));
}

TEST(RankCheck, AnotherBuildIsRefusedNamingTheRank) {
    const std::vector<protocol::HelloMsg> same{hello(1, 2, 2), hello(1, 2, 2), hello(1, 2, 2)};
    EXPECT_NO_THROW(refuse_mismatched_ranks(same, "id"));
    std::vector<protocol::HelloMsg> mixed = same;
    mixed[2].build_hash = 99;
    try {
        refuse_mismatched_ranks(mixed, "fastrt 0.1.0 src:abc");
        FAIL() << "a mixed build was accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(),
                     "rank 2 on node7 runs another build of fastrt-mpi than rank 0 (fastrt 0.1.0 "
                     "src:abc); install one build on every node");
    }
    std::vector<protocol::HelloMsg> old = same;
    old[1].version = protocol::kVersion + 1;
    EXPECT_THROW(refuse_mismatched_ranks(old, "id"), std::invalid_argument);
}

// A worker's host name is relayed by rank 0: escaped, and read no further than its array even
// when a hello arrives without its terminating NUL.
TEST(RankCheck, AWorkersHostNameIsShownEscaped) {
    std::vector<protocol::HelloMsg> mixed{hello(1, 2, 2), hello(2, 2, 2)};
    std::strcpy(mixed[1].host, "\x1b]0;title\x07node\n8");
    try {
        refuse_mismatched_ranks(mixed, "id");
        FAIL() << "a mixed build was accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_EQ(std::string(e.what()).substr(0, 34), "rank 1 on \\x1B]0;title\\x07node\\n8 ");
    }
    std::memset(mixed[1].host, 'h', sizeof mixed[1].host);
    try {
        refuse_mismatched_ranks(mixed, "id");
        FAIL() << "a mixed build was accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find(" runs another build"), std::string::npos);
        EXPECT_LT(std::string(e.what()).size(), 200u);
    }
}

TEST(RankCheck, PinnedWorkersGetOneWarningThatNamesTheFix) {
    // Rank 0 renders nothing when there are workers: its own mask does not matter.
    EXPECT_EQ(pinned_ranks_warning({hello(1, 2, 1), hello(1, 2, 2)}), "");
    const std::string w = pinned_ranks_warning({hello(1, 2, 2), hello(1, 2, 1), hello(1, 4, 1)});
    EXPECT_NE(w.find("2 rank(s)"), std::string::npos) << w;
    EXPECT_NE(w.find("--bind-to none"), std::string::npos) << w;
    EXPECT_EQ(w.find('\n'), std::string::npos);
    // Alone, rank 0 renders: its mask matters.
    EXPECT_NE(pinned_ranks_warning({hello(1, 2, 1)}), "");
}

}  // namespace
}  // namespace fastrt
