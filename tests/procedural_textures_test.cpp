// Tachyon's procedural textures (TEXFUNC 1 to 6, JSON "checker" ... "cylindrical_checker"):
// the noise lattice, each function's invariants, what the readers make of them and refuse,
// and how the codec carries them. Their pictures are compared with tachyon-nox's by the
// texfunc_* feature scenes (scripts/tachyon_features.py).
#include "common/render/procedural_textures.h"

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/codec/scene_codec.h"
#include "common/render/scene_plan.h"
#include "common/render/texture_lookup.h"
#include "common/scene/scene_loader.h"
#include "common/scene/tachyon/tachyon_loader.h"
#include "wire_fields_compare.h"

namespace fastrt {
namespace {

const std::string kHead = "BEGIN_SCENE\nRESOLUTION 40 30\n";

Scene parse(const std::string& body) {
    return parse_scene_tachyon(kHead + body + "END_SCENE\n", "p.dat", "", SceneLoadOptions{});
}

std::string error_of(const std::string& body) {
    try {
        parse_scene_tachyon(kHead + body, "p.dat", "", SceneLoadOptions{});
    } catch (const SceneError& e) {
        return e.what();
    }
    return "(no error)";
}

std::string json_error_of(const std::string& text) {
    try {
        parse_scene_json(text, "p.json", "", nullptr);
    } catch (const SceneError& e) {
        return e.what();
    }
    return "(no error)";
}

// A sphere whose texture is TEXFUNC `func` with the given parameters.
std::string textured_sphere(int func,
                            const std::string& params =
                                "CENTER 0 0 0 ROTATE 0 0 0 "
                                "SCALE 1 1 1",
                            const char* color = "0.5 0.25 1") {
    return std::string(
               "SPHERE CENTER 0 0 5 RAD 1 TEXTURE AMBIENT 0.2 DIFFUSE 0.6 SPECULAR 0 "
               "OPACITY 1 COLOR ") +
           color + " TEXFUNC " + std::to_string(func) + " " + params + "\n";
}

TextureMap map_of(TextureKind kind) {
    TextureMap t;
    t.kind = kind;
    return t;
}

const Vec3 kOrange(1.0f, 0.2f, 0.0f);
const Vec3 kBlue(0.0f, 0.2f, 1.0f);

TEST(NoiseLattice, TachyonsGeneratorFromItsSeedAndRange) {
    // The first draws of x <- 1099087573 x mod 2^32 from 1234567, scaled to [0, 12000).
    EXPECT_EQ(noise_lattice(0, 0, 0), 3114);
    EXPECT_EQ(noise_lattice(0, 0, 1), 254);
    EXPECT_EQ(noise_lattice(0, 0, 2), 10018);
    std::set<int> distinct;
    const int last = kNoiseLatticeSide - 1;
    for (int x = 0; x <= last; ++x) {
        for (int y = 0; y <= last; ++y) {
            for (int z = 0; z <= last; ++z) {
                const int v = noise_lattice(x, y, z);
                ASSERT_GE(v, 0);
                ASSERT_LT(v, kNoiseLatticeMax);
                distinct.insert(v);
                // The last plane of each axis repeats the first.
                const int twin =
                    noise_lattice(x == last ? 0 : x, y == last ? 0 : y, z == last ? 0 : z);
                ASSERT_EQ(v, twin) << x << " " << y << " " << z;
            }
        }
    }
    EXPECT_GT(distinct.size(), 5000u);  // a spread of values, not a constant
}

TEST(NoiseLattice, NoiseIsTheLatticeAtIntegersAndBetweenItsCorners) {
    for (int i = 0; i < 26; i += 5) {
        EXPECT_EQ(tachyon_noise(i, i + 1, 2), noise_lattice(i, i + 1, 2));
        // Signs do not matter: Tachyon takes |x|.
        EXPECT_EQ(tachyon_noise(-i, i + 1, -2), noise_lattice(i, i + 1, 2));
    }
    // Halfway along x: between the two lattice values (truncated as Tachyon does).
    const int a = noise_lattice(3, 4, 5);
    const int b = noise_lattice(4, 4, 5);
    const int mid = tachyon_noise(3.5, 4, 5);
    EXPECT_GE(mid, std::min(a, b));
    EXPECT_LE(mid, std::max(a, b));
    EXPECT_EQ(mid, static_cast<int>((b - a) * 0.5) + a);
    // Deterministic and finite everywhere, far points and NaN included.
    EXPECT_EQ(tachyon_noise(1e12, 3.25, -7.5), tachyon_noise(1e12, 3.25, -7.5));
    (void)tachyon_noise(std::nan(""), 0, 0);
}

TEST(ProceduralTexture, CheckerHasPeriodTwoThirdsAndAlternatingParity) {
    TextureMap t = map_of(TextureKind::Checker);
    t.center = Vec3(0.1f, -0.2f, 0.3f);
    // Cell centres: |p - c| * 3 + 0.5 rounds at the cell edges |p - c| = 1/6, 1/2, 5/6, ...
    auto at = [&](float i, float j, float k) {
        return procedural_colour(t, Vec3(t.center) + Vec3(i, j, k) / 3.0f);
    };
    EXPECT_EQ(at(0, 0, 0), kBlue);  // cell 0 0 0: even
    EXPECT_EQ(at(1, 0, 0), kOrange);
    EXPECT_EQ(at(1, 1, 0), kBlue);
    EXPECT_EQ(at(1, 1, 1), kOrange);
    EXPECT_EQ(at(2, 0, 0), kBlue);     // period 2/3
    EXPECT_EQ(at(-1, 0, 0), kOrange);  // mirrored about CENTER, as Tachyon takes |p - c|
    EXPECT_EQ(at(3, 5, 4), at(1, 1, 0));
    // The COLOR plays no part.
    t.color = Vec3(0.1f);
    EXPECT_EQ(at(1, 0, 0), kOrange);
}

TEST(ProceduralTexture, WoodRingsAreSymmetricAboutTheAxisAndRepeatEverySixtyScales) {
    TextureMap t = map_of(TextureKind::Wood);
    t.center = Vec3(1.0f, 2.0f, -0.5f);
    t.scale = Vec3(0.01f);
    const Vec3 green(0.8f, 1.0f, 0.2f);
    int green_count = 0;
    for (int i = 0; i < 200; ++i) {
        const float a = 0.03f * static_cast<float>(i);
        const float r = 0.02f + 0.013f * static_cast<float>(i % 37);
        const Vec3 d(r * std::sin(a), 0.1f * static_cast<float>(i % 5), r * std::cos(a));
        const Vec3 here = procedural_colour(t, Vec3(t.center) + d);
        EXPECT_TRUE(here == green || here == Vec3(0.0f));
        green_count += here == green;
        // Half a turn about the axis: the same ring (atan repeats every pi).
        EXPECT_EQ(procedural_colour(t, Vec3(t.center) + Vec3(-d.x, d.y, -d.z)), here) << i;
    }
    EXPECT_GT(green_count, 80);  // 40 of each 60 units
    EXPECT_LT(green_count, 180);
    // Along a ray from the axis at a fixed angle the rings repeat every 60 x SCALE.
    const Vec3 dir = glm::normalize(Vec3(0.3f, 0.0f, 0.8f));
    int matches = 0;
    for (int i = 0; i < 50; ++i) {
        const float r = 0.05f + 0.0123f * static_cast<float>(i);
        matches += procedural_colour(t, Vec3(t.center) + r * dir) ==
                   procedural_colour(t, Vec3(t.center) + (r + 0.6f) * dir);
    }
    EXPECT_GE(matches, 45);  // all but points within rounding of a ring's edge
}

TEST(ProceduralTexture, CylindricalCheckerDependsOnAngleAndHeightAboutZ) {
    TextureMap t = map_of(TextureKind::CylindricalChecker);
    t.center = Vec3(0.5f, 0.5f, 0.0f);
    auto at = [&](float turn, float radius, float z) {
        const float a = 6.2831853f * turn;
        return procedural_colour(
            t, Vec3(t.center) + Vec3(radius * std::cos(a), radius * std::sin(a), z));
    };
    // 18 checks a turn, 10 a unit along z; the radius plays no part.
    EXPECT_EQ(at(0.5f / 18, 1, 0.05f), kBlue);
    EXPECT_EQ(at(1.5f / 18, 1, 0.05f), kOrange);
    EXPECT_EQ(at(1.5f / 18, 1, 0.15f), kBlue);
    EXPECT_EQ(at(1.5f / 18, 7, 0.15f), kBlue);
    EXPECT_EQ(at(1.5f / 18, 1, -0.15f), kBlue);  // |z|
    EXPECT_EQ(at(3.5f / 18, 0.2f, 1.05f), at(1.5f / 18, 3, 0.05f));
}

TEST(ProceduralTexture, GritScalesTheColourByADeterministicFactor) {
    TextureMap t = map_of(TextureKind::Grit);
    t.color = Vec3(0.5f, 0.25f, 1.0f);
    double sum = 0;
    std::set<float> factors;
    const int n = 4000;
    for (int i = 0; i < n; ++i) {
        const Vec3 p(0.001f * static_cast<float>(i), 0.5f, -0.002f * static_cast<float>(i));
        const Vec3 c = procedural_colour(t, p);
        EXPECT_EQ(procedural_colour(t, p), c);  // a function of the point
        const float f = c.z;
        ASSERT_GE(f, 0.8f);
        ASSERT_LT(f, 1.0f);
        EXPECT_NEAR(c.x, 0.5f * f, 1e-6f);
        EXPECT_NEAR(c.y, 0.25f * f, 1e-6f);
        sum += f;
        factors.insert(f);
    }
    EXPECT_NEAR(sum / n, 0.9, 0.005);  // uniform in [0.8, 1)
    EXPECT_GT(factors.size(), 1000u);
}

TEST(ProceduralTexture, GradientIsTheColourWhereTheNoiseIsPositive) {
    TextureMap t = map_of(TextureKind::Gradient);
    t.color = Vec3(0.9f, 0.4f, 0.2f);
    t.center = Vec3(0.25f, 0.5f, 0.75f);
    for (int i = 0; i < 100; ++i) {
        const Vec3 d(0.37f * static_cast<float>(i), 0.11f * static_cast<float>(i), 1.5f);
        const int noise = tachyon_noise(d.x, d.y, d.z);
        const Vec3 want = noise > 0 ? t.color : t.color * 0.01f;
        const Vec3 got = procedural_colour(t, Vec3(t.center) + d);
        EXPECT_NEAR(got.x, want.x, 1e-5f);
        EXPECT_NEAR(got.z, want.z, 1e-5f);
    }
}

TEST(ProceduralTexture, MarbleDependsOnThePointFromCenterAlone) {
    TextureMap a = map_of(TextureKind::Marble);
    TextureMap b = a;
    b.scale = Vec3(0.1f);
    b.color = Vec3(0.2f);
    TextureMap moved = a;
    moved.center = Vec3(2.0f, -1.0f, 0.5f);
    std::set<float> reds;
    for (int i = 0; i < 300; ++i) {
        // Multiples of 1/128: p + center is exact, so both see the same point.
        const Vec3 p(0.0078125f * static_cast<float>(i), 0.25f,
                     2.0f + 0.0078125f * static_cast<float>(i % 64));
        const Vec3 c = procedural_colour(a, p);
        EXPECT_EQ(procedural_colour(b, p), c);
        // The renderer's camera-relative points and centres: the same pattern.
        EXPECT_EQ(procedural_colour(moved, p + Vec3(moved.center)), c);
        for (int k = 0; k < 3; ++k) {
            EXPECT_GE(c[k], 0.0f);
            EXPECT_LE(c[k], 1.0f);
        }
        reds.insert(c.x);
    }
    EXPECT_GT(reds.size(), 50u);  // veined, not flat
}

TEST(ProceduralTexture, DegenerateParametersColourWithoutFailing) {
    // SCALE 0 (Tachyon divides by it) and a point on the cylindrical checker's axis give NaN in
    // Tachyon's arithmetic; its casts then yield the lowest integer, and so do fastrt's.
    TextureMap wood = map_of(TextureKind::Wood);
    wood.scale = Vec3(0.0f);
    EXPECT_EQ(procedural_colour(wood, Vec3(0.5f, 0.5f, 0.5f)), Vec3(0.8f, 1.0f, 0.2f));
    TextureMap cyl = map_of(TextureKind::CylindricalChecker);
    EXPECT_EQ(procedural_colour(cyl, Vec3(0.0f, 0.0f, 0.05f)), kBlue);
}

TEST(ProceduralTextureTachyon, TexfuncsOneToSixBecomeTexturesOfTheirKind) {
    const TextureKind kinds[] = {TextureKind::Checker,  TextureKind::Grit,
                                 TextureKind::Marble,   TextureKind::Wood,
                                 TextureKind::Gradient, TextureKind::CylindricalChecker};
    for (int func = 1; func <= 6; ++func) {
        SCOPED_TRACE(func);
        const Scene s = parse(textured_sphere(func, "CENTER 1 2 3 ROTATE 4 5 6 SCALE 7 8 9") +
                              textured_sphere(func, "CENTER 1 2 3 ROTATE 4 5 6 SCALE 7 8 9"));
        ASSERT_EQ(s.textures.size(), 1u);  // identical blocks share one texture and material
        const TextureMap& t = s.textures[0];
        EXPECT_EQ(t.kind, kinds[func - 1]);
        // Tachyon's marble and grit use the world point: the reader drops their CENTER.
        const bool world = t.kind == TextureKind::Marble || t.kind == TextureKind::Grit;
        EXPECT_EQ(t.center, world ? DVec3(0.0) : DVec3(1, 2, 3));
        EXPECT_EQ(t.offset, Vec3(4, 5, 6));
        EXPECT_EQ(t.scale, Vec3(7, 8, 9));
        const bool coloured = t.kind == TextureKind::Grit || t.kind == TextureKind::Gradient;
        EXPECT_EQ(t.color, coloured ? Vec3(0.5f, 0.25f, 1.0f) : Vec3(1.0f));
        ASSERT_EQ(s.spheres.size(), 2u);
        EXPECT_EQ(s.spheres[0].material, s.spheres[1].material);
        const Material& m = s.materials[s.spheres[0].material];
        EXPECT_EQ(m.texture, 0u);
        // The texture supplies the colour: the material keeps Kd and Ka.
        EXPECT_EQ(m.diffuse, Vec3(0.6f));
        EXPECT_EQ(m.ambient, Vec3(0.2f));
        EXPECT_EQ(make_scene_plan(s, s.settings).textured_materials, 1);
    }
    // Another COLOR is another texture (grit and gradient scale it).
    const Scene two = parse(textured_sphere(2) + textured_sphere(2,
                                                                 "CENTER 0 0 0 ROTATE 0 0 0 "
                                                                 "SCALE 1 1 1",
                                                                 "1 1 1"));
    EXPECT_EQ(two.textures.size(), 2u);
}

TEST(ProceduralTextureTachyon, ExampleModel2LoadsWithItsFourFunctions) {
    const Scene s = load_scene_file("/usr/share/doc/tachyon/examples/scenes/model2.dat");
    std::set<TextureKind> kinds;
    for (const TextureMap& t : s.textures) kinds.insert(t.kind);
    EXPECT_EQ(kinds, (std::set<TextureKind>{TextureKind::Checker, TextureKind::Marble,
                                            TextureKind::Wood, TextureKind::CylindricalChecker}));
}

TEST(ProceduralTextureTachyon, BadInputIsOneLineAtItsPlace) {
    struct Bad {
        std::string body;
        const char* error;
    };
    const std::string sphere =
        "SPHERE CENTER 0 0 5 RAD 1 TEXTURE AMBIENT 0.2 DIFFUSE 0.6 SPECULAR 0 OPACITY 1 "
        "COLOR 1 1 1 TEXFUNC ";
    const Bad cases[] = {
        {sphere + "1 ROTATE 0 0 0 SCALE 1 1 1\n",
         "p.dat:3:102: expected CENTER in TEXTURE, got 'ROTATE'"},
        {sphere + "3 CENTER 0 0 0 SCALE 1 1 1\n",
         "p.dat:3:115: expected ROTATE in TEXTURE, got 'SCALE'"},
        {sphere + "4 CENTER 0 0 0 ROTATE 0 0 0\nEND_SCENE\n",
         "p.dat:4:1: expected SCALE in TEXTURE, got 'END_SCENE'"},
        {sphere + "2 CENTER 0 0 0 ROTATE 0 x 0 SCALE 1 1 1\n",
         "p.dat:3:124: expected a number after ROTATE, got 'x'"},
        {sphere + "6 CENTER 0 0",
         "p.dat:3:112: unexpected end of file, expected a number after CENTER"},
    };
    for (const Bad& c : cases) {
        SCOPED_TRACE(c.body);
        EXPECT_EQ(error_of(c.body), c.error);
    }
}

TEST(ProceduralTextureJson, TypesParametersAndDefaults) {
    const Scene s = parse_scene_json(R"({"textures": {
        "c": {"type": "checker", "center": [1, 2, 3]},
        "g": {"type": "grit", "color": [0.5, 0.25, 1]},
        "m": {"type": "marble"},
        "w": {"type": "wood", "center": [0, 1, 0], "offset": [1, 1, 1], "scale": [0.01, 0.02, 0.03]},
        "n": {"type": "gradient"},
        "y": {"type": "cylindrical_checker"}},
        "materials": {"wm": {"texture": "w"}}})",
                                     "p.json", "", nullptr);
    ASSERT_EQ(s.textures.size(), 6u);
    std::vector<TextureKind> kinds;
    for (const TextureMap& t : s.textures) kinds.push_back(t.kind);
    EXPECT_EQ(kinds,
              (std::vector<TextureKind>{TextureKind::Checker, TextureKind::Grit,
                                        TextureKind::Marble, TextureKind::Wood,
                                        TextureKind::Gradient, TextureKind::CylindricalChecker}));
    EXPECT_EQ(s.textures[0].center, DVec3(1, 2, 3));
    EXPECT_EQ(s.textures[1].color, Vec3(0.5f, 0.25f, 1.0f));
    EXPECT_EQ(s.textures[2].color, Vec3(1.0f));  // the default
    EXPECT_EQ(s.textures[3].scale, Vec3(0.01f, 0.02f, 0.03f));
    EXPECT_EQ(s.textures[3].offset, Vec3(1.0f));
    EXPECT_EQ(s.materials[1].texture, 3u);
    // The codec carries every field, the colour included.
    wire::expect_same_fields(decode_scene(encode_scene(s)), s);
}

