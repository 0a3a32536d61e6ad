// The run's files must be distinct (src/app/output_paths.h): every pair of roles, the ways one
// file has several names (., .., symbolic and hard links), the derived names (preview,
// temporary, probe), and the scene loaders' list of the files they read.
#include "app/output_paths.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/base/file_io.h"
#include "common/scene/scene_loader.h"
#include "temp_folder_test.h"

namespace fastrt {
namespace {

namespace fs = std::filesystem;

constexpr long kPid = 4242;

class OutputPaths : public testing::TempFolderTest {
  protected:
    OutputPaths() : TempFolderTest("fastrt_paths_") {}
    std::string touch(const std::string& name, const std::string& text = "x") const {
        fs::create_directories(fs::path(file(name)).parent_path());
        std::ofstream(file(name)) << text;
        return file(name);
    }
    static std::vector<std::string> files_read_by(const std::string& scene) {
        std::vector<std::string> files;
        SceneLoadOptions options;
        options.files_read = &files;
        load_scene_file(scene, options);
        return files;
    }
};

// One of each role the command line and the scene can give, all distinct.
std::vector<RunPath> every_role(const std::string& dir) {
    return {{"the scene file", dir + "/scene.json", false},
            {"a file the scene reads", dir + "/mesh.obj", false},
            {"a file the scene reads", dir + "/part.inc", false},
            {"--reference", dir + "/ref.exr", false},
            {"-o", dir + "/out.png", true},
            {"the preview", dir + "/out.preview.png", true},
            {"--exr", dir + "/out.exr", true},
            {"--stats", dir + "/stats.json", true},
            {"--heatmap", dir + "/heat.png", true},
            {"--checkpoint", dir + "/run.ckpt", true}};
}

TEST_F(OutputPaths, DistinctPathsPass) {
    EXPECT_FALSE(find_path_clash(every_role(dir_.string()), kPid));
}

TEST_F(OutputPaths, EveryPairOfRolesWithAnOutputClashes) {
    const std::vector<RunPath> base = every_role(dir_.string());
    for (std::size_t i = 0; i < base.size(); ++i) {
        for (std::size_t j = i + 1; j < base.size(); ++j) {
            std::vector<RunPath> paths = base;
            paths[j].path = paths[i].path;
            const auto clash = find_path_clash(paths, kPid);
            const std::string pair = base[i].role + " / " + base[j].role;
            if (!base[i].output && !base[j].output) {
                EXPECT_FALSE(clash) << "two inputs may share a file: " << pair;
                continue;
            }
            ASSERT_TRUE(clash) << pair;
            EXPECT_EQ(clash->first.role, base[i].role) << pair;
            EXPECT_EQ(clash->second.role, base[j].role) << pair;
        }
    }
}

TEST_F(OutputPaths, TheSameNameWrittenDifferently) {
    EXPECT_TRUE(same_file("a.png", "./a.png"));
    EXPECT_TRUE(same_file("a.png", fs::absolute("a.png").string()));
    EXPECT_TRUE(same_file(file("a.png"), dir_.string() + "/./a.png"));
    EXPECT_TRUE(same_file(file("a.png"), dir_.string() + "//a.png"));
    EXPECT_FALSE(same_file(file("a.png"), file("b.png")));
    EXPECT_FALSE(same_file(file("a.png"), file("a.png.tmp")));
}

TEST_F(OutputPaths, DotDotIsResolved) {
    // With and without the folder existing: a path not yet written compares too.
    EXPECT_TRUE(same_file(file("out.png"), dir_.string() + "/nosuch/../out.png"));
    fs::create_directories(dir_ / "sub");
    EXPECT_TRUE(same_file(file("out.png"), dir_.string() + "/sub/../out.png"));
    touch("out.png");
    EXPECT_TRUE(same_file(file("out.png"), dir_.string() + "/sub/../out.png"));
}

TEST_F(OutputPaths, DotDotThroughASymlinkGoesWhereTheLinkPoints) {
    fs::create_directories(dir_ / "real" / "inner");
    fs::create_directory_symlink(dir_ / "real" / "inner", dir_ / "link");
    // link/.. is real/, not the test folder: the file system's answer, not the lexical one.
    EXPECT_TRUE(same_file(dir_.string() + "/link/../x.png", file("real/x.png")));
    EXPECT_FALSE(same_file(dir_.string() + "/link/../x.png", file("x.png")));
}

TEST_F(OutputPaths, SymbolicLinkIsItsTarget) {
    const std::string scene = touch("scene.json");
    fs::create_symlink(scene, file("link.json"));
    EXPECT_TRUE(same_file(scene, file("link.json")));
    // A dangling link names the file it would create.
    fs::create_symlink(file("later.png"), file("dangling.png"));
    EXPECT_TRUE(same_file(file("later.png"), file("dangling.png")));
}

TEST_F(OutputPaths, HardLinkIsTheSameFile) {
    const std::string scene = touch("scene.json");
    fs::create_hard_link(scene, file("hard.json"));
    EXPECT_TRUE(same_file(scene, file("hard.json")));
    const auto clash = find_path_clash(
        {{"the scene file", scene, false}, {"--stats", file("hard.json"), true}}, kPid);
    ASSERT_TRUE(clash);
    EXPECT_EQ(path_clash_message(*clash), "--stats and the scene file name the same file '" +
                                              file("hard.json") + "' and '" + scene +
                                              "'; give each output its own file");
}

TEST_F(OutputPaths, TemporaryAndProbeNamesAreOutputsToo) {
    const std::string out = file("out.png");
    EXPECT_EQ(temporary_path(out), file(".out.png." + std::to_string(::getpid()) + ".tmp"));
    for (const std::string suffix : {".tmp", ".probe"}) {
        const auto clash =
            find_path_clash({{"the scene file", file("scene.json"), false},
                             {"-o", out, true},
                             {"--stats", file(".out.png." + std::to_string(kPid) + suffix), true}},
                            kPid);
        ASSERT_TRUE(clash) << suffix;
        EXPECT_EQ(clash->second.role, "--stats");
        EXPECT_NE(clash->first.role.find("of -o"), std::string::npos) << clash->first.role;
        // Another process's temporary name is not ours.
        EXPECT_FALSE(find_path_clash(
            {{"-o", out, true}, {"--stats", file(".out.png.1" + suffix), true}}, kPid));
    }
    // An input under an output's temporary name would be replaced by the rename.
    EXPECT_TRUE(find_path_clash(
        {{"the scene file", file(".out.png.42.tmp"), false}, {"-o", out, true}}, 42));
}

// Every legal output name (up to NAME_MAX, 255 bytes) has temporary and probe names that fit
// too, and two long names that share their first bytes keep distinct temporaries.
TEST_F(OutputPaths, TemporaryNamesFitNameMaxForAnyLegalName) {
    const long big_pid = 4194304;  // Linux's largest pid_max
    for (const std::size_t length : {5u, 200u, 201u, 252u, 255u}) {
        const std::string name = std::string(length - 4, 'x') + ".png";
        for (const std::string& p :
             {temporary_path(file(name), big_pid), probe_path(file(name), big_pid)}) {
            EXPECT_EQ(fs::path(p).parent_path(), dir_) << length;
            EXPECT_LE(fs::path(p).filename().string().size(), 255u) << length;
            EXPECT_EQ(fs::path(p).filename().string()[0], '.') << length;
        }
    }
    const std::string a = std::string(240, 'a') + "1.png";
    const std::string b = std::string(240, 'a') + "2.png";
    EXPECT_NE(temporary_path(a, 7), temporary_path(b, 7));
    EXPECT_FALSE(find_path_clash({{"-o", a, true}, {"--heatmap", b, true}}, 7));
    // A cut never splits a UTF-8 character: 199 ASCII bytes, then 2-byte characters.
    std::string utf8(199, 'u');
    for (int i = 0; i < 20; ++i) utf8 += "\xc3\xa9";
    const std::string tmp = fs::path(temporary_path(utf8 + ".png", 7)).filename().string();
    EXPECT_EQ(tmp.substr(0, 201), "." + std::string(199, 'u') + "~");
}

// The message for the options' run, or "" when nothing clashes.
std::string clash_message(const CliOptions& opt) {
    const auto clash = find_path_clash(run_paths(opt, {opt.scene_path}), kPid);
    return clash ? path_clash_message(*clash) : "";
}

TEST_F(OutputPaths, RunPathsNameThePreviewAndTheDefaultOutput) {
    CliOptions opt;
    opt.scene_path = "scenes/a.json";
    const std::string tail = "; give each output its own file";
    opt.checkpoint_path = "a.preview.png";
    EXPECT_EQ(clash_message(opt),
              "the preview and --checkpoint name the same file 'a.preview.png'" + tail);
    opt.checkpoint_path = "./a.png";
    EXPECT_EQ(
        clash_message(opt),
        "the default output and --checkpoint name the same file 'a.png' and './a.png'" + tail);
    opt.checkpoint_path = "a.ckpt";
    opt.stats_path = "scenes/a.json";
    EXPECT_EQ(clash_message(opt),
              "--stats and the scene file name the same file 'scenes/a.json'" + tail);
    opt.stats_path.clear();
    opt.reference_path = opt.scene_path;  // a strange reference, but reading twice harms nothing
    EXPECT_EQ(clash_message(opt), "");
}

TEST_F(OutputPaths, CheckpointWithResumeIsNoClashWithItself) {
    CliOptions opt;
    opt.checkpoint_path = "run.ckpt";
    opt.resume = true;
    EXPECT_NO_THROW(check_distinct_paths(opt, {}));
}

TEST_F(OutputPaths, JsonLoaderListsTheSceneAndItsMeshes) {
    touch("m/tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    const std::string scene =
        touch("scene.json", R"({"objects": [{"type": "mesh", "file": "m/tri.obj"}]})");
    const std::vector<std::string> files = files_read_by(scene);
    ASSERT_EQ(files.size(), 2u);
    EXPECT_EQ(files[0], scene);
    EXPECT_TRUE(same_file(files[1], file("m/tri.obj"))) << files[1];
}

TEST_F(OutputPaths, TachyonLoaderListsTheSceneAndItsIncludes) {
    const std::string white =
        "TEXTURE AMBIENT 0.1 DIFFUSE 0.9 SPECULAR 0 OPACITY 1 COLOR 1 1 1 TEXFUNC 0\n";
    const std::string scene =
        touch("main.dat", "BEGIN_SCENE\nRESOLUTION 20 10\nINCLUDE sub/part.dat\nEND_SCENE\n");
    touch("sub/part.dat", "INCLUDE more.inc\n");
    touch("sub/more.inc", "SPHERE CENTER 0 0 0 RAD 2 " + white);
    const std::vector<std::string> files = files_read_by(scene);
    ASSERT_EQ(files.size(), 3u);
    EXPECT_EQ(files[0], scene);
    EXPECT_TRUE(same_file(files[1], file("sub/part.dat"))) << files[1];
    EXPECT_TRUE(same_file(files[2], file("sub/more.inc"))) << files[2];
}

}  // namespace
}  // namespace fastrt
