// Stop signals against the real fastrt, in every stage that can take long: the program is
// started, the test waits until it is in that stage (by the bytes it has read, from /proc, or
// by its checkpoint), sends the signal and expects exit 3 within a second (times
// FASTRT_TIME_SCALE) with one line and nothing under the output names; render-stage stops with
// --checkpoint then --resume to a PNG identical to an uninterrupted render. Inputs that would
// block (a FIFO) are refused with exit 2 before any open.
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "file_bytes.h"
#include "ray_tree_bomb.h"
#include "temp_folder_test.h"

namespace fastrt {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double time_scale() {
    const char* scale = std::getenv("FASTRT_TIME_SCALE");
    return scale != nullptr && std::atof(scale) > 0 ? std::atof(scale) : 1.0;
}

const char* signal_text(int s) {
    return s == SIGTERM ? "SIGTERM" : s == SIGINT ? "SIGINT" : "SIGUSR1";
}

// Generated once per test binary run: a JSON scene naming an OBJ grid of 1000 x 1000 vertices
// (about 30 MB), which takes fastrt seconds to load.
struct BigMesh {
    std::string dir;
    std::string scene;
    std::string obj;
    std::uintmax_t obj_bytes = 0;
};

const BigMesh& big_mesh() {
    static const BigMesh mesh = [] {
        BigMesh m;
        m.dir =
            (fs::temp_directory_path() / ("fastrt_bigmesh_" + std::to_string(::getpid()))).string();
        fs::create_directories(m.dir);
        m.obj = m.dir + "/grid.obj";
        m.scene = m.dir + "/grid.json";
        const int n = 1000;
        std::string text;
        text.reserve(32u << 20);
        for (int y = 0; y < n; ++y) {
            for (int x = 0; x < n; ++x) {
                text += "v " + std::to_string(x) + " " + std::to_string(y) + " 0\n";
            }
        }
        for (int y = 0; y + 1 < n; ++y) {
            for (int x = 0; x + 1 < n; ++x) {
                const int i = y * n + x + 1;
                text += "f " + std::to_string(i) + " " + std::to_string(i + 1) + " " +
                        std::to_string(i + n) + "\n";
            }
        }
        std::ofstream(m.obj, std::ios::binary) << text;
        std::ofstream(m.scene) << R"({"image": {"width": 16, "height": 16},
  "camera": {"position": [500, 500, -900], "look_at": [500, 500, 0], "up": [0, 1, 0], "fov_deg": 60},
  "lights": [{"type": "point", "position": [500, 500, -500]}],
  "objects": [{"type": "mesh", "file": "grid.obj"}]})";
        m.obj_bytes = fs::file_size(m.obj);
        return m;
    }();
    return mesh;
}

struct BigMeshCleanup : ::testing::Environment {
    void TearDown() override {
        std::error_code ec;
        fs::remove_all(fs::temp_directory_path() / ("fastrt_bigmesh_" + std::to_string(::getpid())),
                       ec);
    }
};
[[maybe_unused]] const auto* const kCleanup =
    ::testing::AddGlobalTestEnvironment(new BigMeshCleanup);

// Bytes the process has read so far (/proc/PID/io rchar), or 0.
std::uint64_t bytes_read(pid_t pid) {
    std::ifstream io("/proc/" + std::to_string(pid) + "/io");
    std::string key;
    std::uint64_t value = 0;
    while (io >> key >> value) {
        if (key == "rchar:") return value;
    }
    return 0;
}

class StopSignalCli : public testing::TempFolderTest {
  protected:
    StopSignalCli() : TempFolderTest("fastrt_stopsig_") {}

    // Starts fastrt with `args`, stderr to log.txt, stdout to out.txt.
    pid_t start(const std::vector<std::string>& args) {
        const std::string log = file("log.txt");
        const std::string out = file("out.txt");
        std::vector<std::string> argv{FASTRT_BINARY};
        argv.insert(argv.end(), args.begin(), args.end());
        std::vector<char*> c_argv;
        for (std::string& a : argv) c_argv.push_back(a.data());
        c_argv.push_back(nullptr);
        const pid_t pid = ::fork();
        if (pid == 0) {
            // Only async-signal-safe calls between fork and exec (the test process has threads).
            const int err = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
            const int std_out = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
            if (err < 0 || std_out < 0 || ::dup2(err, 2) < 0 || ::dup2(std_out, 1) < 0) {
                ::_exit(127);
            }
            ::execv(c_argv[0], c_argv.data());
            ::_exit(127);
        }
        return pid;
    }

