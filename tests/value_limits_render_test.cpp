// The largest values the scene readers accept (radiometric_limits.h, coordinate_limits.h),
// rendered: every pixel is finite, a lit scene is not black, and the EXR written for it reads
// back finite (docs/robustness.md, classes 4 and 5). The refusals just beyond these values are
// the corpus files value_* and range_* of tests/scenes/bad/ and tests/bad_tachyon/.
#include <cmath>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/image/image_io.h"
#include "common/render/light_sampling.h"
#include "common/scene/coordinate_limits.h"
#include "common/scene/radiometric_limits.h"
#include "common/scene/scene_loader.h"
#include "common/scene/tachyon/tachyon_loader.h"
#include "run_command.h"
#include "temp_folder_test.h"
#include "test_render.h"

namespace fastrt {
namespace {

struct LimitScene {
    const char* name;
    bool tachyon;
    std::string text;
    bool lit;  // some pixel must be non-black
};

void PrintTo(const LimitScene& s, std::ostream* os) {
    *os << s.name;
}

// A 16x16 JSON scene: `camera`, `lights`, `materials` and `objects` as JSON text, and any
// other top-level members in `extra` (each followed by a comma).
std::string json_scene(const std::string& camera, const std::string& lights,
                       const std::string& materials, const std::string& objects,
                       const std::string& extra = "") {
    return "{" + extra + R"("image": {"width": 16, "height": 16}, "camera": )" + camera +
           R"(, "sampling": {"max_depth": 4}, "lights": )" + lights + R"(, "materials": )" +
           materials + R"(, "objects": )" + objects + "}";
}

const std::string kCamera = R"({"position": [0, 1, -5], "look_at": [0, 0, 0]})";
const std::string kPointLight = R"([{"type": "point", "position": [0, 5, -5]}])";
const std::string kSun = R"([{"type": "directional", "direction": [0, -1, 0.3]}])";
const std::string kGrey = R"({"m": {"diffuse": [0.8, 0.8, 0.8]}})";
const std::string kSphere =
    R"([{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"}])";

std::string many_lights(int n, const std::string& light) {
    std::string s = "[";
    for (int i = 0; i < n; ++i) s += (i ? ", " : "") + light;
    return s + "]";
}

// Facing mirrors that also transmit (reflect + transmit = 2, the heaviest ray tree) between
// which a bright, vertex-coloured triangle sits under 64 of the brightest lights.
std::string worst_case_scene() {
    const std::string light =
        R"({"type": "point", "position": [0, 0.5, -0.5], "color": 1000000, "attenuation": [0, 0, 1]})";
    const std::string materials =
        R"({"m": {"diffuse": [10, 10, 10], "ambient": [10, 10, 10], "specular": 10, "shininess": 1},)"
        R"( "glass": {"diffuse": [10, 10, 10], "specular": 10, "reflect": 1, "transmit": 1}})";
    const std::string objects =
        R"([{"type": "mesh", "positions": [[-2, -1, 0], [2, -1, 0], [0, 2, 0]], "indices": [0, 1, 2],)"
        R"( "colors": [[10, 10, 10], [10, 10, 10], [10, 10, 10]], "material": "m"},)"
        R"( {"type": "plane", "point": [0, 0, 3], "normal": [0, 0, 1], "material": "glass"},)"
        R"( {"type": "plane", "point": [0, 0, -8], "normal": [0, 0, 1], "material": "glass"}])";
    return json_scene(
        kCamera, many_lights(64, light), materials, objects,
        R"("ambient": [1000000, 1000000, 1000000], "background": [1000000, 1000000, 1000000],)"
        R"( "ambient_occlusion": {"samples": 2, "color": 1000000, "rescale_direct": 10},)");
}