TEST(ProceduralTextureJson, KeysTheTypeDoesNotReadAreErrors) {
    struct Bad {
        const char* text;
        const char* error;
    };
    const Bad cases[] = {
        {R"({"textures": {"t": {"type": "checker", "image": "i"}}})",
         "p.json: textures.t.image: unknown key (expected one of: type, center, offset, scale)"},
        {R"({"textures": {"t": {"type": "wood", "color": [1, 0, 0]}}})",
         "p.json: textures.t.color: unknown key (expected one of: type, center, offset, scale)"},
        {R"({"textures": {"t": {"type": "marble", "u_axis": [1, 0, 0]}}})",
         "p.json: textures.t.u_axis: unknown key (expected one of: type, center, offset, scale)"},
        {R"({"textures": {"t": {"type": "grit", "color": [11, 0, 0]}}})",
         "p.json: textures.t.color[0]: must be in [0, 10], got 11"},
    };
    for (const Bad& c : cases) {
        SCOPED_TRACE(c.text);
        EXPECT_EQ(json_error_of(c.text), c.error);
    }
}

// The feature scenes' JSON siblings state the same textures and coefficients.
TEST(ProceduralTextureJson, FeatureSceneSiblingsMatchTheTachyonFiles) {
    const std::string dir = std::string(FASTRT_SOURCE_DIR) + "/tests/scenes/tachyon_features/";
    for (const char* name : {"texfunc_checker", "texfunc_wood", "texfunc_marble"}) {
        SCOPED_TRACE(name);
        const Scene dat = load_scene_file(dir + name + ".dat");
        const Scene json = load_scene_file(dir + name + ".json");
        ASSERT_EQ(json.textures.size(), dat.textures.size());
        for (std::size_t i = 0; i < dat.textures.size(); ++i) {
            EXPECT_EQ(json.textures[i].kind, dat.textures[i].kind);
            EXPECT_EQ(json.textures[i].center, dat.textures[i].center);
            EXPECT_EQ(json.textures[i].scale, dat.textures[i].scale);
        }
    }
}

}  // namespace
}  // namespace fastrt
