// Volume textures (Tachyon's IMAGEDEF and TEXFUNC 10, and the JSON "images"/"textures"): what
// the readers make of them, what they refuse, how the codec carries them, and how they shade.
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/codec/scene_codec.h"
#include "common/render/scene_plan.h"
#include "common/render/texture_lookup.h"
#include "common/scene/scene_loader.h"
#include "common/scene/tachyon/tachyon_loader.h"
#include "temp_folder_test.h"
#include "test_render.h"
#include "wire_fields_compare.h"

namespace fastrt {
namespace {

const std::string kHead = "BEGIN_SCENE\nRESOLUTION 40 30\n";

Scene parse(const std::string& body, bool lenient = false,
            std::vector<std::string>* warnings = nullptr) {
    SceneLoadOptions options;
    options.lenient = lenient;
    if (warnings) options.warn = [warnings](const std::string& w) { warnings->push_back(w); };
    return parse_scene_tachyon(kHead + body + "END_SCENE\n", "v.dat", "", options);
}

std::string error_of(const std::string& body) {
    try {
        parse_scene_tachyon(kHead + body, "v.dat", "", SceneLoadOptions{});
    } catch (const SceneError& e) {
        return e.what();
    }
    return "(no error)";
}

// IMAGEDEF of a 2x1x1 volume, then a texture using it with the given axes.
std::string imagedef(const std::string& name, const std::string& texels,
                     const char* res = "2 1 1") {
    return "IMAGEDEF " + name + " FORMAT RGB24 RESOLUTION " + res + " ENCODING HEX " + texels +
           "\n";
}
std::string volume_texture(const std::string& name, const char* color = "1 1 1",
                           const char* uaxis = "1 0 0") {
    return std::string("TEXTURE AMBIENT 0.25 DIFFUSE 0.5 SPECULAR 0 OPACITY 1 COLOR ") + color +
           " TEXFUNC 10 " + name + " CENTER 1 2 3 ROTATE 0.5 0 0 SCALE 2 1 1 UAXIS " + uaxis +
           " VAXIS 0 1 0 WAXIS 0 0 1\n";
}

TEST(VolumeTextureTachyon, ImagedefAndTexfunc10BecomeImageTextureAndMaterial) {
    const Scene s = parse(imagedef("::V", "f00 00ff00") + "SPHERE CENTER 0 0 5 RAD 1 " +
                          volume_texture("::V", "0.5 0.5 0.5"));
    ASSERT_EQ(s.images.size(), 1u);
    EXPECT_EQ(s.images[0].name, "::V");
    EXPECT_EQ(s.images[0].width, 2);
    EXPECT_EQ(s.images[0].depth, 1);
    EXPECT_EQ(s.images[0].rgb, (std::vector<std::uint8_t>{0xff, 0, 0, 0, 0xff, 0}));
    ASSERT_EQ(s.textures.size(), 1u);
    const TextureMap& t = s.textures[0];
    EXPECT_EQ(t.image, 0u);
    EXPECT_EQ(t.center, DVec3(1, 2, 3));
    EXPECT_EQ(t.offset, Vec3(0.5f, 0, 0));  // Tachyon's ROTATE
    EXPECT_EQ(t.scale, Vec3(2, 1, 1));
    EXPECT_EQ(t.w_axis, Vec3(0, 0, 1));
    const Material& m = s.materials[s.spheres[0].material];
    EXPECT_EQ(m.texture, 0u);
    // The texture replaces COLOR: the material keeps the coefficients alone.
    EXPECT_EQ(m.diffuse, Vec3(0.5f));
    EXPECT_EQ(m.ambient, Vec3(0.25f));
}

TEST(VolumeTextureTachyon, HexColoursOfOneToFourDigitsAChannel) {
    const Scene s = parse(imagedef("i", "f8c 12aBcD 123456789 ffff0000abcd", "4 1 1"));
    EXPECT_EQ(s.images[0].rgb, (std::vector<std::uint8_t>{0xff, 0x88, 0xcc, 0x12, 0xab, 0xcd, 0x12,
                                                          0x45, 0x78, 0xff, 0x00, 0xab}));
}

TEST(VolumeTextureTachyon, IdenticalBlocksShareOneTextureAndMaterial) {
    const Scene s = parse(imagedef("i", "000 fff") + "SPHERE CENTER 0 0 5 RAD 1 " +
                          volume_texture("i") + "SPHERE CENTER 2 0 5 RAD 1 " + volume_texture("i") +
                          "SPHERE CENTER 4 0 5 RAD 1 " + volume_texture("i", "1 1 1", "0 1 0"));
    EXPECT_EQ(s.textures.size(), 2u);
    EXPECT_EQ(s.spheres[0].material, s.spheres[1].material);
    EXPECT_NE(s.spheres[0].material, s.spheres[2].material);
}

TEST(VolumeTextureTachyon, RedefinedImageKeepsTheFirstAsTachyonDoes) {
    std::vector<std::string> warnings;
    const Scene s = parse(imagedef("i", "000 fff") + imagedef("i", "fff fff"), false, &warnings);
    ASSERT_EQ(s.images.size(), 1u);
    EXPECT_EQ(s.images[0].rgb[0], 0);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0].rfind("v.dat:4:10: warning: image 'i' is defined again", 0), 0u)
        << warnings[0];
}