std::vector<LimitScene> limit_scenes() {
    const std::string lit_sphere = json_scene(kCamera, kPointLight, kGrey, kSphere);
    auto with_light = [&](const std::string& light) {
        return json_scene(kCamera, "[" + light + "]", kGrey, kSphere);
    };
    auto with_material = [&](const std::string& material) {
        return json_scene(kCamera, kPointLight, "{\"m\": " + material + "}", kSphere);
    };
    return {
        {"LightColour", false,
         with_light(R"({"type": "point", "position": [0, 5, -5], "color": 1000000})"), true},
        {"LightIntensity", false,
         with_light(R"({"type": "point", "position": [0, 5, -5], "intensity": 1000000})"), true},
        {"LightColourTimesIntensity", false,
         with_light(
             R"({"type": "point", "position": [0, 5, -5], "color": 1000, "intensity": 1000})"),
         true},
        {"TinyConstantAttenuation", false,
         with_light(
             R"({"type": "point", "position": [0, 5, -5], "color": 1000000, "attenuation": [1e-45, 0, 0]})"),
         true},
        {"InverseSquareLightOnTheSurface", false,
         with_light(
             R"({"type": "point", "position": [0, 1, 0], "color": 1000000, "attenuation": [0, 0, 1]})"),
         true},
        {"RectLightTouchingTheSurface", false,
         with_light(
             R"({"type": "rect", "corner": [-1, 1, -1], "edge_u": [2, 0, 0], "edge_v": [0, 0, 2], "color": 1000000, "attenuation": [0, 0, 1]})"),
         true},
        {"Diffuse", false, with_material(R"({"diffuse": [10, 10, 10]})"), true},
        {"AmbientReflectanceAndAmbientLight", false,
         json_scene(kCamera, "[]", R"({"m": {"ambient": [10, 10, 10]}})", kSphere,
                    R"("ambient": [1000000, 1000000, 1000000],)"),
         true},
        {"Specular", false, with_material(R"({"specular": 10, "shininess": 1})"), true},
        {"AmbientOcclusion", false,
         json_scene(
             kCamera, kPointLight, R"({"m": {"diffuse": [10, 10, 10]}})", kSphere,
             R"("ambient_occlusion": {"samples": 4, "color": 1000000, "rescale_direct": 10},)"),
         true},
        {"BackgroundWithFog", false,
         json_scene(
             kCamera, kPointLight, kGrey, kSphere,
             R"("background": [1000000, 1000000, 1000000], "fog": {"mode": "linear", "start": 0, "end": 10, "color": [1000000, 1000000, 1000000]},)"),
         true},
        {"GradientBackground", false,
         json_scene(
             kCamera, kPointLight, kGrey, kSphere,
             R"("background_gradient": {"mode": "sky_sphere", "top_color": [1000000, 1000000, 1000000], "bottom_color": [1000000, 1000000, 1000000]},)"),
         true},
        {"MeshColours", false,
         json_scene(
             kCamera, kPointLight, R"({"m": {"diffuse": [10, 10, 10]}})",
             R"([{"type": "mesh", "positions": [[-1, 0, 0], [1, 0, 0], [0, 1, 0]], "indices": [0, 1, 2], "colors": [[10, 10, 10], [10, 10, 10], [10, 10, 10]], "material": "m"}])"),
         true},
        {"MostLights", false,
         json_scene(
             kCamera,
             many_lights(static_cast<int>(kMaxLights),
                         R"({"type": "directional", "direction": [0, -1, 0.3], "color": 1000000})"),
             R"({"m": {"diffuse": [10, 10, 10], "specular": 10}})", kSphere),
         true},
        {"WorstCaseTogether", false, worst_case_scene(), true},
        // Coordinates: the usable range is 1e17 (coordinate_limits.h).
        {"GroundSphereAroundTheCamera", false,
         json_scene(
             kCamera, kSun, kGrey,
             R"([{"type": "sphere", "center": [0, -1e17, 0], "radius": 1e17, "material": "m"}])"),
         true},
        {"FarSphere", false,
         json_scene(
             R"({"position": [0, 0, 0], "look_at": [0, 0, 1], "fov_deg": 20})",
             R"([{"type": "directional", "direction": [0, 0, 1]}])", kGrey,
             R"([{"type": "sphere", "center": [0, 0, 1e17], "radius": 5e16, "material": "m"}])"),
         true},
        {"CameraAndGeometryAtOppositeEnds", false,
         json_scene(
             R"({"position": [1e17, 1e17, 1e17], "look_at": [0, 0, 0]})",
             R"([{"type": "point", "position": [1e17, 1e17, -1e17]}])", kGrey,
             R"([{"type": "sphere", "center": [-1e17, -1e17, -1e17], "radius": 1e17, "material": "m"},)"
             R"( {"type": "plane", "point": [0, -1e17, 0], "normal": [0, 1, 0], "material": "m"}])"),
         true},
        {"MeshVertices", false,
         json_scene(
             kCamera, kSun, kGrey,
             R"([{"type": "triangle", "vertices": [[-1e17, -1, -1e17], [1e17, -1, -1e17], [0, -1, 1e17]], "material": "m"}])"),
         true},
        {"TransformedToTheEdge", false,
         json_scene(
             kCamera, kSun, kGrey,
             R"([{"type": "sphere", "center": [0, -1e15, 0], "radius": 1e15, "material": "m", "transform": {"scale": 100}}])"),
         true},
        {"FarPlanePoint", false,
         json_scene(
             R"({"position": [0, 0, 0], "look_at": [0, -1, 1]})", kSun, kGrey,
             R"([{"type": "plane", "point": [1e17, -1e17, 1e17], "normal": [0, 1, 0], "material": "m"}])"),
         true},
        // No ambient light: only the far light can light the sphere.
        {"FarLight", false,
         json_scene(kCamera, R"([{"type": "point", "position": [0, 1e17, -1e17]}])", kGrey, kSphere,
                    R"("ambient": [0, 0, 0],)"),
         true},
        {"CylinderAroundTheCamera", false,
         json_scene(
             kCamera, R"([{"type": "point", "position": [0, 1, -5]}])", kGrey,
             R"([{"type": "cylinder", "base": [0, -1e17, 0], "axis": [0, 1e17, 0], "radius": 1e17, "material": "m"},)"
             R"( {"type": "infinite_cylinder", "point": [0, 0, 0], "axis": [1, 0, 0], "radius": 1e17, "material": "m"}])"),
         true},
        {"RingUnderTheCamera", false,
         json_scene(
             kCamera, kSun, kGrey,
             R"([{"type": "ring", "center": [0, -1, 0], "normal": [0, 1, 0], "outer": 1e17, "material": "m"}])"),
         true},
        // A grazing ray meets an unbounded surface arbitrarily far away; the shadow ray from
        // there would start beyond Embree's range (which aborts). Far hits are not hits.
        {"GrazingPlaneFromFarAbove", false,
         json_scene(
             R"({"position": [0, 1e17, 0], "look_at": [0, 1e17, 1]})", kSun, kGrey,
             R"([{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"},)"
             R"( {"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "m"}])"),
         true},
        {"GrazingInfiniteCylinder", false,
         json_scene(
             R"({"position": [0, 0, 0], "look_at": [0, 0, 1]})", kSun, kGrey,
             R"([{"type": "sphere", "center": [0, 0, 5], "radius": 1, "material": "m"},)"
             R"( {"type": "infinite_cylinder", "point": [0, 0, 0], "axis": [0, 0, 1], "radius": 1e17, "material": "m"}])"),
         true},
        {"WidestOrthographicWindow", false,
         json_scene(
             R"({"position": [0, 0, -5], "look_at": [0, 0, 0], "projection": "orthographic", "frustum": [-1e17, 1e17, -1e17, 1e17]})",
             kSun, kGrey,
             R"([{"type": "plane", "point": [0, 0, 1e17], "normal": [0, 0, 1], "material": "m"}])"),
         true},
        {"WidestPerspectiveWindow", false,
         json_scene(
             R"({"position": [0, 0, -5], "look_at": [0, 0, 0], "frustum": [-1e17, 1e17, -1e17, 1e17]})",
             kSun, kGrey,
             R"([{"type": "plane", "point": [0, -1, 0], "normal": [0, 1, 0], "material": "m"}])",
             R"("background_gradient": {"mode": "sky_sphere", "top_color": [1, 1, 1]},)"),
         true},
        {"TachyonSmallestZoom", true,
         "BEGIN_SCENE RESOLUTION 16 16\n"
         "CAMERA PROJECTION ORTHOGRAPHIC ZOOM 2e-6 ASPECTRATIO 2e-6 ANTIALIASING 0 RAYDEPTH 4 "
         "CENTER 0 0 -5 VIEWDIR 0 0 1 UPDIR 0 1 0 END_CAMERA\n"
         "DIRECTIONAL_LIGHT DIRECTION 0 0 1 COLOR 1 1 1\n"
         "PLANE CENTER 0 0 10 NORMAL 0 0 1 TEXTURE AMBIENT 0.1 DIFFUSE 0.9 SPECULAR 0 OPACITY 1 "
         "COLOR 1 1 1 TEXFUNC 0\n"
         "END_SCENE\n",
         true},
        {"TachyonBrightest", true,
         "BEGIN_SCENE RESOLUTION 16 16\n"
         "CAMERA ZOOM 1 ASPECTRATIO 1 ANTIALIASING 0 RAYDEPTH 4 CENTER 0 1 -5 VIEWDIR 0 -0.2 1 "
         "UPDIR 0 1 0 END_CAMERA\n"
         "BACKGROUND 1000000 1000000 1000000\n"
         "SHADER_MODE FULL AMBIENT_OCCLUSION AMBIENT_COLOR 1000000 1000000 1000000 "
         "RESCALE_DIRECT 10 SAMPLES 2 END_SHADER_MODE\n"
         "LIGHT CENTER 0 1 0 RAD 0 ATTENUATION CONSTANT 0 LINEAR 0 QUADRATIC 1 "
         "COLOR 1000000 1000000 1000000\n"
         "SPHERE CENTER 0 0 0 RAD 1 TEXTURE AMBIENT 1 DIFFUSE 10 SPECULAR 1 OPACITY 0 "
         "PHONG METAL 10 PHONG_SIZE 1 COLOR 1 1 1 TEXFUNC 0\n"
         "VCSTRI V0 -2 -1 1 V1 2 -1 1 V2 0 2 1 N0 0 0 -1 N1 0 0 -1 N2 0 0 -1 "
         "C0 10 10 10 C1 10 10 10 C2 10 10 10 TEXTURE AMBIENT 10 DIFFUSE 10 SPECULAR 0 "
         "OPACITY 1 VCST\n"
         "END_SCENE\n",
         true},
        {"TachyonGroundSphere", true,
         "BEGIN_SCENE RESOLUTION 16 16\n"
         "CAMERA ZOOM 1 ASPECTRATIO 1 ANTIALIASING 0 RAYDEPTH 4 CENTER 0 0 -5 VIEWDIR 0 0 1 "
         "UPDIR 0 1 0 END_CAMERA\n"
         "DIRECTIONAL_LIGHT DIRECTION 0 -1 0.3 COLOR 1 1 1\n"
         "SPHERE CENTER 0 -1e17 0 RAD 1e17 TEXTURE AMBIENT 0.1 DIFFUSE 0.9 SPECULAR 0 OPACITY 1 "
         "COLOR 1 1 1 TEXFUNC 0\n"
         "END_SCENE\n",
         true},
    };
}

