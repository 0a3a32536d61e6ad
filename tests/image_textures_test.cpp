// Tachyon's image-map textures (TEXFUNC 7, 8, 9 and a 2-D TEXFUNC 10): the PPM and TGA
// readers, what the loaders make of the image names (files read once, stand-ins for what
// cannot be read), the JSON keys, the mappings and the MIP levels.
#include <cmath>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/base/input_limits.h"
#include "common/codec/scene_codec.h"
#include "common/image/ppm_tga_read.h"
#include "common/render/image_textures.h"
#include "common/render/scene_plan.h"
#include "common/render/texture_lookup.h"
#include "common/scene/image_files.h"
#include "common/scene/scene_loader.h"
#include "common/scene/tachyon/tachyon_loader.h"
#include "temp_folder_test.h"
#include "wire_fields_compare.h"

namespace fastrt {
namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes bytes_of(const std::string& header, const Bytes& pixels) {
    Bytes b(header.begin(), header.end());
    b.insert(b.end(), pixels.begin(), pixels.end());
    return b;
}

// A TGA of 2 x 2 pixels, rows as stored in the file, with the given descriptor byte.
Bytes tga(std::uint8_t descriptor, const Bytes& bgr_rows, std::uint8_t type = 2,
          std::uint8_t bits = 24, std::uint8_t id_length = 0) {
    Bytes b{id_length, 0, type, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 0, 2, 0, bits, descriptor};
    for (int i = 0; i < id_length; ++i) b.push_back('x');
    for (const std::uint8_t byte : bgr_rows) b.push_back(byte);
    return b;
}

constexpr std::uint64_t kFill = kMaxImageFillBytes;

TEST(PpmRead, HeaderWithCommentsAndPixelsInFileOrder) {
    const RasterRead r =
        decode_ppm(bytes_of("P6\n# a comment\n2 # another\n1\n255\n", {1, 2, 3, 4, 5, 6}),
                   kMaxTextureTexels, kFill);
    ASSERT_EQ(r.status, RasterStatus::Ok) << r.problem;
    EXPECT_EQ(r.raster.width, 2);
    EXPECT_EQ(r.raster.height, 1);
    EXPECT_EQ(r.raster.rgb, (Bytes{1, 2, 3, 4, 5, 6}));
}

TEST(PpmRead, TruncatedPixelDataIsZeroFilled) {
    const RasterRead r =
        decode_ppm(bytes_of("P6 2 1 255\n", {9, 9, 9, 9}), kMaxTextureTexels, kFill);
    EXPECT_EQ(r.status, RasterStatus::Truncated);
    EXPECT_EQ(r.raster.rgb, (Bytes{9, 9, 9, 9, 0, 0}));
    EXPECT_NE(r.problem.find("ends after 4 of its 6 bytes"), std::string::npos) << r.problem;
}

// Sizes past the limits are refused from the header alone, before anything is allocated.
TEST(PpmRead, HugeDeclaredSizesAreRefusedBeforeAllocating) {
    const RasterRead huge =
        decode_ppm(bytes_of("P6 65536 65536 255\n", {}), kMaxTextureTexels, kFill);
    EXPECT_EQ(huge.status, RasterStatus::Unreadable);
    EXPECT_NE(huge.problem.find("more than the limit"), std::string::npos) << huge.problem;
    // Within the texel limit, but the file lacks far more than may be zero-filled.
    const RasterRead short_file =
        decode_ppm(bytes_of("P6 8000 8000 255\n", {1, 2, 3}), kMaxTextureTexels, kFill);
    EXPECT_EQ(short_file.status, RasterStatus::Unreadable);
    EXPECT_TRUE(short_file.raster.rgb.empty());
}

TEST(PpmRead, WhatTachyonDoesNotReadIsUnreadable) {
    const std::vector<Bytes> cases = {
        bytes_of("P3 1 1 255\n1 2 3\n", {}),  // ASCII PPM: Tachyon reads P6 only
        bytes_of("P6 1 1", {}),               // header cut short
        bytes_of("P6 0 4 255\n", {}),         // no pixels
        bytes_of("", {}),
    };
    for (const Bytes& b : cases) {
        EXPECT_EQ(decode_ppm(b, kMaxTextureTexels, kFill).status, RasterStatus::Unreadable);
    }
}

// Tachyon keeps a TGA's rows bottom first: a bottom-origin file as stored, a top-origin one
// (descriptor 0x20) flipped; both swap BGR to RGB.
TEST(TgaRead, BothOriginsGiveBottomRowFirst) {
    const Bytes rows{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
    const RasterRead bottom = decode_tga(tga(0x00, rows), kMaxTextureTexels, kFill);
    ASSERT_EQ(bottom.status, RasterStatus::Ok) << bottom.problem;
    EXPECT_EQ(bottom.raster.rgb, (Bytes{3, 2, 1, 6, 5, 4, 9, 8, 7, 12, 11, 10}));
    const RasterRead top = decode_tga(tga(0x20, rows), kMaxTextureTexels, kFill);
    ASSERT_EQ(top.status, RasterStatus::Ok) << top.problem;
    EXPECT_EQ(top.raster.rgb, (Bytes{9, 8, 7, 12, 11, 10, 3, 2, 1, 6, 5, 4}));
    // An image ID field is skipped.
    EXPECT_EQ(decode_tga(tga(0x00, rows, 2, 24, 3), kMaxTextureTexels, kFill).raster.rgb,
              bottom.raster.rgb);
}

TEST(TgaRead, CompressedPalettedShortAndHugeFiles) {
    const Bytes rows(12, 7);
    EXPECT_EQ(decode_tga(tga(0, rows, 10), kMaxTextureTexels, kFill).status,
              RasterStatus::Unreadable);  // run-length encoded
    EXPECT_EQ(decode_tga(tga(0, rows, 2, 32), kMaxTextureTexels, kFill).status,
              RasterStatus::Unreadable);  // 32 bits a pixel
    EXPECT_EQ(decode_tga(Bytes{0, 0, 2}, kMaxTextureTexels, kFill).status,
              RasterStatus::Unreadable);  // header cut short
    const RasterRead cut = decode_tga(tga(0, Bytes{1, 2, 3}), kMaxTextureTexels, kFill);
    EXPECT_EQ(cut.status, RasterStatus::Truncated);
    EXPECT_EQ(cut.raster.rgb.size(), 12u);
    Bytes huge = tga(0, {});
    huge[12] = huge[13] = huge[14] = huge[15] = 0xff;  // 65535 x 65535
    EXPECT_EQ(decode_tga(huge, kMaxTextureTexels, kFill).status, RasterStatus::Unreadable);
}

TEST(ImageFileKind, ChosenByTheFirstKnownExtensionAnywhereInTheName) {
    EXPECT_EQ(image_file_kind("imaps/a.ppm"), ImageFileKind::Ppm);
    EXPECT_EQ(image_file_kind("a.tga"), ImageFileKind::Tga);
    EXPECT_EQ(image_file_kind("a.ppm.tga"), ImageFileKind::Ppm);
    EXPECT_EQ(image_file_kind("picture"), ImageFileKind::Ppm);
    EXPECT_EQ(image_file_kind("a.png"), ImageFileKind::Other);
}

TEST(ImagePyramid, HalvesWithTachyonsRoundingDown) {
    TextureImage image;
    image.width = 4;
    image.height = 2;
    image.rgb = {0, 0, 0, 255, 0, 0, 10, 0, 0, 11, 0, 0,  // row 0
                 1, 0, 0, 255, 0, 0, 10, 0, 0, 12, 0, 0};
    const ImagePyramid p = ImagePyramid::build(image);
    ASSERT_EQ(p.levels(), 3);  // 4 -> 2 -> 1
    EXPECT_EQ(p.level(1).width, 2);
    EXPECT_EQ(p.level(1).height, 1);
    EXPECT_EQ(p.level(1).rgb[0], (0 + 255 + 1 + 255) / 4);
    EXPECT_EQ(p.level(1).rgb[3], (10 + 11 + 10 + 12) / 4);
    EXPECT_EQ(p.level(2).rgb[0], (127 + 10) / 2);
    TextureImage volume = image;
    volume.depth = 2;
    volume.rgb.resize(48, 0);
    EXPECT_EQ(ImagePyramid::build(volume).levels(), 1);
}

TextureImage two_by_two() {
    TextureImage image;
    image.width = 2;
    image.height = 2;
    image.rgb = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255};
    return image;
}

// Tachyon's MIPMap: the level from d * (levels - 0.9999), blended with the next below the
// second-coarsest; black outside [0, 1].
TEST(ImagePyramid, LookupPicksLevelsByDistanceAndIsBlackOutside) {
    const TextureImage image = two_by_two();
    const ImagePyramid p = ImagePyramid::build(image);
    ASSERT_EQ(p.levels(), 2);
    // Two levels: Tachyon shows the 1 x 1 level at every distance.
    const Vec3 mean = Vec3(127, 127, 127) / 255.0f;
    EXPECT_LT(glm::length(mip_lookup(p, 0.0, 0.0, 0.0) - mean), 1e-6f);
    EXPECT_EQ(mip_lookup(p, 1.5, 0.5, 0.0), Vec3(0.0f));
    EXPECT_EQ(mip_lookup(p, std::nan(""), 0.5, 0.0), Vec3(0.0f));
    EXPECT_EQ(mip_lookup(ImagePyramid::base_only(image), 0.0, 0.0, 0.0), Vec3(1, 0, 0));
    EXPECT_EQ(mip_lookup(ImagePyramid::base_only(image), 1.0, 1.0, 1.0), Vec3(1, 1, 1));
}

TEST(ImageMapColour, PlanarCylindricalAndSphericalCoordinates) {
    const TextureImage image = two_by_two();
    const ImagePyramid base = ImagePyramid::base_only(image);
    TextureMap planar;
    planar.kind = TextureKind::PlanarImage;
    planar.center = Vec3(10, 0, 0);
    planar.u_axis = Vec3(1, 0, 0);
    planar.v_axis = Vec3(0, 0, 1);
    planar.scale = Vec3(0.5f, 0.5f, 1);
    // u = 0.5 * 1.999 wraps to just below 1: texel (1, 0), green; v = 0.5 * 2.999 -> row 1.
    EXPECT_NEAR(image_map_colour(planar, base, Vec3(11.999f, 5, 0), 0).y, 1.0f, 1e-3f);
    EXPECT_NEAR(image_map_colour(planar, base, Vec3(11.999f, 0, 1.999f), 0).x, 1.0f, 1e-3f);
    TextureMap cylinder;
    cylinder.kind = TextureKind::CylindricalImage;
    // Along +x: u = 0; at height 0: v = 0, red. Along -x: u = 0.5, the blend of red and green.
    EXPECT_EQ(image_map_colour(cylinder, base, Vec3(2, 0, 0), 0), Vec3(1, 0, 0));
    const Vec3 half = image_map_colour(cylinder, base, Vec3(-2, 0, 0), 0);
    EXPECT_NEAR(half.x, 0.5f, 1e-6f);
    EXPECT_NEAR(half.y, 0.5f, 1e-6f);
    // On the axis the angle is undefined: black, as in Tachyon.
    EXPECT_EQ(image_map_colour(cylinder, base, Vec3(0, 0.5f, 0), 0), Vec3(0.0f));
    TextureMap sphere;
    sphere.kind = TextureKind::SphericalImage;
    // The south pole (-y) is v = 0, the north pole v = 1 (just past it, wrapped to ~0).
    const Vec3 south = image_map_colour(sphere, base, Vec3(0.001f, -1, 0.001f), 0);
    EXPECT_GT(south.x + south.y, 0.9f);
    EXPECT_LT(south.z, 0.1f);
}

class ImageTextureFiles : public testing::TempFolderTest {
  protected:
    ImageTextureFiles() : TempFolderTest("fastrt_imagetex_") {}

