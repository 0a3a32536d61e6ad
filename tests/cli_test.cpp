// The fastrt program as a user runs it: outputs, overrides, exit codes and error lines.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/image/image_io.h"
#include "file_bytes.h"
#include "run_command.h"

namespace fastrt {
namespace {

namespace fs = std::filesystem;

struct CliResult {
    int exit_code = -1;
    std::string output;  // stdout and stderr together
};

// Runs a shell command line; `prefix` goes before the program (shell settings such as ulimit).
CliResult run_fastrt(const std::string& args, const std::string& prefix = "") {
    const testing::CommandResult c =
        testing::run_command(prefix + std::string(FASTRT_BINARY) + " " + args + " 2>&1");
    return CliResult{c.exit_code, c.output};
}

class Cli : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("fastrt_cli_" + std::to_string(::getpid()) + "_" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    std::string write(const std::string& name, const std::string& text) const {
        std::ofstream(path(name)) << text;
        return path(name);
    }
    fs::path dir_;
};

int line_count(const std::string& s) {
    int lines = 0;
    for (char c : s) lines += c == '\n';
    return lines;
}

TEST_F(Cli, DefaultSceneRendersAndSaysWhereItWrote) {
    const std::string out = path("d.png");
    const CliResult r = run_fastrt("--width 64 --height 48 -o " + out);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("wrote " + out), std::string::npos) << r.output;
    const Image img = read_png(out);
    EXPECT_EQ(img.width, 64);
    EXPECT_EQ(img.height, 48);
}

TEST_F(Cli, ThreadCountAndTileRowsDoNotChangeTheBits) {
    const std::string a = path("a.exr"), b = path("b.exr"), c = path("c.exr");
    const std::string common = "--width 80 --height 60 -q -o " + path("x.png");
    ASSERT_EQ(run_fastrt(common + " --threads 1 --exr " + a).exit_code, 0);
    ASSERT_EQ(run_fastrt(common + " --threads 2 --exr " + b).exit_code, 0);
    ASSERT_EQ(run_fastrt(common + " --threads 2 --tile-rows 7 --exr " + c).exit_code, 0);
    const Image ia = read_exr(a), ib = read_exr(b), ic = read_exr(c);
    ASSERT_EQ(ia.pixels.size(), ib.pixels.size());
    EXPECT_EQ(std::memcmp(ia.pixels.data(), ib.pixels.data(), ia.pixels.size() * sizeof(Vec3)), 0);
    EXPECT_EQ(std::memcmp(ia.pixels.data(), ic.pixels.data(), ia.pixels.size() * sizeof(Vec3)), 0);
}

TEST_F(Cli, HardShadowsFlagReachesSettingsStatsAndVerbose) {
    const std::string stats = path("h.json");
    const CliResult r = run_fastrt("--width 24 --height 18 --threads 1 -v --hard-shadows --stats " +
                                   stats + " -o " + path("h.png"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("shadows hard"), std::string::npos) << r.output;
    std::ifstream in(stats);
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_TRUE(j["settings"]["hard_shadows"].get<bool>());
    EXPECT_EQ(j["rays"]["ambient_occlusion"].get<long>(), 0);
    const long sum = j["rays"]["camera"].get<long>() + j["rays"]["corner"].get<long>() +
                     j["rays"]["refinement"].get<long>() + j["rays"]["shadow"].get<long>() +
                     j["rays"]["secondary"].get<long>() +
                     j["rays"]["ambient_occlusion"].get<long>();
    EXPECT_EQ(j["rays"]["total"].get<long>(), sum);
}

// A .dat file's sphere lights cast Tachyon's hard shadows unless --soft-shadows says otherwise;
// the two flags exclude each other.
TEST_F(Cli, TachyonFilesDefaultToHardShadowsSoftShadowsFlag) {
    const std::string dat = path("l.dat");
    std::ofstream(dat) << "BEGIN_SCENE RESOLUTION 16 12\n"
                          "LIGHT CENTER 0 4 0 RAD 0.5 COLOR 1 1 1\n"
                          "PLANE CENTER 0 -1 0 NORMAL 0 1 0 TEXTURE AMBIENT 0.1 DIFFUSE 0.9 "
                          "SPECULAR 0 OPACITY 1 COLOR 1 1 1 TEXFUNC 0\nEND_SCENE\n";
    auto hard_in_stats = [&](const std::string& flags, const std::string& want_line) {
        const std::string stats = path("d.json");
        const CliResult r = run_fastrt(dat + " --threads 1 -v " + flags + " --stats " + stats +
                                       " -o " + path("d.png"));
        EXPECT_EQ(r.exit_code, 0) << r.output;
        EXPECT_NE(r.output.find(want_line), std::string::npos) << r.output;
        std::ifstream in(stats);
        return nlohmann::json::parse(in)["settings"]["hard_shadows"].get<bool>();
    };
    EXPECT_TRUE(hard_in_stats("", "shadows hard"));
    EXPECT_TRUE(hard_in_stats("--hard-shadows", "shadows hard"));
    EXPECT_FALSE(hard_in_stats("--soft-shadows", "plan: soft shadows: adaptive"));
    const CliResult both = run_fastrt(dat + " --hard-shadows --soft-shadows -o " + path("x.png"));
    EXPECT_EQ(both.exit_code, 2);
    EXPECT_NE(both.output.find("--hard-shadows excludes --soft-shadows"), std::string::npos)
        << both.output;
    EXPECT_FALSE(fs::exists(path("x.png")));
}

TEST_F(Cli, StatsReportRaysByKindAndNaiveCountsMatch) {
    const std::string stats = path("s.json");
    const CliResult r = run_fastrt(
        "--width 40 --height 30 -q --sampling naive --spp 4 --threads 2 "
        "--stats " +
        stats + " -o " + path("n.png"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(r.output.empty()) << "--quiet printed: " << r.output;
    std::ifstream in(stats);
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j["rays"]["camera"].get<long>(), 40 * 30 * 4);
    EXPECT_EQ(j["rays"]["corner"].get<long>(), 0);
    EXPECT_GT(j["rays"]["shadow"].get<long>(), 0);
    EXPECT_EQ(j["threads"].get<int>(), 2);
    EXPECT_FALSE(j["settings"]["adaptive_aa"].get<bool>());
    EXPECT_GT(j["wall_seconds"].get<double>(), 0.0);
    // Every setting that decides the image is in the report, defaults included.
    EXPECT_EQ(j["settings"]["shadow_probes"].get<int>(), 5);
    EXPECT_EQ(j["settings"]["corner_sample_factor"].get<int>(), 4);
    EXPECT_EQ(j["settings"]["aa_noise_sigmas"].get<float>(), 2.0f);
    EXPECT_EQ(j["settings"]["aa_corner_weight"].get<float>(), 2.0f);
}

TEST_F(Cli, AdaptiveAaOnlyRowIsOneCommand) {
    const std::string stats = path("s.json");
    ASSERT_EQ(run_fastrt("--width 40 --height 30 -q --sampling naive --adaptive-aa on --stats " +
                         stats + " -o " + path("n.png"))
                  .exit_code,
              0);
    std::ifstream in(stats);
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_TRUE(j["settings"]["adaptive_aa"].get<bool>());
    EXPECT_FALSE(j["settings"]["adaptive_shadows"].get<bool>());
    // Each band of tile_rows rows traces its own (41 x (rows + 1)) corner grid, and at most
    // the ring of 2 x 43 + 2 x (rows + 1) corners around it that the curvature test reads.
    const long rows = j["tile_rows"].get<long>();
    const long bands = (30 + rows - 1) / rows;
    EXPECT_GE(j["rays"]["corner"].get<long>(), 41 * (30 + bands));
    EXPECT_LE(j["rays"]["corner"].get<long>(), 41 * (30 + bands) + bands * 86 + 2 * (30 + bands));
}

TEST_F(Cli, HeatmapAndExrAreWritten) {
    const std::string heat = path("h.png"), exr = path("f.exr");
    ASSERT_EQ(run_fastrt("--width 32 --height 24 -q --heatmap " + heat + " --exr " + exr + " -o " +
                         path("i.png"))
                  .exit_code,
              0);
    EXPECT_EQ(read_png(heat).width, 32);
    EXPECT_EQ(read_exr(exr).height, 24);
}

TEST_F(Cli, PreviewEveryRewritesThePreviewAsTilesArrive) {
    const std::string out = path("p.png");
    ASSERT_EQ(
        run_fastrt("--width 40 --height 30 --tile-rows 5 --preview-every 0.000001 -q -o " + out)
            .exit_code,
        0);
    const Image preview = read_png(path("p.preview.png"));
    EXPECT_EQ(preview.width, 40);
    EXPECT_EQ(preview.height, 30);
}

TEST_F(Cli, CheckpointResumeOfAFinishedRenderGivesTheSameImage) {
    const std::string ck = path("ck.bin");
    const std::string args = "--width 40 --height 30 -q --checkpoint " + ck;
    ASSERT_EQ(run_fastrt(args + " --exr " + path("a.exr") + " -o " + path("a.png")).exit_code, 0);
    const CliResult r =
        run_fastrt(args + " --resume --exr " + path("b.exr") + " -o " + path("b.png"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const Image a = read_exr(path("a.exr")), b = read_exr(path("b.exr"));
    EXPECT_EQ(std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(Vec3)), 0);
    // Other settings: refused, one line, exit 2.
    const CliResult other = run_fastrt(args + " --spp 3 --resume -o " + path("c.png"));
    EXPECT_EQ(other.exit_code, 2);
    EXPECT_EQ(line_count(other.output), 1) << other.output;
    EXPECT_EQ(other.output.rfind(ck + ": ", 0), 0u) << other.output;
    EXPECT_EQ(run_fastrt("--resume -o " + path("d.png")).exit_code, 2);  // needs --checkpoint
}

TEST_F(Cli, ReferenceReportsTheErrorInStatsAndOnTheLastLine) {
    const std::string base = "--width 40 --height 30 ";
    ASSERT_EQ(run_fastrt(base + "-q --exr " + path("ref.exr") + " -o " + path("ref.png")).exit_code,
              0);
    // The same render against itself: RMSE 0, PSNR infinite (null in JSON).
    const CliResult same = run_fastrt(base + "--reference " + path("ref.exr") + " --stats " +
                                      path("s.json") + " -o " + path("a.png"));
    ASSERT_EQ(same.exit_code, 0) << same.output;
    std::ifstream in(path("s.json"));
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j["error"]["rmse"].get<double>(), 0.0);
    EXPECT_TRUE(j["error"]["psnr_db"].is_null());
    EXPECT_EQ(j["error"]["space"], "linear");
    EXPECT_EQ(j["error"]["rmse_units"], "linear radiance");
    const std::string last =
        same.output.substr(same.output.rfind('\n', same.output.size() - 2) + 1);
    EXPECT_NE(last.find("RMSE 0"), std::string::npos) << last;
    // Fewer samples against it: a positive error; against the PNG: in 8-bit sRGB codes.
    const CliResult fewer =
        run_fastrt(base + "-q --spp 1 --shadow-samples 1 --reference " + path("ref.png") +
                   " --stats " + path("t.json") + " -o " + path("b.png"));
    ASSERT_EQ(fewer.exit_code, 0) << fewer.output;
    std::ifstream in2(path("t.json"));
    const nlohmann::json k = nlohmann::json::parse(in2);
    EXPECT_GT(k["error"]["rmse"].get<double>(), 0.0);
    EXPECT_EQ(k["error"]["space"], "srgb8");
    EXPECT_EQ(k["error"]["rmse_units"], "8-bit sRGB codes (0 to 255)");
    // A reference of another size: one line, exit 2, before rendering.
    const CliResult other = run_fastrt("--width 41 --height 30 --reference " + path("ref.exr") +
                                       " -o " + path("c.png"));
    EXPECT_EQ(other.exit_code, 2);
    EXPECT_EQ(other.output, path("ref.exr") + ": reference is 40x30, the render is 41x30\n");
    EXPECT_FALSE(fs::exists(path("c.png")));
}

TEST_F(Cli, BadSceneIsOneLineExitTwoAndNoOutput) {
    const std::string scene = write("bad.json",
                                    "{\n  \"objects\": [\n    {\"type\": \"sphere\", \"center\": "
                                    "[0, 0, 0], \"radius\": -1}\n  ]\n}\n");
    const std::string out = path("never.png");
    const CliResult r = run_fastrt(scene + " -o " + out);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.output, scene + ": objects[0].radius: must be in [0, 1e+17], got -1\n");
    EXPECT_FALSE(fs::exists(out));
}

TEST_F(Cli, SyntaxErrorNamesLineAndColumn) {
    const std::string scene = write("syntax.json", "{\n  \"image\": {\"width\": 10,}\n}\n");
    const CliResult r = run_fastrt(scene + " -o " + path("never.png"));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.output.rfind(scene + ":2:", 0), 0u) << r.output;
    EXPECT_EQ(line_count(r.output), 1) << r.output;
    EXPECT_FALSE(fs::exists(path("never.png")));
}

TEST_F(Cli, MissingSceneFileIsBadInput) {
    const CliResult r = run_fastrt(path("nope.json") + " -o " + path("never.png"));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(line_count(r.output), 1) << r.output;
    EXPECT_NE(r.output.find("nope.json"), std::string::npos);
}

TEST_F(Cli, UnwritableOutputIsReportedBeforeRendering) {
    // A full-size render would take seconds; the error must come first and fast.
    const CliResult r = run_fastrt("-o " + path("no/such/folder/out.png"));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(line_count(r.output), 1) << r.output;
    EXPECT_NE(r.output.find("no/such/folder/out.png"), std::string::npos) << r.output;
    const CliResult s = run_fastrt("-q -o " + path("ok.png") + " --stats " + path("x/y.json"));
    EXPECT_EQ(s.exit_code, 2);
    EXPECT_FALSE(fs::exists(path("ok.png")));
}

// Names in the folder other than `keep`: leftovers such as ".<out>.<pid>.tmp".
std::vector<std::string> others(const fs::path& dir, const std::vector<std::string>& keep) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        if (std::find(keep.begin(), keep.end(), name) == keep.end()) names.push_back(name);
    }
    return names;
}