    // Polls `ready` for up to 20 s (scaled); false if the process ended first or it timed out.
    static bool wait_until(pid_t pid, const std::function<bool()>& ready) {
        const auto deadline = Clock::now() + std::chrono::duration<double>(20.0 * time_scale());
        while (Clock::now() < deadline) {
            if (ready()) return true;
            int status = 0;
            if (::waitpid(pid, &status, WNOHANG) == pid) return false;
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        }
        return false;
    }

    struct Stopped {
        int exit_code = -1;
        double seconds = 0.0;
        std::string log;
    };

    Stopped stop(pid_t pid, int signal) {
        const auto t0 = Clock::now();
        ::kill(pid, signal);
        int status = 0;
        Stopped s;
        if (::waitpid(pid, &status, 0) == pid && WIFEXITED(status))
            s.exit_code = WEXITSTATUS(status);
        s.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
        s.log = testing::slurp(file("log.txt"));
        return s;
    }

    // Runs fastrt to its end; its exit code.
    int run(const std::vector<std::string>& args) {
        const pid_t pid = start(args);
        int status = 0;
        if (::waitpid(pid, &status, 0) != pid || !WIFEXITED(status)) return -1;
        return WEXITSTATUS(status);
    }

    // Names in the test folder other than the logs and `allowed`.
    std::set<std::string> outputs(const std::set<std::string>& allowed = {}) const {
        std::set<std::string> names;
        for (const std::string& n : listing()) {
            if (n != "log.txt" && n != "out.txt" && !allowed.count(n)) names.insert(n);
        }
        return names;
    }

    static std::size_t lines(const std::string& text) {
        std::size_t n = 0;
        for (char c : text) n += c == '\n';
        return n;
    }

    // Starts fastrt on `scene` (in the test folder), sends `signal` once the whole file has been
    // read (it is parsing then), and checks the stop: exit 3 within a second, one line on
    // stderr, nothing in the folder but the logs and `keep`.
    void expect_stop_after_reading(const std::string& scene, int signal,
                                   const std::set<std::string>& keep) {
        const std::uintmax_t size = fs::file_size(file(scene));
        const pid_t pid = start({file(scene), "-o", file("img.png")});
        ASSERT_TRUE(wait_until(pid, [&] { return bytes_read(pid) >= size; }));
        const Stopped s = stop(pid, signal);
        EXPECT_EQ(s.exit_code, 3) << s.log;
        EXPECT_LT(s.seconds, 1.0 * time_scale());
        EXPECT_EQ(lines(s.log), 1u) << s.log;
        EXPECT_TRUE(outputs(keep).empty());
    }
};

// ---- loading ----

class MeshLoadStop : public StopSignalCli, public ::testing::WithParamInterface<int> {};

// The OBJ has been read whole (its bytes are in rchar): tinyobjloader is parsing it.
TEST_P(MeshLoadStop, ExitsThreeWithinASecondWritingNothing) {
    const BigMesh& mesh = big_mesh();
    const int signal = GetParam();
    const pid_t pid = start({mesh.scene, "-o", file("img.png"), "--checkpoint", file("c.ckpt")});
    ASSERT_TRUE(wait_until(pid, [&] { return bytes_read(pid) >= mesh.obj_bytes; }));
    const Stopped s = stop(pid, signal);
    EXPECT_EQ(s.exit_code, 3) << s.log;
    EXPECT_LT(s.seconds, 1.0 * time_scale());
    EXPECT_EQ(s.log, std::string("fastrt: stopped by ") + signal_text(signal) +
                         " before rendering; nothing written, any checkpoint is unchanged\n");
    EXPECT_TRUE(outputs().empty());
}

INSTANTIATE_TEST_SUITE_P(Signals, MeshLoadStop, ::testing::Values(SIGTERM, SIGINT, SIGUSR1),
                         [](const ::testing::TestParamInfo<int>& i) {
                             return std::string(signal_text(i.param));
                         });

// A JSON scene of about 12 MB (an inline mesh): stopped while nlohmann parses it.
TEST_F(StopSignalCli, JsonLoadOfABigInlineMeshStops) {
    {
        std::ofstream out(file("inline.json"));
        out << R"({"image": {"width": 8, "height": 8}, "objects": [{"type": "mesh", "positions": [)";
        const int n = 700;
        for (int i = 0; i < n * n; ++i)
            out << (i ? "," : "") << "[" << i % n << "," << i / n << ",0]";
        out << R"(], "indices": [)";
        for (int i = 0; i + n + 1 < n * n; ++i)
            out << (i ? "," : "") << i << "," << i + 1 << "," << i + n;
        out << "]}]}";
    }
    expect_stop_after_reading("inline.json", SIGTERM, {"inline.json"});
}