    void write(const std::string& name, const Bytes& bytes) {
        std::ofstream out(file(name), std::ios::binary);
        out.write(reinterpret_cast<const char*>(bytes.data()),
                  static_cast<std::streamsize>(bytes.size()));
    }

    Scene parse(const std::string& body, std::vector<std::string>* warnings = nullptr,
                std::vector<std::string>* files = nullptr) {
        SceneLoadOptions options;
        if (warnings) options.warn = [warnings](const std::string& w) { warnings->push_back(w); };
        options.files_read = files;
        return parse_scene_tachyon("BEGIN_SCENE\nRESOLUTION 40 30\n" + body + "END_SCENE\n",
                                   "s.dat", dir_.string(), options);
    }
};

std::string textured_sphere(const std::string& texfunc, const std::string& color = "1 0 0") {
    return "SPHERE CENTER 0 0 5 RAD 1 TEXTURE AMBIENT 0.2 DIFFUSE 0.8 SPECULAR 0 OPACITY 1 "
           "COLOR " +
           color + " TEXFUNC " + texfunc + "\n";
}

TEST_F(ImageTextureFiles, Texfunc7To9ReadEachFileOnceRelativeToTheScene) {
    write("a.ppm", bytes_of("P6 2 1 255\n", {1, 2, 3, 4, 5, 6}));
    std::vector<std::string> warnings;
    std::vector<std::string> files;
    const Scene s = parse(textured_sphere("7 a.ppm CENTER 0 0 5 ROTATE 0.5 0 0 SCALE 2 1 1") +
                              textured_sphere("8 a.ppm CENTER 0 0 5 ROTATE 0 0 0 SCALE 1 1 1") +
                              textured_sphere("9 a.ppm CENTER 1 2 3 ROTATE 0 0 0 SCALE 1 1 1 "
                                              "UAXIS 0 0 1 VAXIS 0 1 0"),
                          &warnings, &files);
    EXPECT_TRUE(warnings.empty()) << warnings[0];
    ASSERT_EQ(s.images.size(), 1u);
    EXPECT_EQ(s.images[0].rgb, (Bytes{1, 2, 3, 4, 5, 6}));
    ASSERT_EQ(s.textures.size(), 3u);
    EXPECT_EQ(s.textures[0].kind, TextureKind::CylindricalImage);
    EXPECT_EQ(s.textures[0].offset, Vec3(0.5f, 0, 0));
    EXPECT_EQ(s.textures[0].scale, Vec3(2, 1, 1));
    EXPECT_EQ(s.textures[1].kind, TextureKind::SphericalImage);
    EXPECT_EQ(s.textures[2].kind, TextureKind::PlanarImage);
    EXPECT_EQ(s.textures[2].u_axis, Vec3(0, 0, 1));
    EXPECT_EQ(s.textures[2].center, DVec3(1, 2, 3));
    // The texture replaces COLOR: the material keeps only its coefficients.
    const Material& m = s.materials[s.spheres[0].material];
    EXPECT_EQ(m.diffuse, Vec3(0.8f));
    EXPECT_EQ(files, (std::vector<std::string>{file("a.ppm")}));
    const ScenePlan plan = make_scene_plan(s, s.settings);
    EXPECT_EQ(plan.image_maps, 3);
    const std::vector<std::uint8_t> wire = encode_scene(s);
    wire::expect_same_fields(decode_scene(wire), s);
}

// tachyon-nox: "Error loading image X. Faking it using solid gray." and a 4 x 4 image of code
// 255: the texture colour is 1 (COLOR is not used), and each image warns once.
TEST_F(ImageTextureFiles, MissingAndUnreadableImagesRenderWhiteWithOneWarningEach) {
    write("p3.ppm", bytes_of("P3 1 1 255\n1 2 3\n", {}));
    std::vector<std::string> warnings;
    const Scene s =
        parse(textured_sphere(
                  "9 gone.ppm CENTER 0 0 0 ROTATE 0 0 0 SCALE 1 1 1 UAXIS 1 0 0 VAXIS 0 1 0") +
                  textured_sphere("7 gone.ppm CENTER 0 0 0 ROTATE 0 0 0 SCALE 1 1 1") +
                  textured_sphere("8 p3.ppm CENTER 0 0 0 ROTATE 0 0 0 SCALE 1 1 1") +
                  textured_sphere("10 ::nosuchpicture CENTER 0 0 0 ROTATE 0 0 0 SCALE 1 1 1 "
                                  "UAXIS 1 0 0 VAXIS 0 1 0 WAXIS 0 0 1"),
              &warnings);
    ASSERT_EQ(warnings.size(), 3u);
    EXPECT_EQ(warnings[0].rfind("s.dat:3:102: warning: image \"gone.ppm\" is neither an IMAGEDEF "
                                "name nor a file that exists; it is rendered plain white",
                                0),
              0u)
        << warnings[0];
    EXPECT_NE(warnings[1].find("\"p3.ppm\" is not a binary PPM (P6)"), std::string::npos)
        << warnings[1];
    EXPECT_NE(warnings[2].find("\"::nosuchpicture\" is neither"), std::string::npos) << warnings[2];
    ASSERT_EQ(s.images.size(), 3u);
    for (const TextureImage& image : s.images) {
        EXPECT_EQ(image.width, 4);
        EXPECT_EQ(image.rgb, Bytes(48, 255));
    }
    const ImagePyramids pyramids(s);
    for (const TextureMap& t : s.textures) {
        EXPECT_EQ(texture_colour(t, s.images, Vec3(0.3f, 0.2f, 0.1f), 5.0f, &pyramids), Vec3(1.0f));
    }
}

TEST_F(ImageTextureFiles, AnImagedefNameIsUsedBeforeAFile) {
    write("i", bytes_of("P6 1 1 255\n", {9, 9, 9}));
    const Scene s = parse("IMAGEDEF i FORMAT RGB24 RESOLUTION 2 1 1 ENCODING HEX f00 0f0\n" +
                          textured_sphere("9 i CENTER 0 0 0 ROTATE 0 0 0 SCALE 1 1 1 "
                                          "UAXIS 1 0 0 VAXIS 0 1 0"));
    ASSERT_EQ(s.images.size(), 1u);
    EXPECT_EQ(s.images[0].width, 2);
}

TEST_F(ImageTextureFiles, JsonImageFilesAndImageTextureTypes) {
    write("q.tga", tga(0x20, {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}));
    const std::string text = R"({"images": {"q": {"file": "q.tga"}},
        "textures": {"c": {"type": "cylindrical_image", "image": "q", "offset": [0.5, 0, 0]},
                     "s": {"type": "spherical_image", "image": "q", "scale": [2, 2, 1]},
                     "p": {"type": "planar_image", "image": "q", "u_axis": [0, 0, 1]}},
        "materials": {"m": {"texture": "p"}}})";
    const Scene s = parse_scene_json(text, "s.json", dir_.string(), nullptr);
    ASSERT_EQ(s.images.size(), 1u);
    EXPECT_EQ(s.images[0].width, 2);
    EXPECT_EQ(s.images[0].rgb[0], 9);  // top-origin TGA: its last row first, BGR swapped
    ASSERT_EQ(s.textures.size(), 3u);
    EXPECT_EQ(s.textures[0].kind, TextureKind::CylindricalImage);
    EXPECT_EQ(s.textures[1].kind, TextureKind::SphericalImage);
    EXPECT_EQ(s.textures[2].kind, TextureKind::PlanarImage);
    EXPECT_EQ(s.textures[2].u_axis, Vec3(0, 0, 1));
}