// A run that needs only the PNG streams it (no film); --exr keeps the film. Both must write the
// same file, with full-width bands and with narrow tiles that wait for their band.
TEST_F(Cli, StreamedPngIsTheFilmPathsPng) {
    const std::string common = "--width 61 --height 37 --spp 4 -q ";
    ASSERT_EQ(
        run_fastrt(common + "-o " + path("film.png") + " --exr " + path("film.exr")).exit_code, 0);
    ASSERT_EQ(run_fastrt(common + "-o " + path("stream.png")).exit_code, 0);
    ASSERT_EQ(
        run_fastrt(common + "--stats " + path("s.json") + " -o " + path("stats.png")).exit_code, 0);
    ASSERT_EQ(run_fastrt(common + "--tile-rows 5 --tile-cols 7 -o " + path("narrow.png")).exit_code,
              0);
    ASSERT_EQ(run_fastrt(common + "--tile-rows 1 --tile-cols 60 --threads 1 -o " + path("thin.png"))
                  .exit_code,
              0);
    const std::string film = testing::slurp(path("film.png"));
    ASSERT_GT(film.size(), 100u);
    for (const char* name : {"stream.png", "stats.png", "narrow.png", "thin.png"}) {
        EXPECT_EQ(testing::slurp(path(name)), film) << name;
    }
    EXPECT_TRUE(others(dir_, {"film.png", "film.exr", "stream.png", "s.json", "stats.png",
                              "narrow.png", "thin.png"})
                    .empty());

    // --verbose says which path a run took.
    const CliResult v = run_fastrt("--width 8 --height 8 -v -o " + path("v.png"));
    EXPECT_NE(v.output.find("output: PNG encoded as the bands finish"), std::string::npos)
        << v.output;
    const CliResult w =
        run_fastrt("--width 8 --height 8 -v --heatmap " + path("h.png") + " -o " + path("v.png"));
    EXPECT_NE(w.output.find("output: whole film kept"), std::string::npos) << w.output;
    // ... and the refinement settings in effect.
    const CliResult r = run_fastrt(
        "--width 8 --height 8 -v --corner-sample-factor 3 "
        "--aa-noise-sigmas 1.5 --aa-corner-weight 0.5 -o " +
        path("v.png"));
    EXPECT_NE(r.output.find("corners take 3x the light and AO samples; differences within 1.5 "
                            "sigma of their noise do not refine; a refined pixel's corners count "
                            "as 0.5 samples"),
              std::string::npos)
        << r.output;
}