// A Tachyon file of 200k spheres: stopped in the tokenizer/grammar loop.
TEST_F(StopSignalCli, TachyonLoadStops) {
    {
        std::ofstream out(file("many.dat"));
        out << "BEGIN_SCENE\nRESOLUTION 8 8\n";
        for (int i = 0; i < 200000; ++i) {
            out << "SPHERE CENTER " << i << " 0 5 RAD 0.5 TEXTURE AMBIENT 0.1 DIFFUSE 0.9 "
                << "SPECULAR 0 OPACITY 1 COLOR 1 1 1 TEXFUNC 0\n";
        }
        out << "END_SCENE\n";
    }
    // It may have finished loading already (a fast machine): then it stops in the render.
    expect_stop_after_reading("many.dat", SIGINT, {"many.dat", "img.preview.png"});
}

// ---- bounded work ----

TEST_F(StopSignalCli, IncludeBombIsRefusedAtItsPlace) {
    for (int i = 0; i < 40; ++i) {
        const std::string next = "f" + std::to_string(i + 1) + ".dat";
        std::ofstream(file("f" + std::to_string(i) + ".dat"))
            << "SPHERE CENTER 0 0 5 RAD 0.5 TEXTURE AMBIENT 0.1 DIFFUSE 0.9 SPECULAR 0 OPACITY 1 "
               "COLOR 1 1 1 TEXFUNC 0\n"
            << (i + 1 < 40 ? "INCLUDE " + next + "\nINCLUDE " + next + "\n" : "");
    }
    std::ofstream(file("top.dat")) << "BEGIN_SCENE\nRESOLUTION 8 8\nINCLUDE f0.dat\nEND_SCENE\n";
    const auto t0 = Clock::now();
    EXPECT_EQ(run({file("top.dat"), "-o", file("img.png")}), 2);
    EXPECT_LT(std::chrono::duration<double>(Clock::now() - t0).count(), 2.0 * time_scale());
    EXPECT_EQ(testing::slurp(file("log.txt")),
              file("f38.dat") +
                  ":2:9: INCLUDE 'f39.dat': more than 4096 INCLUDEs expanded in all (each file "
                  "counts every time)\n");
    EXPECT_FALSE(fs::exists(file("img.png")));
}

TEST_F(StopSignalCli, DeepReflectTransmitPixelFinishes) {
    std::ofstream(file("deep.json")) << testing::kRayTreeBomb;
    const auto t0 = Clock::now();
    EXPECT_EQ(run({file("deep.json"), "-o", file("img.png"), "--quiet"}), 0)
        << testing::slurp(file("log.txt"));
    EXPECT_LT(std::chrono::duration<double>(Clock::now() - t0).count(), 2.0 * time_scale());
    EXPECT_TRUE(fs::exists(file("img.png")));
}

// ---- inputs that would block in open ----

class FifoRefused : public StopSignalCli, public ::testing::WithParamInterface<const char*> {
  protected:
    void write_scene_with_mesh(const std::string& mesh) {
        std::ofstream(file("s.json"))
            << R"({"image": {"width": 8, "height": 8}, "objects": [{"type": "mesh", "file": ")"
            << mesh << R"("}]})";
    }
};

TEST_P(FifoRefused, BeforeOpeningIt) {
    const std::string which = GetParam();
    const std::string fifo = file("fifo") + (which == "scene"       ? ".json"
                                             : which == "include"   ? ".dat"
                                             : which == "reference" ? ".png"
                                             : which == "mesh"      ? ".obj"
                                                                    : ".ckpt");
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
    std::ofstream(file("ok.json")) << R"({"image": {"width": 8, "height": 8}})";
    std::vector<std::string> args;
    if (which == "scene") {
        args = {fifo};
    } else if (which == "mesh") {
        write_scene_with_mesh(fs::path(fifo).filename().string());
        args = {file("s.json")};
    } else if (which == "include") {
        std::ofstream(file("t.dat"))
            << "BEGIN_SCENE\nRESOLUTION 8 8\nINCLUDE " << fifo << "\nEND_SCENE\n";
        args = {file("t.dat")};
    } else if (which == "reference") {
        args = {file("ok.json"), "--reference", fifo};
    } else {
        args = {file("ok.json"), "--checkpoint", fifo, "--resume"};
    }
    args.insert(args.end(), {"-o", file("img.png")});
    const auto t0 = Clock::now();
    const pid_t pid = start(args);
    bool ended = wait_until(pid, [] { return false; });  // returns false once it has ended
    (void)ended;
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == 0) {
        ::kill(pid, SIGKILL);
        ::waitpid(pid, &status, 0);
        FAIL() << "fastrt blocked on the FIFO";
    }
    EXPECT_LT(std::chrono::duration<double>(Clock::now() - t0).count(), 1.0 * time_scale());
    const std::string log = testing::slurp(file("log.txt"));
    EXPECT_EQ(lines(log), 1u) << log;
    EXPECT_NE(log.find("is not a regular file"), std::string::npos) << log;
    EXPECT_FALSE(fs::exists(file("img.png")));
}