// A name no IMAGEDEF defines is an image file to Tachyon; one that cannot be read is faked as
// white (tachyon-nox: "Faking it using solid gray"), lenient or not, with a warning.
TEST(VolumeTextureTachyon, UnknownImageIsTachyonsWhiteStandIn) {
    for (const bool lenient : {false, true}) {
        std::vector<std::string> warnings;
        const Scene s = parse("SPHERE CENTER 0 0 5 RAD 1 " + volume_texture("nosuch", "1 0 0"),
                              lenient, &warnings);
        ASSERT_EQ(warnings.size(), 1u);
        EXPECT_NE(warnings[0].find("it is rendered plain white"), std::string::npos) << warnings[0];
        ASSERT_EQ(s.images.size(), 1u);
        EXPECT_EQ(s.images[0].rgb, std::vector<std::uint8_t>(48, 255));
        const Material& m = s.materials[s.spheres[0].material];
        EXPECT_EQ(m.texture, 0u);
        EXPECT_EQ(m.diffuse, Vec3(0.5f));
    }
}

struct BadVolume {
    std::string body;
    const char* error;
};

TEST(VolumeTextureTachyon, BadInputIsOneLineAtItsPlace) {
    const std::string head = "IMAGEDEF i FORMAT RGB24 RESOLUTION ";
    const BadVolume cases[] = {
        {"IMAGEDEF i FORMAT RGB96F RESOLUTION 1 1 1 ENCODING HEX fff\n",
         "v.dat:3:19: IMAGEDEF FORMAT must be RGB24 (the only format of Tachyon's scene files), "
         "got 'RGB96F'"},
        {head + "1 1 1 ENCODING BASE64 fff\n",
         "v.dat:3:51: IMAGEDEF ENCODING must be HEX (the only encoding of Tachyon's scene files), "
         "got 'BASE64'"},
        {head + "0 1 1 ENCODING HEX\n", "v.dat:3:36: RESOLUTION must be in [1, 65536], got 0"},
        {head + "65536 65536 1 ENCODING HEX\n",
         "v.dat:3:48: IMAGEDEF RESOLUTION gives 4294967296 texels, more than the limit of "
         "268435456"},
        {head + "1000 1000 100 ENCODING HEX fff\n",
         "v.dat:3:46: IMAGEDEF RESOLUTION gives 100000000 texels, but only 5 bytes of the file "
         "follow (at least 4 a texel)"},
        {head + "2 1 1 ENCODING HEX fff ggg\n",
         "v.dat:3:59: expected a colour of 3, 6, 9 or 12 hexadecimal digits in IMAGEDEF, got "
         "'ggg'"},
        {head + "2 1 1 ENCODING HEX fff 1234\n",
         "v.dat:3:59: expected a colour of 3, 6, 9 or 12 hexadecimal digits in IMAGEDEF, got "
         "'1234'"},
        {head + "2 1 1 ENCODING HEX fff\n# enough bytes for two texels\n",
         "v.dat:5:1: unexpected end of file, expected a hexadecimal colour in IMAGEDEF"},
        {imagedef("i", "fff fff") + "SPHERE CENTER 0 0 5 RAD 1 " +
             "TEXTURE AMBIENT 0.25 DIFFUSE 0.5 SPECULAR 0 OPACITY 1 COLOR 1 1 1 TEXFUNC 10 i "
             "CENTER 0 0 0 ROTATE 0 0 0 SCALE 1 1 1 UAXIS 1 0 0 VAXIS 0 1 0\nEND_SCENE\n",
         "v.dat:5:1: expected WAXIS in TEXTURE, got 'END_SCENE'"},
    };
    for (const BadVolume& c : cases) {
        SCOPED_TRACE(c.body);
        EXPECT_EQ(error_of(c.body), c.error);
    }
}