TEST_F(ImageTextureFiles, JsonRefusesUnreadableImagesAndAxesAKindDoesNotUse) {
    write("p3.ppm", bytes_of("P3 1 1 255\n1 2 3\n", {}));
    write("a.ppm", bytes_of("P6 2 1 255\n", {1, 2, 3, 4, 5, 6}));
    struct Case {
        std::string json;
        std::string error;
    };
    const std::vector<Case> cases = {
        {R"({"images": {"q": {"file": "gone.ppm"}}})",
         "s.json: images.q.file: cannot open \"gone.ppm\""},
        {R"({"images": {"q": {"file": "p3.ppm"}}})",
         "s.json: images.q.file: \"p3.ppm\" is not a binary PPM (P6), the only PPM Tachyon reads"},
        {R"({"images": {"q": {"file": "a.ppm", "size": [2, 2, 1]}}})",
         "s.json: images.q.size: is [2, 2, 1], but \"a.ppm\" is [2, 1, 1]"},
        {R"({"images": {"q": {"file": "a.ppm"}},
             "textures": {"t": {"type": "cylindrical_image", "image": "q", "u_axis": [1, 0, 0]}}})",
         "s.json: textures.t.u_axis: unknown key (expected one of: type, image, center, offset, "
         "scale)"},
        {R"({"images": {"q": {"file": "a.ppm"}},
             "textures": {"t": {"type": "planar_image", "image": "q", "w_axis": [1, 0, 0]}}})",
         "s.json: textures.t.w_axis: unknown key; did you mean \"u_axis\"?"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.json);
        std::string error = "(no error)";
        try {
            parse_scene_json(c.json, "s.json", dir_.string(), nullptr);
        } catch (const SceneError& e) {
            error = e.what();
        }
        EXPECT_EQ(error.rfind(c.error, 0), 0u) << error;
    }
}