class ValueLimitsRender : public testing::TempFolderTest,
                          public ::testing::WithParamInterface<LimitScene> {
  protected:
    ValueLimitsRender() : TempFolderTest("fastrt_value_limits_") {}
};

TEST_P(ValueLimitsRender, EveryPixelIsFiniteAndTheExrHoldsNoInfOrNan) {
    const LimitScene& c = GetParam();
    const Scene scene = c.tachyon ? parse_scene_tachyon(c.text, "limit.dat", "")
                                  : parse_scene_json(c.text, "limit.json", "");
    RenderSettings settings = scene.settings;
    const testing::Render r = testing::render(scene, settings, 2, 8);
    int lit = 0;
    for (const Vec3& p : r.image.pixels) {
        ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))
            << c.name << ": [" << p.x << ", " << p.y << ", " << p.z << "]";
        EXPECT_GE(glm::min(p.x, glm::min(p.y, p.z)), 0.0f) << c.name;
        if (max_component(p) > 0.0f) ++lit;
    }
    if (c.lit) {
        EXPECT_GT(lit, 0) << c.name << " renders black";
    }
    const std::string exr = file("limit.exr");
    write_exr(r.image, exr);
    const Image back = read_exr(exr);
    ASSERT_EQ(back.pixels.size(), r.image.pixels.size());
    for (const Vec3& p : back.pixels) {
        ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) << c.name;
    }
}

