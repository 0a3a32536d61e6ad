// A Tachyon file read as the tokenizer goes (StreamedText): the same tokens at the same offsets
// as the whole text gives, across the reader's chunks and as its window moves along, the same
// "file:line:col" for any offset, and a file that changes while read refused.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/scene/scene_loader.h"
#include "common/scene/tachyon/streamed_text.h"
#include "common/scene/tachyon/tachyon_loader.h"
#include "common/scene/tachyon/tachyon_tokenizer.h"

namespace fastrt {
namespace {

namespace fs = std::filesystem;

// A file of its own, removed afterwards.
struct TempFile {
    explicit TempFile(const std::string& text)
        : path((fs::temp_directory_path() / ("fastrt_streamed_" + std::to_string(::getpid()) + "_" +
                                             std::to_string(counter++) + ".dat"))
                   .string()) {
        std::ofstream(path, std::ios::binary) << text;
    }
    ~TempFile() { fs::remove(path); }
    std::string path;
    static inline int counter = 0;
};

constexpr std::size_t kChunk = 64 << 10;  // the reader's chunk in these tests

// About 300 KB: lines of spheres, a comment and a long token each placed across the ends of
// the first two chunks, CRLF and tab separators.
std::string big_text() {
    std::string s = "BEGIN_SCENE\r\nRESOLUTION 8 8\n";
    const std::size_t chunk = kChunk;
    int i = 0;
    while (s.size() < 2 * chunk + 180000) {
        if (s.size() > chunk - 40 && s.size() < chunk) {
            s += "# a comment that runs over the end of the first chunk and on into the next\n";
        } else if (s.size() > 2 * chunk - 20 && s.size() < 2 * chunk) {
            s += std::string(100, 'x') + "\n";  // one token across the second boundary
        } else {
            s += "SPHERE CENTER " + std::to_string(i) + " 0.5\t-1 RAD 0.25 TEXTURE\n";
        }
        ++i;
    }
    return s + "END_SCENE\n";
}

std::vector<TachyonToken> all_tokens(TachyonTokenizer& t) {
    std::vector<TachyonToken> out;
    for (TachyonToken k = t.next(); !k.end(); k = t.next()) out.push_back(k);
    return out;
}

TEST(StreamedText, SameTokensAndPlacesAsTheWholeText) {
    const std::string text = big_text();
    const TempFile file(text);
    TachyonTokenizer whole(text, file.path);
    const std::vector<TachyonToken> want = all_tokens(whole);

    tachyon::StreamedText streamed(file.path, "f: ", std::uint64_t{1} << 30, "a Tachyon file",
                                   kChunk);
    TachyonTokenizer reader(streamed, file.path);
    std::size_t count = 0;
    for (TachyonToken k = reader.next(); !k.end(); k = reader.next(), ++count) {
        ASSERT_LT(count, want.size());
        ASSERT_EQ(k.text, want[count].text) << count;
        ASSERT_EQ(k.offset, want[count].offset) << count;
        if (count % 7 == 0) reader.compact(16 << 10);  // as between blocks
    }
    EXPECT_EQ(count, want.size());
    EXPECT_GT(streamed.base(), 2 * kChunk) << "the window moved along the file";
    EXPECT_LT(streamed.available(), kChunk + (16 << 10) + 200);
    // Places before and after what was given back read as in the whole text.
    for (const std::size_t at : {std::size_t{0}, std::size_t{27}, want[1000].offset,
                                 want[want.size() / 2].offset, want[want.size() - 3].offset}) {
        EXPECT_EQ(reader.where(at), whole.where(at)) << at;
    }
}

TEST(StreamedText, ALoadReadsTheSceneItGivesWhole) {
    std::string text = "BEGIN_SCENE RESOLUTION 4 4\n";
    for (int i = 0; i < 20000; ++i) {
        text += "SPHERE CENTER " + std::to_string(i) +
                ".25 1e5 -3 RAD 0.5 TEXTURE AMBIENT 0.1 DIFFUSE 0.9 SPECULAR 0 OPACITY 1 COLOR "
                "1 0 0 TEXFUNC 0\n";
    }
    text += "END_SCENE\n";
    const TempFile file(text);
    const Scene streamed = load_scene_file(file.path);
    const Scene whole = parse_scene_tachyon(text, file.path, "");
    ASSERT_EQ(streamed.spheres.size(), 20000u);
    ASSERT_EQ(whole.spheres.size(), 20000u);
    for (std::size_t i = 0; i < whole.spheres.size(); i += 997) {
        EXPECT_EQ(streamed.spheres[i].center, whole.spheres[i].center) << i;
    }
    EXPECT_EQ(streamed.spheres[19999].center, DVec3(19999.25, 1e5, -3));
}

TEST(StreamedText, AnErrorFarIntoABigFileNamesItsLine) {
    std::string text = "BEGIN_SCENE RESOLUTION 4 4\n";
    int lines = 1;
    while (text.size() < (std::size_t{11} << 20)) {  // the window moves twice
        text +=
            "SPHERE CENTER 1 2 3 RAD 0.5 TEXTURE AMBIENT 0.1 DIFFUSE 0.9 SPECULAR 0 "
            "OPACITY 1 COLOR 1 0 0 TEXFUNC 0\n";
        ++lines;
    }
    text += "SPHERE CENTER 1 2 three\n";
    const TempFile file(text);
    try {
        load_scene_file(file.path);
        FAIL() << "loaded";
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find(":" + std::to_string(lines + 1) + ":19: "),
                  std::string::npos)
            << e.what();
    }
}

// A VERTEXARRAY is one block, and its text is far larger than the window keeps: the window
// drops what the arrays have read (grammar_objects.cpp), every value is the one written, and an
// index out of range at the end still names its line and column.
TEST(StreamedText, AVertexArrayLargerThanTheWindowKeepsItsValuesAndPlaces) {
    const int n = 150000;  // about 6 MB of text, more than the 4 MiB the window keeps
    std::string text =
        "BEGIN_SCENE RESOLUTION 4 4\nVERTEXARRAY NUMVERTS " + std::to_string(n) + "\nCOORDS\n";
    for (int i = 0; i < n; ++i) text += std::to_string(i) + ".25 " + std::to_string(i % 7) + " 1\n";
    text += "NORMALS\n";
    for (int i = 0; i < n; ++i) text += "0 0 1\n";
    text += "TRIMESH " + std::to_string(n - 2) + "\n";
    for (int i = 0; i + 2 < n; ++i) {
        text +=
            std::to_string(i) + " " + std::to_string(i + 1) + " " + std::to_string(i + 2) + "\n";
    }
    const std::string good = text + "END_VERTEXARRAY\nEND_SCENE\n";
    const TempFile file(good);
    const Scene streamed = load_scene_file(file.path);
    ASSERT_EQ(streamed.meshes.size(), 1u);
    const Mesh& mesh = streamed.meshes[0];
    ASSERT_EQ(mesh.positions.size(), static_cast<std::size_t>(n));
    ASSERT_EQ(mesh.triangles.size(), static_cast<std::size_t>(n - 2));
    for (int i = 0; i < n; i += 1009) {
        EXPECT_EQ(mesh.positions[i], DVec3(i + 0.25, i % 7, 1)) << i;
        if (i + 2 < n) {
            EXPECT_EQ(mesh.triangles[i], UVec3(i, i + 1, i + 2)) << i;
        }
    }
    EXPECT_EQ(mesh.positions[n - 1], DVec3(n - 1 + 0.25, (n - 1) % 7, 1));

    // 3 lines of heads, n coordinates, NORMALS, n normals, TRIMESH, n - 2 triangles, TRIMESH 1.
    const long long line = 3 + n + 1 + n + 1 + (n - 2) + 1 + 1;
    const TempFile bad(text + "TRIMESH 1\n0 1 " + std::to_string(n) + "\nEND_VERTEXARRAY\n");
    try {
        load_scene_file(bad.path);
        FAIL() << "loaded";
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find(":" + std::to_string(line) + ":5: TRIMESH index"),
                  std::string::npos)
            << e.what();
    }
}

TEST(StreamedText, AFileThatGrowsWhileReadIsRefused) {
    const TempFile file("BEGIN_SCENE RESOLUTION 4 4\nEND_SCENE\n");
    tachyon::StreamedText streamed(file.path, "f.dat: ", 1 << 20, "a Tachyon file");
    std::ofstream(file.path, std::ios::app) << "SPHERE CENTER 0 0 0 RAD 1\n";
    try {
        while (streamed.fill()) {
        }
        FAIL() << "read to the end";
    } catch (const SceneError& e) {
        EXPECT_EQ(std::string(e.what()), "f.dat: changed while it was read (it grew)");
    }
}

TEST(StreamedText, AFileCutShortWhileReadEndsWhereItEnds) {
    const TempFile file("BEGIN_SCENE RESOLUTION 4 4\nEND_SCENE\n" + std::string(1000, ' '));
    tachyon::StreamedText streamed(file.path, "f.dat: ", 1 << 20, "a Tachyon file");
    fs::resize_file(file.path, 10);
    while (streamed.fill()) {
    }
    EXPECT_EQ(streamed.size(), 10u);
    EXPECT_EQ(std::string(streamed.data(), streamed.size()), "BEGIN_SCEN");
}

}  // namespace
}  // namespace fastrt
