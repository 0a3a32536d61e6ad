// A movie's command line: --frame-range, output patterns, --frames lists, the movie plan,
// and the idle time of its workers.
#include <algorithm>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "app/cli_options.h"
#include "app/frame_list.h"
#include "app/frame_range.h"
#include "app/movie_plan.h"
#include "app/output_pattern.h"
#include "app/worker_timeline.h"
#include "common/scene/scene_loader.h"
#include "temp_folder_test.h"

namespace fastrt {
namespace {

using Frames = std::vector<int>;

// The message of the std::invalid_argument that `f` throws ("" when it throws none).
template <typename F>
std::string refusal(F f) {
    try {
        f();
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "";
}

TEST(FrameRange, EveryForm) {
    EXPECT_EQ(parse_frame_range("", 4), (Frames{1, 2, 3, 4}));
    EXPECT_EQ(parse_frame_range("3", 4), (Frames{3}));
    EXPECT_EQ(parse_frame_range("2-4", 4), (Frames{2, 3, 4}));
    EXPECT_EQ(parse_frame_range("1-12x5", 20), (Frames{1, 6, 11}));
    EXPECT_EQ(parse_frame_range("1-11x5", 20), (Frames{1, 6, 11}));
    EXPECT_EQ(parse_frame_range("3,5-7", 10), (Frames{3, 5, 6, 7}));
    EXPECT_EQ(parse_frame_range("5-5", 5), (Frames{5}));
    // Overlaps and any order: each frame once, in order.
    EXPECT_EQ(parse_frame_range("4,1-3,2", 4), (Frames{1, 2, 3, 4}));
    EXPECT_EQ(parse_frame_range("1-100x50,007", 100), (Frames{1, 7, 51}));
}

TEST(FrameRange, EveryErrorNamesItsPart) {
    struct Case {
        const char* spec;
        const char* message;
    };
    const Case cases[] = {
        {"0", "--frame-range: \"0\": a frame number 0: frames are numbered from 1"},
        {"0-3", "--frame-range: \"0-3\": a frame number 0: frames are numbered from 1"},
        {"4-2", "--frame-range: \"4-2\": a reversed range (the first frame is after the last)"},
        {"1-5", "--frame-range: \"1-5\": frame 5 is past the end: there are 4 frames"},
        {"2,9", "--frame-range: \"9\": frame 9 is past the end: there are 4 frames"},
        {"1-4x0", "--frame-range: \"1-4x0\": a step 0: it must be at least 1"},
        {"a", "--frame-range: \"a\": expected a frame number (a whole number), got \"a\""},
        {"1-", "--frame-range: \"1-\": expected a frame number (a whole number), got \"\""},
        {"-2", "--frame-range: \"-2\": expected a frame number (a whole number), got \"\""},
        {"1-3x", "--frame-range: \"1-3x\": expected a step (a whole number), got \"\""},
        {"1-3y2",
         "--frame-range: \"1-3y2\": expected a frame number (a whole number), got "
         "\"3y2\""},
        {"1,,2", "--frame-range: \"1,,2\": an empty part (two commas, or one at an end)"},
        {"1,", "--frame-range: \"1,\": an empty part (two commas, or one at an end)"},
        {" 1", "--frame-range: \" 1\": expected a frame number (a whole number), got \" 1\""},
        {"99999999999", "--frame-range: \"99999999999\": a frame number too large"},
    };
    for (const Case& c : cases) {
        EXPECT_EQ(refusal([&] { parse_frame_range(c.spec, 4); }), c.message) << c.spec;
    }
    EXPECT_EQ(refusal([] { parse_frame_range("1", 0); }),
              "--frame-range: \"1\": frame 1 is past the end: there are 0 frames");
    EXPECT_NE(refusal([] { parse_frame_range("", 0); }).find("selects no frame"),
              std::string::npos);
}

TEST(OutputPattern, Conversions) {
    EXPECT_EQ(OutputPattern("f-%d.png", "-o").name(7), "f-7.png");
    EXPECT_EQ(OutputPattern("f-%04d.png", "-o").name(7), "f-0007.png");
    EXPECT_EQ(OutputPattern("f-%04d.png", "-o").name(123456), "f-123456.png");
    EXPECT_EQ(OutputPattern("f-%3d.png", "-o").name(7), "f-  7.png");
    EXPECT_EQ(OutputPattern("%05d", "-o").name(42), "00042");
    EXPECT_EQ(OutputPattern("100%%-%d.png", "-o").name(3), "100%-3.png");
    EXPECT_TRUE(OutputPattern("a%d", "-o").has_conversion());
    EXPECT_FALSE(OutputPattern("plain.png", "-o").has_conversion());
    EXPECT_FALSE(OutputPattern("100%%.png", "-o").has_conversion());
    EXPECT_EQ(OutputPattern("100%%.png", "-o").name(9), "100%.png");
    EXPECT_EQ(OutputPattern("dir%1d/x.png", "-o").name(2), "dir2/x.png");
}

TEST(OutputPattern, RefusedConversions) {
    const char* bad = "'%' must begin %d, %5d or %05d (the frame number) or be written %%";
    for (const char* text :
         {"a%s.png", "a%.png", "a%", "%x", "%-4d", "%0d", "%1234567890d", "%4.2d", "%ld"}) {
        EXPECT_EQ(refusal([&] { OutputPattern(text, "--exr"); }),
                  std::string("--exr: \"") + text + "\": " + bad)
            << text;
    }
    EXPECT_EQ(refusal([] { OutputPattern("%d-%d.png", "-o"); }),
              "-o: \"%d-%d.png\": more than one %d conversion");
}

class FrameListTest : public testing::TempFolderTest {
  protected:
    FrameListTest() : TempFolderTest("fastrt_frame_list_") {}

    std::string write(const std::string& name, const std::string& text) {
        std::ofstream(file(name), std::ios::binary) << text;
        return file(name);
    }

    std::string list_error(const std::string& path) {
        try {
            read_frame_list(path);
        } catch (const SceneError& e) {
            return e.what();
        }
        return "";
    }
};

TEST_F(FrameListTest, PathsCommentsBlanks) {
    const std::string list = write(
        "movie.txt", "# a movie\n\nf1.json\n  sub/f2.dat  \r\n\t# not a frame\n-\n/abs/f3.json");
    const std::vector<std::string> scenes = read_frame_list(list);
    ASSERT_EQ(scenes.size(), 4u);
    EXPECT_EQ(scenes[0], file("f1.json"));
    EXPECT_EQ(scenes[1], file("sub/f2.dat"));
    EXPECT_EQ(scenes[2], "-");
    EXPECT_EQ(scenes[3], "/abs/f3.json");
}

TEST_F(FrameListTest, Errors) {
    const std::string with_options = write("opts.txt", "a.json\n  b.json --spp 4\n");
    EXPECT_EQ(list_error(with_options),
              with_options +
                  ":2:10: one scene path per line; options after it (\"--spp 4\") are for "
                  "fastrt-frames.sbatch, not --frames");
    const std::string empty = write("empty.txt", "# nothing\n\n");
    EXPECT_EQ(list_error(empty), empty + ": the frame list names no scene");
    EXPECT_EQ(list_error(file("missing.txt")),
              file("missing.txt") + ": cannot read the frame list (--frames)");
    EXPECT_EQ(list_error(dir_.string()), dir_.string() + ": cannot read the frame list (--frames)");
}

TEST_F(FrameListTest, PlanAndFrameOptions) {
    CliOptions o;
    o.frames_list = write("movie.txt", "a.json\nb.json\nc.json\n");
    o.frame_range = "2-3";
    o.output = file("out-%03d.png");
    o.checkpoint_path = file("ck-%d.bin");
    const MoviePlan plan = plan_movie(o);
    EXPECT_TRUE(plan.movie);
    EXPECT_EQ(plan.list_size, 3);
    ASSERT_EQ(plan.frames.size(), 2u);
    EXPECT_EQ(plan.frames[0].number, 2);
    EXPECT_EQ(plan.frames[1].scene, file("c.json"));
    const CliOptions f = frame_options(o, plan.frames[1]);
    EXPECT_EQ(f.scene_path, file("c.json"));
    EXPECT_EQ(f.output, file("out-003.png"));
    EXPECT_EQ(f.checkpoint_path, file("ck-3.bin"));
    EXPECT_EQ(preview_png_path(f), file("out-003.preview.png"));
    EXPECT_EQ(frame_label(plan, plan.frames[0]), "frame 2 of 3 (\"" + file("b.json") + "\")");

    // Finished: the PNG exists and the checkpoint does not.
    EXPECT_FALSE(frame_is_finished(f));
    write("out-003.png", "png");
    EXPECT_TRUE(frame_is_finished(f));
    write("ck-3.bin", "tiles");
    EXPECT_FALSE(frame_is_finished(f));
    remove_frame_leftovers(f);
    EXPECT_TRUE(frame_is_finished(f));
}

TEST(MoviePlan, OneSceneIsNotAMovie) {
    CliOptions o;
    o.scene_paths = {"a.json"};
    o.output = "plain.png";
    const MoviePlan plan = plan_movie(o);
    EXPECT_FALSE(plan.movie);
    ASSERT_EQ(plan.frames.size(), 1u);
    EXPECT_EQ(frame_options(o, plan.frames[0]).output, "plain.png");
    CliOptions none;  // the bundled default scene
    EXPECT_EQ(plan_movie(none).frames.at(0).scene, "");
    o.frame_range = "2";
    EXPECT_NE(refusal([&] { plan_movie(o); }).find("past the end"), std::string::npos);
}

TEST(MoviePlan, SeveralFramesNeedPatterns) {
    CliOptions o;
    o.scene_paths = {"a.json", "b.json", "c.json"};
    EXPECT_EQ(refusal([&] { plan_movie(o); }),
              "-o: 3 frames need an output pattern with the frame number, e.g. -o "
              "'frame-%04d.png'");
    o.output = "movie.png";
    EXPECT_EQ(refusal([&] { plan_movie(o); }),
              "-o: \"movie.png\" names one file for 3 frames; give it the frame number, e.g. %04d");
    o.output = "m%d.png";
    EXPECT_EQ(refusal([&] { plan_movie(o); }), "");
    o.exr_path = "m.exr";
    EXPECT_EQ(refusal([&] { plan_movie(o); }),
              "--exr: \"m.exr\" names one file for 3 frames; give it the frame number, e.g. %04d");
    o.exr_path = "m%d.exr";
    o.heatmap_path = "h.png";
    EXPECT_NE(refusal([&] { plan_movie(o); }).find("--heatmap: \"h.png\" names one file"),
              std::string::npos);
    o.heatmap_path.clear();
    o.checkpoint_path = "c.bin";
    EXPECT_NE(refusal([&] { plan_movie(o); }).find("--checkpoint: \"c.bin\" names one file"),
              std::string::npos);
    o.checkpoint_path = "c%d.bin";
    o.reference_path = "ref.png";
    EXPECT_EQ(refusal([&] { plan_movie(o); }),
              "--reference: one reference image cannot match 3 frames; compare one frame at a "
              "time");
    // One frame of the three: a plain name is fine, the reference too.
    o.frame_range = "2";
    o.output = "one.png";
    EXPECT_EQ(refusal([&] { plan_movie(o); }), "");
    o.output = "bad%s.png";
    EXPECT_NE(refusal([&] { plan_movie(o); }).find("-o: \"bad%s.png\": '%' must begin"),
              std::string::npos);
}

// The command line's movie options as parsed (CLI11 takes a reversed vector).
CliOptions parsed(std::vector<std::string> args) {
    CLI::App app;
    CliOptions o;
    add_cli_options(app, o);
    std::reverse(args.begin(), args.end());
    app.parse(args);
    return o;
}

TEST(MovieCli, ScenesListRangeFlags) {
    const CliOptions several = parsed(
        {"a.json", "b.dat", "-o", "f%d.png", "--frame-range", "2", "--overwrite", "--keep-going"});
    EXPECT_EQ(several.scene_paths, (std::vector<std::string>{"a.json", "b.dat"}));
    EXPECT_EQ(several.scene_path, "");
    EXPECT_EQ(several.frame_range, "2");
    EXPECT_TRUE(several.overwrite);
    EXPECT_TRUE(several.keep_going);
    const CliOptions one = parsed({"a.json"});
    EXPECT_EQ(one.scene_path, "a.json");
    EXPECT_FALSE(one.overwrite || one.keep_going);
    EXPECT_EQ(parsed({"--frames", "m.txt"}).frames_list, "m.txt");
    EXPECT_THROW(parsed({"a.json", "--frames", "m.txt"}), CLI::ValidationError);
    EXPECT_THROW(parsed({"--frame-range", ""}), CLI::ValidationError);
    EXPECT_THROW(parsed({"--frames", ""}), CLI::ValidationError);
    EXPECT_THROW(parsed({"a.json", ""}), CLI::ValidationError);
}

protocol::WorkerStatsMsg worker_frame(double first, double last, double busy) {
    protocol::WorkerStatsMsg s;
    s.tiles = 1;
    s.busy_seconds = busy;
    s.event_seconds[static_cast<int>(protocol::WorkerEvent::FirstTileStarted)] = first;
    s.event_seconds[static_cast<int>(protocol::WorkerEvent::LastTileSent)] = last;
    return s;
}

TEST(MovieWorkerIdle, WithinAndBetweenFrames) {
    // Worker 0: frame 1 from 1 to 3 s (busy 1.5), frame 2 from 4 to 6 s (busy 2): of the 5 s
    // from its first tile to its last, 0.5 s idle in frame 1 and 1 s between the frames.
    // Worker 1: no tile in frame 1, frame 2 from 4.5 to 6 s busy 1.5: idle 0.
    const std::vector<std::vector<protocol::WorkerStatsMsg>> frames = {
        {worker_frame(1.0, 3.0, 1.5), protocol::WorkerStatsMsg{}},
        {worker_frame(4.0, 6.0, 2.0), worker_frame(4.5, 6.0, 1.5)}};
    EXPECT_DOUBLE_EQ(movie_worker_idle_seconds(frames), 1.5);
    EXPECT_DOUBLE_EQ(movie_worker_idle_seconds({}), 0.0);
}

}  // namespace
}  // namespace fastrt