INSTANTIATE_TEST_SUITE_P(Scene, ValueLimitsRender, ::testing::ValuesIn(limit_scenes()),
                         [](const ::testing::TestParamInfo<LimitScene>& p) {
                             return std::string(p.param.name);
                         });

// The whole program on the heaviest accepted scene: it renders (exit 0) and its EXR, written
// through the FrameJob and the film as any run's, holds finite values only.
class ValueLimitsCli : public testing::TempFolderTest {
  protected:
    ValueLimitsCli() : TempFolderTest("fastrt_value_limits_cli_") {}
};

TEST_F(ValueLimitsCli, WorstCaseSceneWritesAFiniteExr) {
    std::ofstream(file("worst.json")) << worst_case_scene();
    const testing::CommandResult r =
        testing::run_command(std::string(FASTRT_BINARY) + " --quiet " + file("worst.json") +
                             " -o " + file("worst.png") + " --exr " + file("worst.exr") + " 2>&1");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const Image exr = read_exr(file("worst.exr"));
    int lit = 0;
    for (const Vec3& p : exr.pixels) {
        ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
        if (max_component(p) > 0.0f) ++lit;
    }
    EXPECT_GT(lit, 0);
}

// The attenuation gain is capped where the denominator c + l*d + q*d^2 vanishes; elsewhere it
// is 1 / denominator to the bit.
TEST(ValueLimits, AttenuationGainIsCapped) {
    Light light;
    light.attenuation = Vec3(1e-45f, 0.0f, 0.0f);
    EXPECT_EQ(light_attenuation(light, 1.0f), kMaxAttenuationGain);
    light.attenuation = Vec3(0.0f, 0.0f, 1.0f);
    EXPECT_EQ(light_attenuation(light, 1e-30f), kMaxAttenuationGain);
    EXPECT_EQ(light_attenuation(light, 0.0f), kMaxAttenuationGain);
    EXPECT_EQ(light_attenuation(light, 2.0f), 1.0f / 4.0f);
    light.attenuation = Vec3(1.0f, 0.5f, 0.25f);
    EXPECT_EQ(light_attenuation(light, 3.0f), 1.0f / (1.0f + (0.5f + 0.25f * 3.0f) * 3.0f));
}

// Values just inside the limits load; the refusals just outside are in the corpus.
TEST(ValueLimits, TheLimitsThemselvesLoad) {
    EXPECT_NO_THROW(parse_scene_json(
        json_scene(R"({"position": [1e17, -1e17, 1e17], "look_at": [0, 0, 0]})",
                   R"([{"type": "point", "position": [-1e17, 0, 0], "color": [1000000, 0, 0]}])",
                   R"({"m": {"diffuse": [10, 0, 0], "specular": 10}})",
                   R"([{"type": "sphere", "center": [-1e17, 1e17, -1e17], "radius": 1e17}])"),
        "edge.json", ""));
    EXPECT_EQ(kMaxCoordinate, 1e17);
}

}  // namespace
}  // namespace fastrt