TEST(ImageTextureTachyon, BadInputIsOneLineAtItsPlace) {
    struct Case {
        std::string texfunc;
        std::string error;
    };
    const std::string head = "BEGIN_SCENE\nRESOLUTION 40 30\n";
    const std::vector<Case> cases = {
        {"9 a.ppm CENTER 0 0 0 ROTATE 0 0 0 SCALE 1 1 1 UAXIS 1 0 0\nEND_SCENE\n",
         "s.dat:4:1: expected VAXIS in TEXTURE, got 'END_SCENE'"},
        {"7 a.ppm CENTER 0 0 0 ROTATE 0 0 0 SCALE 1 x 1\n",
         "s.dat:3:142: expected a number after SCALE, got 'x'"},
        {"8 a.ppm CENTER 0 0 0 ROTATE 0 0\n",
         "s.dat:5:1: unexpected end of file, expected a number after ROTATE"},
        {"8", "s.dat:4:1: unexpected end of file, expected an image name after TEXFUNC 8"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.texfunc);
        std::string error = "(no error)";
        try {
            parse_scene_tachyon(head + textured_sphere(c.texfunc), "s.dat", "", SceneLoadOptions{});
        } catch (const SceneError& e) {
            error = e.what();
        }
        EXPECT_EQ(error.rfind(c.error, 0), 0u) << error;
    }
}

// The feature scene's JSON sibling states the same image, texture and coefficients.
TEST(ImageTextureJson, PlanarFeatureSceneSiblingMatchesTheTachyonFile) {
    const std::string dir = std::string(FASTRT_SOURCE_DIR) + "/tests/scenes/tachyon_features/";
    const Scene dat = load_scene_file(dir + "texfunc_planar.dat");
    const Scene json = load_scene_file(dir + "texfunc_planar.json");
    ASSERT_EQ(json.images.size(), 1u);
    ASSERT_EQ(dat.images.size(), 1u);
    EXPECT_EQ(json.images[0].rgb, dat.images[0].rgb);
    ASSERT_EQ(json.textures.size(), 1u);
    ASSERT_EQ(dat.textures.size(), 1u);
    wire::expect_same_fields(json.textures[0], dat.textures[0]);
}

}  // namespace
}  // namespace fastrt