// The feature scene's JSON sibling states the same image, texture and coefficients.
TEST(VolumeTextureJson, FeatureSceneSiblingMatchesTheTachyonFile) {
    const std::string dir = std::string(FASTRT_SOURCE_DIR) + "/tests/scenes/tachyon_features/";
    const Scene dat = load_scene_file(dir + "volume_texture.dat");
    const Scene json = load_scene_file(dir + "volume_texture.json");
    ASSERT_EQ(json.images.size(), 1u);
    ASSERT_EQ(dat.images.size(), 1u);
    EXPECT_EQ(json.images[0].rgb, dat.images[0].rgb);
    EXPECT_EQ(json.images[0].depth, 4);
    ASSERT_EQ(json.textures.size(), 1u);
    ASSERT_EQ(dat.textures.size(), 1u);
    wire::expect_same_fields(json.textures[0], dat.textures[0]);
    const Material& ball = json.materials[json.spheres[0].material];
    EXPECT_EQ(ball.texture, 0u);
    EXPECT_EQ(ball.diffuse, dat.materials[dat.spheres[0].material].diffuse);
    const std::vector<std::uint8_t> bytes = encode_scene(json);
    wire::expect_same_fields(decode_scene(bytes), json);
}

class VolumeTextureJsonFile : public testing::TempFolderTest {
  protected:
    VolumeTextureJsonFile() : TempFolderTest("fastrt_voltex_") {}
};

// A raw image file is read relative to the scene's folder, 3 bytes a texel in file order, and
// listed among the files read.
TEST_F(VolumeTextureJsonFile, RawImageFileRelativeToTheScene) {
    {
        std::ofstream raw(file("v.raw"), std::ios::binary);
        const char bytes[] = {1, 2, 3, 4, 5, 6};
        raw.write(bytes, sizeof bytes);
    }
    const std::string text = R"({"images": {"v": {"size": [1, 2, 1], "file": "v.raw"}},
        "textures": {"t": {"type": "volume", "image": "v", "w_axis": [0, 0, 2]}},
        "materials": {"m": {"texture": "t"}}})";
    std::vector<std::string> files;
    const Scene s = parse_scene_json(text, "s.json", dir_.string(), &files);
    ASSERT_EQ(s.images.size(), 1u);
    EXPECT_EQ(s.images[0].rgb, (std::vector<std::uint8_t>{1, 2, 3, 4, 5, 6}));
    EXPECT_EQ(s.images[0].height, 2);
    EXPECT_EQ(s.textures[0].w_axis, Vec3(0, 0, 2));
    EXPECT_EQ(s.textures[0].u_axis, Vec3(1, 0, 0));  // the default
    EXPECT_EQ(s.materials[1].texture, 0u);
    EXPECT_EQ(s.materials[0].texture, kNoTexture);
    ASSERT_EQ(files.size(), 1u);
    EXPECT_EQ(files[0], file("v.raw"));
}

TEST(VolumeTextureCodec, ImagesTexturesAndTheMaterialIndexRoundTrip) {
    const Scene s =
        parse(imagedef("i", "f00 0f0") + "SPHERE CENTER 0 0 5 RAD 1 " + volume_texture("i"));
    const std::vector<std::uint8_t> bytes = encode_scene(s);
    wire::expect_same_fields(decode_scene(bytes), s);

    Scene bad_index = s;
    bad_index.materials.back().texture = 7;
    EXPECT_THROW(decode_scene(encode_scene(bad_index)), SceneCodecError);
    Scene bad_image = s;
    bad_image.textures[0].image = 3;
    EXPECT_THROW(decode_scene(encode_scene(bad_image)), SceneCodecError);
    Scene bad_size = s;
    bad_size.images[0].rgb.pop_back();
    EXPECT_THROW(decode_scene(encode_scene(bad_size)), SceneCodecError);
}

