#include "common/image/image_io.h"
#include "common/image/image_metrics.h"
#include "temp_folder_test.h"
#include "test_images.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <string>

namespace fastrt {
namespace {

namespace fs = std::filesystem;
using testing::make_pattern;

class ImageIoTest : public testing::TempFolderTest {
  protected:
    ImageIoTest() : TempFolderTest("fastrt_image_io_") {}
};

void expect_starts_with(const std::string& text, const std::string& prefix) {
    EXPECT_EQ(text.substr(0, prefix.size()), prefix) << "message: " << text;
}

TEST(ImageIoSrgb, KnownValues) {
    EXPECT_EQ(to_srgb8(0.5f), 188);
    EXPECT_EQ(to_srgb8(0.0f), 0);
    EXPECT_EQ(to_srgb8(1.0f), 255);
    EXPECT_EQ(to_srgb8(7.0f), 255);
    EXPECT_EQ(to_srgb8(-0.5f), 0);
    EXPECT_EQ(to_srgb8(std::numeric_limits<float>::quiet_NaN()), 0);
    EXPECT_EQ(to_srgb8(std::numeric_limits<float>::infinity()), 0);
    EXPECT_EQ(to_srgb8(-std::numeric_limits<float>::infinity()), 0);
    EXPECT_NEAR(linear_to_srgb(0.5f), 0.735357f, 1e-5f);
    EXPECT_NEAR(srgb_to_linear(0.735357f), 0.5f, 1e-5f);
    EXPECT_FLOAT_EQ(linear_to_srgb(0.001f), 0.01292f);  // linear segment
    EXPECT_FLOAT_EQ(srgb_to_linear(0.01292f), 0.001f);
    EXPECT_EQ(linear_to_srgb(2.0f), 1.0f);
    EXPECT_EQ(linear_to_srgb(-2.0f), 0.0f);
}

TEST(ImageIoSrgb, RoundTripEveryCode) {
    for (int code = 0; code < 256; ++code) {
        EXPECT_EQ(to_srgb8(srgb_to_linear(static_cast<float>(code) / 255.0f)), code);
    }
    for (int i = 0; i <= 1000; ++i) {
        const float v = static_cast<float>(i) / 1000.0f;
        EXPECT_NEAR(srgb_to_linear(linear_to_srgb(v)), v, 1e-5f);
    }
}

TEST_F(ImageIoTest, PngRoundTripWithinOneCode) {
    const int sizes[][2] = {{1, 1}, {1, 9}, {9, 1}, {13, 5}, {64, 32}};
    for (const auto& size : sizes) {
        const Image original = make_pattern(size[0], size[1]);
        const std::string path = file("round_trip.png");
        write_png(original, path);
        const Image back = read_png(path);
        ASSERT_EQ(back.width, size[0]);
        ASSERT_EQ(back.height, size[1]);
        for (int y = 0; y < back.height; ++y) {
            for (int x = 0; x < back.width; ++x) {
                for (int c = 0; c < 3; ++c) {
                    const float want = original.at(x, y)[c];
                    const float got = back.at(x, y)[c];
                    EXPECT_EQ(to_srgb8(got), to_srgb8(want)) << x << "," << y << " c" << c;
                    EXPECT_LE(std::abs(linear_to_srgb(got) - linear_to_srgb(want)),
                              0.5f / 255.0f + 1e-6f);
                }
            }
        }
    }
}

TEST_F(ImageIoTest, DirectEncodingWritesValueTimes255) {
    // Tachyon's convention: the clamped value, not the sRGB curve.
    EXPECT_EQ(to_display8(0.5f, DisplayEncoding::Direct), 128);
    EXPECT_EQ(to_display8(0.5f, DisplayEncoding::Srgb), 188);
    EXPECT_EQ(to_display8(2.0f, DisplayEncoding::Direct), 255);
    EXPECT_EQ(to_display8(-1.0f, DisplayEncoding::Direct), 0);
    EXPECT_EQ(to_display8(std::numeric_limits<float>::quiet_NaN(), DisplayEncoding::Direct), 0);

    Image image(2, 1);
    image.at(0, 0) = Vec3(0.25f, 0.5f, 1.0f);
    image.at(1, 0) = Vec3(0.1f, 0.9f, 0.0f);
    write_png(image, file("direct.png"), DisplayEncoding::Direct);
    // Read as sRGB the codes show what was stored; read as Direct they come back as written.
    const Image codes = read_png(file("direct.png"), DisplayEncoding::Srgb);
    EXPECT_EQ(to_srgb8(codes.at(0, 0).x), 64);
    EXPECT_EQ(to_srgb8(codes.at(0, 0).y), 128);
    const Image back = read_png(file("direct.png"), DisplayEncoding::Direct);
    for (int x = 0; x < 2; ++x) {
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(back.at(x, 0)[c], image.at(x, 0)[c], 0.5f / 255.0f + 1e-6f);
        }
    }
    EXPECT_EQ(compare_display8(back, image, DisplayEncoding::Direct).rmse, 0.0);
}

TEST_F(ImageIoTest, PngWritesNonFiniteAsZero) {
    Image image(3, 1, Vec3(0.5f));
    image.at(0, 0) = Vec3(std::numeric_limits<float>::quiet_NaN(), 0.5f, 0.5f);
    image.at(1, 0) = Vec3(0.5f, std::numeric_limits<float>::infinity(), 0.5f);
    image.at(2, 0) = Vec3(0.5f, 0.5f, -std::numeric_limits<float>::infinity());
    write_png(image, file("nan.png"));
    const Image back = read_png(file("nan.png"));
    EXPECT_EQ(back.at(0, 0).x, 0.0f);
    EXPECT_EQ(back.at(1, 0).y, 0.0f);
    EXPECT_EQ(back.at(2, 0).z, 0.0f);
    EXPECT_EQ(to_srgb8(back.at(0, 0).y), 188);
}

TEST_F(ImageIoTest, ExrRoundTripIsBitExact) {
    const int sizes[][2] = {{1, 1}, {1, 9}, {9, 1}, {17, 11}};
    for (const auto& size : sizes) {
        Image original = make_pattern(size[0], size[1]);
        original.at(0, 0) = Vec3(-3.25f, 1.0e-30f, 1.0e6f);  // negative, denormal-ish, huge
        original.at(size[0] - 1, size[1] - 1) = Vec3(std::nextafter(1.0f, 2.0f), 0.1f, 65504.5f);
        const std::string path = file("round_trip.exr");
        write_exr(original, path);
        const Image back = read_exr(path);
        ASSERT_EQ(back.width, size[0]);
        ASSERT_EQ(back.height, size[1]);
        ASSERT_EQ(back.pixels.size(), original.pixels.size());
        EXPECT_EQ(std::memcmp(back.pixels.data(), original.pixels.data(),
                              original.pixels.size() * sizeof(Vec3)),
                  0);
    }
}

TEST_F(ImageIoTest, DispatchByExtensionIgnoringCase) {
    const Image image = make_pattern(4, 3);
    write_image(image, file("a.PNG"));
    write_image(image, file("b.Exr"));
    EXPECT_EQ(read_image(file("a.PNG")).width, 4);
    const Image exr = read_image(file("b.Exr"));
    EXPECT_EQ(exr.height, 3);
    EXPECT_EQ(exr.at(2, 1), image.at(2, 1));
    EXPECT_TRUE(is_supported_image_path("x/y.Png"));
    EXPECT_TRUE(is_supported_image_path("y.EXR"));
    EXPECT_FALSE(is_supported_image_path("y.jpg"));
    EXPECT_FALSE(is_supported_image_path("png"));

    const std::string jpg = file("c.jpg");
    try {
        write_image(image, jpg);
        FAIL() << "expected ImageIoError";
    } catch (const ImageIoError& e) {
        EXPECT_EQ(std::string(e.what()), jpg + ": unknown image format (expected .png or .exr)");
    }
    EXPECT_THROW(read_image(file("noext")), ImageIoError);
    EXPECT_EQ(listing(), (std::set<std::string>{"a.PNG", "b.Exr"}));
}

TEST_F(ImageIoTest, WriteIntoMissingFolderNamesThePath) {
    const Image image(2, 2, Vec3(0.25f));
    for (const char* name : {"x.png", "x.exr"}) {
        const std::string path = file(std::string("missing/") + name);
        try {
            write_image(image, path);
            FAIL() << "expected ImageIoError for " << path;
        } catch (const ImageIoError& e) {
            const std::string message = e.what();
            EXPECT_EQ(message, path + ": cannot write (No such file or directory)");
            EXPECT_EQ(message.find('\n'), std::string::npos);
        }
    }
    EXPECT_TRUE(listing().empty());
}

TEST_F(ImageIoTest, NoTempFileLeftAfterSuccessOrFailure) {
    const Image image = make_pattern(5, 4);
    write_png(image, file("ok.png"));
    write_exr(image, file("ok.exr"));
    write_png(image, file("ok.png"));  // replacing an existing file
    EXPECT_EQ(listing(), (std::set<std::string>{"ok.png", "ok.exr"}));

    // The temporary file is written, then the rename onto a folder fails.
    fs::create_directory(dir_ / "taken.png");
    fs::create_directory(dir_ / "taken.exr");
    EXPECT_THROW(write_png(image, file("taken.png")), ImageIoError);
    EXPECT_THROW(write_exr(image, file("taken.exr")), ImageIoError);
    EXPECT_EQ(listing(), (std::set<std::string>{"ok.png", "ok.exr", "taken.png", "taken.exr"}));

    // An empty image is refused before anything touches the disk.
    EXPECT_THROW(write_png(Image(), file("empty.png")), ImageIoError);
    EXPECT_THROW(write_exr(Image(0, 3), file("empty.exr")), ImageIoError);
    EXPECT_EQ(listing().size(), 4u);
}

TEST_F(ImageIoTest, CheckOutputWritable) {
    // A fine path: no throw, and neither the file nor a probe is left behind.
    EXPECT_NO_THROW(check_output_writable(file("render.png")));
    EXPECT_TRUE(listing().empty());

    // An existing file is neither truncated nor removed.
    { std::ofstream(file("keep.png")) << "old contents"; }
    EXPECT_NO_THROW(check_output_writable(file("keep.png")));
    EXPECT_EQ(fs::file_size(dir_ / "keep.png"), 12u);
    EXPECT_EQ(listing(), (std::set<std::string>{"keep.png"}));

    // A directory, a trailing slash, a missing folder, a file used as a folder, an empty path.
    fs::create_directory(dir_ / "sub");
    const std::string bad[] = {file("sub"), file("sub") + "/", file("missing/render.png"),
                               file("keep.png") + "/render.png", ""};
    for (const std::string& path : bad) {
        try {
            check_output_writable(path);
            ADD_FAILURE() << "expected ImageIoError for '" << path << "'";
        } catch (const ImageIoError& e) {
            if (!path.empty()) expect_starts_with(e.what(), path + ": ");
        }
    }
    EXPECT_EQ(listing(), (std::set<std::string>{"keep.png", "sub"}));
    EXPECT_TRUE(fs::is_empty(dir_ / "sub"));
}

TEST_F(ImageIoTest, RefusesToReplaceSpecialFiles) {
    // The rename would otherwise replace the FIFO (or /dev/null) by a regular file.
    const std::string fifo = file("pipe.png");
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    EXPECT_THROW(check_output_writable(fifo), ImageIoError);
    try {
        write_png(Image(1, 1), fifo);
        ADD_FAILURE() << "expected ImageIoError";
    } catch (const ImageIoError& e) {
        EXPECT_EQ(std::string(e.what()),
                  fifo + ": cannot write (exists and is not a regular file)");
    }
    EXPECT_THROW(write_exr(Image(1, 1), fifo), ImageIoError);
    EXPECT_TRUE(fs::is_fifo(fifo));
    EXPECT_EQ(listing(), (std::set<std::string>{"pipe.png"}));
}

TEST_F(ImageIoTest, CheckOutputWritableInReadOnlyFolder) {
    if (::geteuid() == 0) GTEST_SKIP() << "root can write into read-only folders";
    fs::create_directory(dir_ / "ro");
    fs::permissions(dir_ / "ro", fs::perms::owner_read | fs::perms::owner_exec);
    const std::string path = file("ro/render.png");
    try {
        check_output_writable(path);
        ADD_FAILURE() << "expected ImageIoError";
    } catch (const ImageIoError& e) {
        expect_starts_with(e.what(), path + ": ");
        EXPECT_NE(std::string(e.what()).find("Permission denied"), std::string::npos);
    }
    try {
        write_png(Image(1, 1), path);
        ADD_FAILURE() << "expected ImageIoError";
    } catch (const ImageIoError& e) {
        EXPECT_EQ(std::string(e.what()), path + ": cannot write (Permission denied)");
    }
    fs::permissions(dir_ / "ro", fs::perms::owner_all);
}

TEST_F(ImageIoTest, ReadErrorsNameTheFile) {
    const std::string missing = file("missing.png");
    try {
        read_png(missing);
        FAIL() << "expected ImageIoError";
    } catch (const ImageIoError& e) {
        EXPECT_EQ(std::string(e.what()), missing + ": cannot read (No such file or directory)");
    }
    {
        std::ofstream(file("junk.png")) << "this is not a PNG";
        std::ofstream(file("junk.exr")) << "this is not an EXR either";
    }
    for (const char* name : {"junk.png", "junk.exr", "missing.exr"}) {
        const std::string path = file(name);
        try {
            read_image(path);
            ADD_FAILURE() << "expected ImageIoError for " << path;
        } catch (const ImageIoError& e) {
            const std::string message = e.what();
            expect_starts_with(message, path + ": ");
            EXPECT_EQ(message.find('\n'), std::string::npos) << message;
        }
    }
    // Truncated files.
    const Image image = make_pattern(32, 32);
    write_png(image, file("cut.png"));
    write_exr(image, file("cut.exr"));
    fs::resize_file(dir_ / "cut.png", fs::file_size(dir_ / "cut.png") / 2);
    fs::resize_file(dir_ / "cut.exr", fs::file_size(dir_ / "cut.exr") / 2);
    EXPECT_THROW(read_png(file("cut.png")), ImageIoError);
    EXPECT_THROW(read_exr(file("cut.exr")), ImageIoError);
}

}  // namespace
}  // namespace fastrt
