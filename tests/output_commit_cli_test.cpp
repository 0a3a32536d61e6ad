// A run's outputs (PNG, EXR, heat map, stats) are renamed into place together, only when every
// one is complete (common/base/staged_outputs.h, docs/robustness.md "Class 9"): when any of
// them cannot be written, fastrt exits 2 with one line naming that file and the reason, and
// leaves none of the outputs under its name and no temporary file.
//
// Two faults: a full disk, simulated without root by a file size limit (RLIMIT_FSIZE, with
// SIGXFSZ ignored so that the write fails with EFBIG instead of killing fastrt) set between
// the sizes of the outputs written before the victim and the victim's; and a directory in the
// way of the victim's temporary name (its pid is known between fork and exec).
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/base/file_io.h"
#include "common/base/staged_outputs.h"
#include "file_bytes.h"
#include "temp_folder_test.h"

namespace fastrt {
namespace {

namespace fs = std::filesystem;

// One failing run: fastrt's arguments after the scene (outputs in the test folder), the output
// that fails, and how.
struct OutputFault {
    const char* name;
    std::vector<std::string> args;  // file names relative to the test folder
    const char* victim;             // the output whose write fails
    long size_limit;                // bytes; 0: a directory blocks the victim's temporary name
};

void PrintTo(const OutputFault& f, std::ostream* os) {
    *os << f.name;
}

// Sizes of the default scene at 8x8: PNG 258 bytes, heat map about 100, stats about 1400; at
// 64x48: PNG about 3.5 KB, EXR about 30 KB. A limit between the
// outputs staged before the victim (in the order PNG, EXR, heat map, stats) and the victim.
const OutputFault kFaults[] = {
    {"png_disk_full_streamed", {"--width", "64", "--height", "48", "-o", "a.png"}, "a.png", 2048},
    {"png_disk_full_with_all",
     {"--width", "64", "--height", "48", "-o", "a.png", "--exr", "a.exr", "--heatmap", "h.png",
      "--stats", "s.json"},
     "a.png",
     2048},
    {"exr_disk_full",
     {"--width", "64", "--height", "48", "-o", "a.png", "--exr", "a.exr"},
     "a.exr",
     8192},
    {"exr_disk_full_with_all",
     {"--width", "64", "--height", "48", "-o", "a.png", "--exr", "a.exr", "--heatmap", "h.png",
      "--stats", "s.json"},
     "a.exr",
     8192},
    {"stats_disk_full_streamed",
     {"--width", "8", "--height", "8", "-o", "a.png", "--stats", "s.json"},
     "s.json",
     1024},
    {"stats_disk_full_with_heatmap",
     {"--width", "8", "--height", "8", "-o", "a.png", "--heatmap", "h.png", "--stats", "s.json"},
     "s.json",
     1024},
    {"png_blocked_streamed", {"--width", "8", "--height", "8", "-o", "a.png"}, "a.png", 0},
    {"png_blocked_with_all",
     {"--width", "8", "--height", "8", "-o", "a.png", "--exr", "a.exr", "--heatmap", "h.png",
      "--stats", "s.json"},
     "a.png",
     0},
    {"exr_blocked",
     {"--width", "8", "--height", "8", "-o", "a.png", "--exr", "a.exr", "--heatmap", "h.png",
      "--stats", "s.json"},
     "a.exr",
     0},
    {"heatmap_blocked",
     {"--width", "8", "--height", "8", "-o", "a.png", "--exr", "a.exr", "--heatmap", "h.png",
      "--stats", "s.json"},
     "h.png",
     0},
    {"stats_blocked",
     {"--width", "8", "--height", "8", "-o", "a.png", "--exr", "a.exr", "--heatmap", "h.png",
      "--stats", "s.json"},
     "s.json",
     0},
    {"stats_blocked_streamed",
     {"--width", "8", "--height", "8", "-o", "a.png", "--stats", "s.json"},
     "s.json",
     0},
};

class OutputCommitCli : public testing::TempFolderTest,
                        public ::testing::WithParamInterface<OutputFault> {
  protected:
    OutputCommitCli() : TempFolderTest("fastrt_commit_") {}

    // Runs fastrt in the test folder; returns its wait status. stderr goes to err.txt.
    int run(const OutputFault& f, std::string& blocker) {
        std::vector<std::string> argv_text = {FASTRT_BINARY, "-q"};
        argv_text.insert(argv_text.end(), f.args.begin(), f.args.end());
        std::vector<char*> argv;
        for (std::string& a : argv_text) argv.push_back(a.data());
        argv.push_back(nullptr);
        const std::string dir = dir_.string();
        const std::string err = file("err.txt");
        int go[2];
        if (::pipe(go) != 0) return -1;
        const pid_t pid = ::fork();
        if (pid < 0) return -1;
        if (pid == 0) {
            // Only async-signal-safe calls between fork and exec (the test process has threads).
            char byte = 0;
            ::close(go[1]);
            if (::read(go[0], &byte, 1) != 1) ::_exit(126);
            const int fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
            if (fd < 0 || ::dup2(fd, 2) < 0 || ::chdir(dir.c_str()) != 0) ::_exit(127);
            if (f.size_limit > 0) {
                ::signal(SIGXFSZ, SIG_IGN);
                const rlimit limit{static_cast<rlim_t>(f.size_limit),
                                   static_cast<rlim_t>(f.size_limit)};
                if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) ::_exit(127);
            }
            ::execv(argv[0], argv.data());
            ::_exit(127);
        }
        ::close(go[0]);
        if (f.size_limit == 0) {
            // What fastrt will open as the victim's temporary file is a folder: it cannot.
            blocker = temporary_path(file(f.victim), pid);
            fs::create_directory(blocker);
        }
        const char byte = 1;
        const bool started = ::write(go[1], &byte, 1) == 1;
        ::close(go[1]);
        int status = 0;
        ::waitpid(pid, &status, 0);
        return started ? status : -1;
    }
};

TEST_P(OutputCommitCli, FailureLeavesNoOutput) {
    const OutputFault& f = GetParam();
    std::string blocker;
    const int status = run(f, blocker);
    ASSERT_TRUE(WIFEXITED(status)) << status;
    const std::string err = testing::slurp(file("err.txt"));
    EXPECT_EQ(WEXITSTATUS(status), 2) << err;
    const std::string reason = f.size_limit > 0 ? "File too large" : "Is a directory";
    EXPECT_EQ(err, std::string(f.victim) + ": cannot write (" + reason + ")\n");
    // Only the log and the blocker: no output, no temporary or probe file.
    std::set<std::string> expected = {"err.txt"};
    if (!blocker.empty()) expected.insert(fs::path(blocker).filename().string());
    EXPECT_EQ(listing(), expected);
}

INSTANTIATE_TEST_SUITE_P(Faults, OutputCommitCli, ::testing::ValuesIn(kFaults),
                         [](const ::testing::TestParamInfo<OutputFault>& i) {
                             return std::string(i.param.name);
                         });

// The same runs with nothing in the way write every output (the limits are not too tight for
// the files before the victim, and nothing is left over).
class OutputCommitRun : public OutputCommitCli {};

TEST_F(OutputCommitRun, WithoutAFaultEveryOutputIsWritten) {
    OutputFault all{"all",
                    {"--width", "64", "--height", "48", "-o", "a.png", "--exr", "a.exr",
                     "--heatmap", "h.png", "--stats", "s.json"},
                    "",
                    1 << 20};
    std::string blocker;
    const int status = run(all, blocker);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << testing::slurp(file("err.txt"));
    EXPECT_EQ(listing(), (std::set<std::string>{"err.txt", "a.png", "a.exr", "h.png", "s.json"}));
    EXPECT_LT(fs::file_size(file("a.png")), 8192u);  // the exr_disk_full limit passes the PNG
    EXPECT_GT(fs::file_size(file("a.exr")), 8192u);
}

// A rename that fails at commit (its target became a non-empty folder) takes back the files
// already renamed and removes the remaining temporaries, and names the file and the reason.
class StagedOutputsTest : public testing::TempFolderTest {
  protected:
    StagedOutputsTest() : TempFolderTest("fastrt_staged_") {}
};

TEST_F(StagedOutputsTest, FailedRenameTakesBackTheOthers) {
    fs::create_directories(dir_ / "b.txt" / "inside");
    try {
        StagedOutputs outputs;
        outputs.add_file(file("a.txt"), "first");
        outputs.add_file(file("b.txt"), "second");
        outputs.add_file(file("c.txt"), "third");
        outputs.commit();
        FAIL() << "the commit succeeded";
    } catch (const FileError& e) {
        EXPECT_EQ(std::string(e.what()), file("b.txt") + ": cannot write (Is a directory)");
    }
    EXPECT_EQ(listing(), std::set<std::string>{"b.txt"});
}

TEST_F(StagedOutputsTest, UncommittedOutputsLeaveNothing) {
    {
        StagedOutputs outputs;
        outputs.add_file(file("a.txt"), "first");
        outputs.add_file(file("b.txt"), "second");
        EXPECT_EQ(listing().size(), 2u);  // the temporaries
    }
    EXPECT_TRUE(listing().empty());
}

TEST_F(StagedOutputsTest, CommitRenamesEveryOutput) {
    StagedOutputs outputs;
    outputs.add_file(file("a.txt"), "first");
    outputs.add_file(file("b.txt"), "second");
    outputs.commit();
    EXPECT_EQ(listing(), (std::set<std::string>{"a.txt", "b.txt"}));
    EXPECT_EQ(testing::slurp(file("b.txt")), "second");
}

}  // namespace
}  // namespace fastrt