TEST(VolumeTextureLookup, TrilinearHitsTexelsAtTheirCentresAndBlendsBetween) {
    TextureImage image;
    image.width = 2;
    image.height = 2;
    image.depth = 2;
    image.rgb.assign(24, 0);
    image.rgb[3 * 7] = 255;  // texel (1, 1, 1): red
    EXPECT_EQ(trilinear_texel(image, 1, 1, 1), Vec3(1, 0, 0));
    EXPECT_EQ(trilinear_texel(image, 0, 1, 1), Vec3(0));
    EXPECT_NEAR(trilinear_texel(image, 0.5f, 0.5f, 0.5f).x, 1.0f / 8.0f, 1e-6f);
    EXPECT_EQ(trilinear_texel(image, 7, 7, 7), Vec3(1, 0, 0));  // clamped

    // Outside [0, 1) the coordinates wrap, as Tachyon's texture repeats.
    TextureMap map;
    map.u_axis = Vec3(0.25f, 0, 0);
    const std::vector<TextureImage> images{image};
    const Vec3 a = texture_colour(map, images, Vec3(1.0f, 0.5f, 0.5f));
    const Vec3 b = texture_colour(map, images, Vec3(5.0f, 0.5f, 0.5f));
    const Vec3 c = texture_colour(map, images, Vec3(-3.0f, 0.5f, 0.5f));
    EXPECT_NEAR(a.x, b.x, 1e-6f);
    EXPECT_NEAR(a.x, c.x, 1e-6f);
}

// An orthographic view of a plane lit by ambient light only (Ka 1): each pixel is the
// surface colour.
std::string flat_view(const std::string& texture) {
    return "CAMERA PROJECTION ORTHOGRAPHIC ZOOM 1 ASPECTRATIO 1 ANTIALIASING 0 RAYDEPTH 1 "
           "CENTER 0 0 0 VIEWDIR 0 0 1 UPDIR 0 1 0 END_CAMERA\n"
           "PLANE CENTER 0 0 5 NORMAL 0 0 -1 TEXTURE AMBIENT 1 DIFFUSE 0 SPECULAR 0 OPACITY 1 " +
           texture;
}

TEST(VolumeTextureRender, ConstantVolumeLooksLikeThePlainColour) {
    const Scene plain =
        parse(flat_view("COLOR 1 1 1 TEXFUNC 0\n") + "LIGHT CENTER 0 3 0 RAD 0 COLOR 1 1 1\n");
    const Scene textured =
        parse(imagedef("c", "fff fff fff fff fff fff fff fff", "2 2 2") +
              flat_view("COLOR 0.3 0.2 0.1 TEXFUNC 10 c CENTER 0.3 0 0 ROTATE 0 0 0 SCALE 1 1 1 "
                        "UAXIS 0.7 0.2 0 VAXIS 0 0.5 0.5 WAXIS 0.1 0.1 0.1\n") +
              "LIGHT CENTER 0 3 0 RAD 0 COLOR 1 1 1\n");
    EXPECT_EQ(make_scene_plan(plain, plain.settings).textured_materials, 0);
    EXPECT_EQ(make_scene_plan(textured, textured.settings).textured_materials, 1);
    const testing::Render a = testing::render(plain, plain.settings, 1, plain.height);
    const testing::Render b = testing::render(textured, textured.settings, 2, 7);
    EXPECT_TRUE(testing::bit_identical(a.image, b.image));
}

TEST(VolumeTextureRender, VolumeVaryingAlongUGivesAGradientAlongU) {
    // u = 0.72 (x + 0.69) over the window's x in [-2/3, 2/3]: red rises from left to right.
    const Scene s = parse(imagedef("g", "000000 550000 aa0000 ff0000", "4 1 1") +
                          flat_view("COLOR 1 1 1 TEXFUNC 10 g CENTER -0.69 0 5 ROTATE 0 0 0 "
                                    "SCALE 1 1 1 UAXIS 0.72 0 0 VAXIS 0 1 0 WAXIS 0 0 1\n"));
    const testing::Render r = testing::render(s, s.settings, 1, s.height);
    for (int y = 0; y < s.height; ++y) {
        for (int x = 1; x < s.width; ++x) {
            const Vec3 left = r.image.pixels[y * s.width + x - 1];
            const Vec3 here = r.image.pixels[y * s.width + x];
            EXPECT_LE(left.x, here.x) << x << "," << y;
            EXPECT_EQ(here.y, 0.0f);
        }
        // A 2-D image is MIP-filtered as in Tachyon: at this distance half of the 2-texel
        // level is blended in, which narrows the range.
        EXPECT_LT(r.image.pixels[y * s.width].x, 0.2f);
        EXPECT_GT(r.image.pixels[y * s.width + s.width - 1].x, 0.8f);
    }
}

}  // namespace
}  // namespace fastrt
