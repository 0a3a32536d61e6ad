// Inline TEXTURE bodies met again by their text (InlineTextures, grammar.h): the same Materials,
// warnings and errors as reading every body, and the tokenizer's skip_if_next across a streamed
// file's chunks.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/scene/tachyon/streamed_text.h"
#include "common/scene/tachyon/tachyon_loader.h"
#include "common/scene/tachyon/tachyon_tokenizer.h"

namespace fastrt {
namespace {

namespace fs = std::filesystem;

const std::string kHead = "BEGIN_SCENE\nRESOLUTION 20 10\n";

std::string texture(const char* colour) {
    return std::string(
               "Texture\n  Ambient 0 Diffuse 0.65 Specular 0 Opacity 1\n"
               "  Phong Plastic 0.5 Phong_size 40 Color ") +
           colour + " TexFunc 0\n";
}

std::string sphere(double x, const std::string& tex) {
    return "Sphere\n  Center " + std::to_string(x) + " 0 0\n  Rad 1\n" + tex;
}

Scene parse(const std::string& body, std::vector<std::string>* warnings = nullptr) {
    SceneLoadOptions options;
    if (warnings) options.warn = [warnings](const std::string& w) { warnings->push_back(w); };
    return parse_scene_tachyon(kHead + body + "END_SCENE\n", "t.dat", "", options);
}

std::string error_of(const std::string& body) {
    try {
        parse(body);
    } catch (const SceneError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(TachyonInlineTextures, TextsMetAgainAreTheirFirstMaterial) {
    std::string body;
    const char* colours[] = {"1 0 0", "0 0 1", "1 0 0", "1 0 0", "0 0 1", "1 1 1"};
    for (int i = 0; i < 6; ++i) body += sphere(i, texture(colours[i]));
    const Scene s = parse(body);
    ASSERT_EQ(s.spheres.size(), 6u);
    ASSERT_EQ(s.materials.size(), 4u);  // the default and three colours
    EXPECT_EQ(s.spheres[0].material, s.spheres[2].material);
    EXPECT_EQ(s.spheres[0].material, s.spheres[3].material);
    EXPECT_EQ(s.spheres[1].material, s.spheres[4].material);
    EXPECT_NE(s.spheres[0].material, s.spheres[1].material);
    EXPECT_NE(s.spheres[5].material, s.spheres[0].material);
    EXPECT_EQ(s.materials[s.spheres[1].material].diffuse, Vec3(0.0f, 0.0f, 0.65f));
    EXPECT_EQ(s.spheres[5].center, DVec3(5, 0, 0));
}

// A text that begins as a known one but goes on in its last token is read, not matched.
TEST(TachyonInlineTextures, ALongerLastTokenIsReadNotMatched) {
    std::string longer = texture("1 0 0");
    longer.insert(longer.size() - 1, "0");  // TexFunc 00: zero too, two characters
    const std::string more_digits =
        "Texture\n  Ambient 0 Diffuse 0.65 Specular 0 Opacity 1\n"
        "  Phong Plastic 0.5 Phong_size 40 Color 1 0 0.5 TexFunc 0\n";
    const Scene s = parse(sphere(0, texture("1 0 0")) + sphere(1, longer) + sphere(2, more_digits) +
                          sphere(3, texture("1 0 0")));
    ASSERT_EQ(s.spheres.size(), 4u);
    EXPECT_EQ(s.spheres[1].material, s.spheres[0].material);  // the same value
    EXPECT_NE(s.spheres[2].material, s.spheres[0].material);
    EXPECT_EQ(s.materials[s.spheres[2].material].diffuse, Vec3(0.65f, 0.0f, 0.325f));
    EXPECT_EQ(s.spheres[3].material, s.spheres[0].material);
}

// Inside a clip group the same text is another Material: the group's.
TEST(TachyonInlineTextures, AClipGroupMakesItsOwnMaterial) {
    const Scene s =
        parse(sphere(0, texture("1 0 0")) + "START_CLIPGROUP NUMPLANES 1 0 0 1 0\n" +
              sphere(1, texture("1 0 0")) + "END_CLIPGROUP\n" + sphere(2, texture("1 0 0")));
    ASSERT_EQ(s.spheres.size(), 3u);
    EXPECT_NE(s.spheres[1].material, s.spheres[0].material);
    EXPECT_EQ(s.materials[s.spheres[1].material].clip_group, 0u);
    EXPECT_EQ(s.spheres[2].material, s.spheres[0].material);
}

// A clamped value is said once, however often its text comes.
TEST(TachyonInlineTextures, AWarningOnceForAllCopies) {
    std::vector<std::string> warnings;
    const std::string clamped = texture("2000 0 0");
    const Scene s = parse(sphere(0, clamped) + sphere(1, clamped) + sphere(2, clamped), &warnings);
    ASSERT_EQ(s.spheres.size(), 3u);
    EXPECT_EQ(s.spheres[2].material, s.spheres[0].material);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("t.dat:8:"), std::string::npos) << warnings[0];
}

// After copies that were matched, an error still names its own line and column.
TEST(TachyonInlineTextures, AnErrorAfterMatchedCopiesKeepsItsPlace) {
    const std::string bad =
        "Texture\n  Ambient 0 Diffuse 0.65 Specular 0 Opacity 1\n"
        "  Phong Plastic 0.5 Phong_size 40 Color 1 0 x TexFunc 0\n";
    // Each sphere is 3 lines and its texture 3: the fourth sphere's COLOR is on line 26.
    const std::string e = error_of(sphere(0, texture("1 0 0")) + sphere(1, texture("1 0 0")) +
                                   sphere(2, texture("1 0 0")) + sphere(3, bad));
    EXPECT_EQ(e, "t.dat:26:45: expected a number after COLOR, got 'x'");
}

struct TempFile {
    explicit TempFile(const std::string& text)
        : path(
              (fs::temp_directory_path() / ("fastrt_inline_" + std::to_string(::getpid()) + ".dat"))
                  .string()) {
        std::ofstream(path, std::ios::binary) << text;
    }
    ~TempFile() { fs::remove(path); }
    std::string path;
};

// skip_if_next reads the chunks it needs, and leaves the text as it was when it does not match.
TEST(TachyonInlineTextures, SkipIfNextAcrossChunks) {
    const TempFile file("KEY  alpha beta gamma\nKEY  alpha beta gammas\nKEY  alpha");
    tachyon::StreamedText text(file.path, "f: ", 1 << 20, "a Tachyon file", 5);
    TachyonTokenizer tokens(text, file.path);
    EXPECT_EQ(tokens.next().text, "KEY");
    EXPECT_TRUE(tokens.skip_if_next("  alpha beta gamma"));
    EXPECT_EQ(tokens.next().text, "KEY");
    EXPECT_FALSE(tokens.skip_if_next("  alpha beta gamma"));  // "gammas" goes on
    EXPECT_FALSE(tokens.skip_if_next("  alpha beta delta"));
    EXPECT_EQ(tokens.next().text, "alpha");
    EXPECT_EQ(tokens.next().text, "beta");
    EXPECT_EQ(tokens.next().text, "gammas");
    EXPECT_EQ(tokens.next().text, "KEY");
    EXPECT_FALSE(tokens.skip_if_next("  alpha"));  // at the end: read as a token instead
    const TachyonToken last = tokens.next();
    EXPECT_EQ(last.text, "alpha");
    EXPECT_EQ(tokens.where(last.offset), file.path + ":3:6");
    EXPECT_TRUE(tokens.next().end());
}

}  // namespace
}  // namespace fastrt