// A write that fails halfway through the image (a file size limit standing in for a full disk;
// SIGXFSZ ignored so that the write fails instead of killing fastrt) is an error that names the
// file and leaves neither the output nor a temporary file behind, streamed or not.
TEST_F(Cli, WriteFailureLeavesNoOutput) {
    const std::string out = path("big.png");
    for (const std::string& extra :
         {std::string(), std::string("--tile-cols 50 "), "--exr " + path("x.exr") + " "}) {
        SCOPED_TRACE(extra);
        const CliResult r = run_fastrt("--width 400 --height 300 -q " + extra + "-o " + out,
                                       "trap '' XFSZ; ulimit -f 16; ");  // 16 KiB
        EXPECT_EQ(r.exit_code, 2) << r.output;
        EXPECT_NE(r.output.find(out + ": cannot write (File too large)"), std::string::npos)
            << r.output;
        EXPECT_TRUE(others(dir_, {}).empty());
    }
}

// SIGTERM in the middle of a streamed render: exit 3, no output and no temporary file, and the
// preview (the rows done, black below) as the film path writes one.
TEST_F(Cli, InterruptedStreamedRenderLeavesNoOutput) {
    const std::string out = path("out.png");
    const std::string log = path("log.txt");
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        // Only async-signal-safe calls between fork and exec (the test process has threads).
        const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd < 0 || ::dup2(fd, 2) < 0) ::_exit(127);
        ::execl(FASTRT_BINARY, FASTRT_BINARY, "--width", "400", "--height", "300", "--spp", "64",
                "--threads", "1", "-o", out.c_str(), static_cast<char*>(nullptr));
        ::_exit(127);
    }
    // The streamed PNG's temporary file exists from the start of the render.
    const std::string tmp = temporary_path(out, pid);
    for (int i = 0; i < 2000 && !fs::exists(tmp); ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    EXPECT_TRUE(fs::exists(tmp));
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // a few bands
    ::kill(pid, SIGTERM);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status));
    const std::string text = testing::slurp(log);
    EXPECT_EQ(WEXITSTATUS(status), 3) << text;
    EXPECT_NE(text.find("stopped by SIGTERM"), std::string::npos) << text;
    EXPECT_FALSE(fs::exists(out));
    EXPECT_TRUE(others(dir_, {"out.preview.png", "log.txt"}).empty());
    const Image preview = read_png(path("out.preview.png"));
    EXPECT_EQ(preview.width, 400);
    EXPECT_EQ(preview.height, 300);
    EXPECT_EQ(preview.at(200, 299), Vec3(0.0f));  // not rendered yet: black
}

TEST_F(Cli, OutOfRangeOptionsAreRejected) {
    EXPECT_EQ(run_fastrt("--spp 0").exit_code, 2);
    EXPECT_EQ(run_fastrt("--sampling sometimes").exit_code, 2);
    EXPECT_EQ(run_fastrt("--width 0").exit_code, 2);
    EXPECT_EQ(run_fastrt("--width 65536 --height 65536 -o " + path("big.png")).exit_code, 2);
    EXPECT_FALSE(fs::exists(path("big.png")));
}

}  // namespace
}  // namespace fastrt