INSTANTIATE_TEST_SUITE_P(Inputs, FifoRefused,
                         ::testing::Values("scene", "mesh", "include", "reference", "checkpoint"));

// ---- rendering ----

// A scene whose tiles each take a while (many samples), in bands of 4 rows.
const char* const kSlowScene = R"({
  "image": {"width": 48, "height": 24},
  "camera": {"position": [0, 1, -4], "look_at": [0, 0.5, 0], "up": [0, 1, 0], "fov_deg": 50},
  "sampling": {"mode": "naive", "aa_samples": 128, "shadow_samples": 4, "seed": 3},
  "lights": [{"type": "rect", "corner": [-1, 3, -1], "edge_u": [2, 0, 0], "edge_v": [0, 0, 2]}],
  "objects": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0]},
              {"type": "sphere", "center": [0, 0.7, 0], "radius": 0.7}]})";

class RenderStop : public StopSignalCli, public ::testing::WithParamInterface<int> {};

// Stopped inside a tile after at least one tile is checkpointed; --resume ends with the same
// bytes as a render that was never stopped.
TEST_P(RenderStop, ResumesToTheSameBytes) {
    std::ofstream(file("slow.json")) << kSlowScene;
    const std::vector<std::string> common{file("slow.json"), "--tile-rows", "4",
                                          "--threads",       "2",           "--quiet"};
    auto with = [&](std::vector<std::string> more) {
        std::vector<std::string> a = common;
        a.insert(a.end(), more.begin(), more.end());
        return a;
    };
    ASSERT_EQ(run(with({"-o", file("whole.png")})), 0) << testing::slurp(file("log.txt"));
    const std::string ckpt = file("c.ckpt");
    const pid_t pid = start(with({"-o", file("img.png"), "--checkpoint", ckpt}));
    // The header, then the first tile record.
    std::uintmax_t header = 0;
    ASSERT_TRUE(wait_until(pid, [&] {
        std::error_code ec;
        const std::uintmax_t n = fs::file_size(ckpt, ec);
        if (ec) return false;
        if (header == 0) header = n;
        return n > header;
    }));
    const Stopped s = stop(pid, GetParam());
    EXPECT_EQ(s.exit_code, 3) << s.log;
    EXPECT_LT(s.seconds, 1.0 * time_scale());
    EXPECT_NE(s.log.find(std::string("stopped by ") + signal_text(GetParam())), std::string::npos)
        << s.log;
    EXPECT_FALSE(fs::exists(file("img.png")));
    ASSERT_EQ(run(with({"-o", file("img.png"), "--checkpoint", ckpt, "--resume"})), 0)
        << testing::slurp(file("log.txt"));
    EXPECT_EQ(testing::slurp(file("img.png")), testing::slurp(file("whole.png")));
}

INSTANTIATE_TEST_SUITE_P(Signals, RenderStop, ::testing::Values(SIGTERM, SIGINT, SIGUSR1),
                         [](const ::testing::TestParamInfo<int>& i) {
                             return std::string(signal_text(i.param));
                         });

// One tile that would take minutes: the stop comes inside it, not after it.
TEST_F(StopSignalCli, TileOfMinutesStopsWithinASecond) {
    std::ofstream(file("slow.json")) << kSlowScene;
    const std::string ckpt = file("c.ckpt");
    const pid_t pid = start({file("slow.json"), "--width", "256", "--height", "256", "--spp",
                             "1024", "--tile-rows", "256", "--threads", "1", "-o", file("img.png"),
                             "--checkpoint", ckpt});
    // The checkpoint's header is written just before the first (and only) tile starts.
    ASSERT_TRUE(wait_until(pid, [&] { return fs::exists(ckpt); }));
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const Stopped s = stop(pid, SIGTERM);
    EXPECT_EQ(s.exit_code, 3) << s.log;
    EXPECT_LT(s.seconds, 1.0 * time_scale());
    EXPECT_NE(s.log.find("stopped by SIGTERM after 0 of 1 tiles"), std::string::npos) << s.log;
    EXPECT_FALSE(fs::exists(file("img.png")));
}

}  // namespace
}  // namespace fastrt
