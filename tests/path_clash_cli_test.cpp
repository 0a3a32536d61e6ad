// fastrt refuses command lines whose files clash (docs/robustness.md, "Paths"): each exits 2
// with one line on stderr before anything is written, and every file already there keeps its
// bytes. A legitimate --checkpoint FILE --resume still works.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "file_bytes.h"
#include "run_command.h"
#include "temp_folder_test.h"

namespace fastrt {
namespace {

namespace fs = std::filesystem;

class PathClashCli : public testing::TempFolderTest {
  protected:
    PathClashCli() : TempFolderTest("fastrt_clash_") {}

    void SetUp() override {
        TempFolderTest::SetUp();
        put("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
        put("scene.json",
            R"({"image": {"width": 16, "height": 12},
                "objects": [{"type": "sphere", "center": [0, 0, 3], "radius": 1}]})");
        put("mesh.json", R"({"image": {"width": 16, "height": 12},
                "objects": [{"type": "mesh", "file": "tri.obj"}]})");
        put("main.dat", "BEGIN_SCENE\nRESOLUTION 16 12\nINCLUDE part.inc\nEND_SCENE\n");
        put("part.inc",
            "SPHERE CENTER 0 0 3 RAD 1 TEXTURE AMBIENT 0.1 DIFFUSE 0.9 SPECULAR 0 OPACITY 1 "
            "COLOR 1 1 1 TEXFUNC 0\n");
        // Outputs of an earlier run, which a clash must not touch either.
        put("out.png", "an earlier image");
        put("scene.png", "an earlier default output");
        put("run.ckpt", "an earlier checkpoint");
        fs::create_directory(dir_ / "sub");
        fs::create_symlink("scene.json", dir_ / "link.json");
        fs::create_hard_link(dir_ / "scene.json", dir_ / "hard.json");
    }

    void put(const std::string& name, const std::string& bytes) const {
        std::ofstream(file(name), std::ios::binary) << bytes;
    }

    std::map<std::string, std::string> snapshot() const {
        std::map<std::string, std::string> files;
        for (const auto& entry : fs::recursive_directory_iterator(dir_)) {
            const std::string name = fs::relative(entry.path(), dir_).string();
            files[name] = entry.is_regular_file() ? testing::slurp(entry.path()) : "(not a file)";
        }
        return files;
    }

    // Runs fastrt in the test folder, so that relative paths are relative to it.
    // `output` is stderr alone.
    testing::CommandResult run_here(const std::string& args) const {
        return testing::run_command("cd '" + dir_.string() + "' && " + std::string(FASTRT_BINARY) +
                                    " " + args + " 2>&1 >/dev/null");
    }

    // `args` must be refused with one line that names both roles and `shown`.
    void expect_refused(const std::string& args, const std::string& roles,
                        const std::string& shown) const {
        SCOPED_TRACE(args);
        const auto before = snapshot();
        const testing::CommandResult r = run_here(args + " -q --threads 1");
        EXPECT_EQ(r.exit_code, 2) << r.output;
        ASSERT_FALSE(r.output.empty());
        EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << "not one line: " << r.output;
        EXPECT_EQ(r.output.rfind("fastrt: " + roles + " name the same file " + shown, 0), 0u)
            << r.output;
        EXPECT_NE(r.output.find("; give each output its own file"), std::string::npos) << r.output;
        EXPECT_EQ(snapshot(), before) << "a file changed, appeared or went";
    }
};

TEST_F(PathClashCli, CheckpointOverTheScene) {
    expect_refused("scene.json --checkpoint scene.json", "--checkpoint and the scene file",
                   "'scene.json'");
    expect_refused("scene.json --checkpoint scene.json --resume", "--checkpoint and the scene file",
                   "'scene.json'");
}

TEST_F(PathClashCli, StatsOverTheScene) {
    expect_refused("scene.json --stats scene.json", "--stats and the scene file", "'scene.json'");
}

TEST_F(PathClashCli, StatsOrHeatmapUnderThePngsName) {
    expect_refused("scene.json --stats out.png -o out.png", "-o and --stats", "'out.png'");
    expect_refused("scene.json --heatmap out.png -o out.png", "-o and --heatmap", "'out.png'");
}

TEST_F(PathClashCli, CheckpointUnderAnImagesName) {
    expect_refused("scene.json --exr run.exr --checkpoint run.exr", "--exr and --checkpoint",
                   "'run.exr'");
    expect_refused("scene.json --checkpoint scene.png", "the default output and --checkpoint",
                   "'scene.png'");
    expect_refused("scene.json --checkpoint ./scene.png", "the default output and --checkpoint",
                   "'scene.png' and './scene.png'");
    expect_refused("scene.json --checkpoint out.preview.png -o out.png",
                   "the preview and --checkpoint", "'out.preview.png'");
    expect_refused("scene.json --heatmap heat.png --checkpoint heat.png",
                   "--heatmap and --checkpoint", "'heat.png'");
}

TEST_F(PathClashCli, ReferenceIsTheOutput) {
    expect_refused("scene.json --reference out.png -o out.png", "-o and --reference", "'out.png'");
}

TEST_F(PathClashCli, AFileTheSceneReadsAsAnOutput) {
    expect_refused("mesh.json --stats tri.obj", "--stats and a file the scene reads", "'tri.obj'");
    expect_refused("main.dat --checkpoint part.inc", "--checkpoint and a file the scene reads",
                   "'part.inc'");
}

TEST_F(PathClashCli, OtherNamesOfOneFile) {
    expect_refused("scene.json --stats link.json", "--stats and the scene file",
                   "'link.json' and 'scene.json'");
    expect_refused("scene.json --stats hard.json", "--stats and the scene file",
                   "'hard.json' and 'scene.json'");
    expect_refused("scene.json --stats sub/../out.png -o out.png", "-o and --stats",
                   "'out.png' and 'sub/../out.png'");
}

TEST_F(PathClashCli, CheckpointWithResumeStillWorks) {
    const std::string args = "scene.json -q --threads 1 --checkpoint run.ckpt -o out.png";
    ASSERT_EQ(run_here(args).exit_code, 0);
    const std::string first = testing::slurp(dir_ / "out.png");
    fs::remove(dir_ / "out.png");
    const testing::CommandResult resumed = run_here(args + " --resume --stats stats.json");
    ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
    EXPECT_EQ(testing::slurp(dir_ / "out.png"), first);
    EXPECT_TRUE(fs::exists(dir_ / "stats.json"));
}

}  // namespace
}  // namespace fastrt
