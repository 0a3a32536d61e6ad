// Depth of field: the thin lens of CameraModel (rays through the point in focus, lens points
// inside the aperture), its renders (a vanishing lens converges to the pinhole, the focal plane
// stays sharp while the rest blurs, any thread count gives the same bits, lens noise at the
// corners is reported), and both readers (PERSPECTIVE_DOF's two spellings, the JSON keys).
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/render/adaptive_sampler.h"
#include "common/render/camera_model.h"
#include "common/scene/scene_loader.h"
#include "common/scene/tachyon/tachyon_loader.h"
#include "scene_errors.h"
#include "test_render.h"
#include "test_scenes.h"

namespace fastrt {
namespace {

using testing::parse_error;

Camera lens_camera(LensShape shape, FocusSurface focus) {
    Camera c;
    c.position = Vec3(0.0f, 0.0f, 0.0f);
    c.look_at = Vec3(0.0f, 0.0f, 1.0f);
    c.up = Vec3(0.0f, 1.0f, 0.0f);
    c.fov_deg = 50.0f;
    c.lens_radius = 0.2f;
    c.focal_distance = 3.0f;
    c.lens_shape = shape;
    c.focus_surface = focus;
    return c;
}

const Vec2 kLensPoints[] = {
    {0.0f, 0.0f}, {0.999f, 0.5f}, {0.25f, 0.75f}, {0.5f, 0.5f}, {0.1f, 0.95f}};

TEST(DepthOfField, PinholeCameraIgnoresTheLensPoint) {
    Camera c = lens_camera(LensShape::Disc, FocusSurface::Sphere);
    c.lens_radius = 0.0f;
    const CameraModel model(c, 40, 30);
    EXPECT_FALSE(model.has_lens());
    const Ray a = model.generate(7.25f, 11.5f);
    const Ray b = model.generate(7.25f, 11.5f, Vec2(0.9f, 0.1f));
    EXPECT_EQ(a.origin, b.origin);
    EXPECT_EQ(a.dir, b.dir);
}

// Every lens point's ray meets the pinhole ray at the point in focus: `focal_distance` along
// the pinhole ray (sphere) or at depth `focal_distance` along the view (plane).
TEST(DepthOfField, EveryLensRayPassesThroughThePointInFocus) {
    for (FocusSurface focus : {FocusSurface::Sphere, FocusSurface::Plane}) {
        const Camera c = lens_camera(LensShape::Disc, focus);
        const CameraModel model(c, 40, 30);
        ASSERT_TRUE(model.has_lens());
        const Ray pin = model.generate(3.0f, 25.0f);
        const float t =
            focus == FocusSurface::Sphere ? c.focal_distance : c.focal_distance / pin.dir.z;
        const Vec3 focus_point = pin.origin + t * pin.dir;
        for (Vec2 l : kLensPoints) {
            const Ray r = model.generate(3.0f, 25.0f, l);
            EXPECT_NEAR(glm::length(r.dir), 1.0f, 1e-5f);
            // The ray's closest approach to the focus point.
            const Vec3 d = focus_point - r.origin;
            const float miss = glm::length(d - glm::dot(d, r.dir) * r.dir);
            EXPECT_LT(miss, 1e-5f);
        }
    }
}

TEST(DepthOfField, LensPointsStayInsideTheAperture) {
    const CameraModel disc(lens_camera(LensShape::Disc, FocusSurface::Sphere), 40, 20);
    const CameraModel window(lens_camera(LensShape::Window, FocusSurface::Plane), 40, 20);
    float widest_x = 0.0f, highest_y = 0.0f;
    for (int i = 0; i <= 16; ++i) {
        for (int j = 0; j <= 16; ++j) {
            const Vec2 l(std::min(0.9999f, i / 16.0f), std::min(0.9999f, j / 16.0f));
            const Vec3 o = disc.generate(20.0f, 10.0f, l).origin;
            EXPECT_EQ(o.z, 0.0f);
            EXPECT_LE(std::hypot(o.x, o.y), 0.2f + 1e-6f);
            const Vec3 w = window.generate(20.0f, 10.0f, l).origin;
            widest_x = std::max(widest_x, std::fabs(w.x));
            highest_y = std::max(highest_y, std::fabs(w.y));
        }
    }
    // The window lens has the image's 2:1 proportions, lens_radius high.
    EXPECT_NEAR(highest_y, 0.2f, 1e-3f);
    EXPECT_NEAR(widest_x, 0.4f, 1e-3f);
}

// A white (ambient-lit) sphere at the focal distance and one much farther, side by side.
Scene two_spheres(float lens_radius) {
    Scene s = testing::make_empty_scene(48, 24, Vec3(0.0f), Vec3(0.0f, 0.0f, 1.0f), 30.0f);
    s.background = Vec3(0.0f);
    s.ambient = Vec3(1.0f);
    Material white = testing::make_material("white", Vec3(0.0f));
    white.ambient = Vec3(1.0f);
    s.materials = {white};
    s.spheres.push_back(Sphere{DVec3(-0.55f, 0.0f, 4.0f), 0.3f, 0});
    s.spheres.push_back(Sphere{DVec3(2.2f, 0.0f, 16.0f), 1.2f, 0});
    s.camera.lens_radius = lens_radius;
    s.camera.focal_distance = 4.0f;
    s.camera.focus_surface = FocusSurface::Plane;
    return s;
}

RenderSettings naive(int spp) {
    RenderSettings r;
    r.adaptive_aa = false;
    r.aa_samples = spp;
    return r;
}

// Pixels strictly between background and sphere in columns [x0, x1): the edge's width.
int partial_pixels(const Image& img, int x0, int x1) {
    int n = 0;
    for (int y = 0; y < img.height; ++y) {
        for (int x = x0; x < x1; ++x) {
            const float v = img.pixels[static_cast<std::size_t>(y) * img.width + x].x;
            if (v > 0.03f && v < 0.97f) ++n;
        }
    }
    return n;
}

TEST(DepthOfField, FocalPlaneStaysSharpWhileTheFarSphereBlurs) {
    const RenderSettings settings = naive(16);
    const Image pin = testing::render(two_spheres(0.0f), settings, 2, 8).image;
    const Image lens = testing::render(two_spheres(0.15f), settings, 2, 8).image;
    const int near_pin = partial_pixels(pin, 0, 24), near_lens = partial_pixels(lens, 0, 24);
    const int far_pin = partial_pixels(pin, 24, 48), far_lens = partial_pixels(lens, 24, 48);
    EXPECT_LE(near_lens, near_pin + near_pin / 2 + 2);  // on the focal plane: as sharp
    EXPECT_GT(far_lens, 2 * far_pin);                   // far behind it: a wide soft edge
}

TEST(DepthOfField, VanishingLensConvergesToThePinholeImage) {
    const RenderSettings settings = naive(4);
    const Image pin = testing::render(two_spheres(0.0f), settings, 2, 8).image;
    double previous = 1e9;
    for (float r : {0.1f, 0.01f, 1e-4f}) {
        const Image lens = testing::render(two_spheres(r), settings, 2, 8).image;
        double err = 0.0;
        for (std::size_t i = 0; i < pin.pixels.size(); ++i) {
            err += std::fabs(lens.pixels[i].x - pin.pixels[i].x);
        }
        err /= static_cast<double>(pin.pixels.size());
        EXPECT_LT(err, previous);
        previous = err;
    }
    EXPECT_LT(previous, 1e-3);
}

TEST(DepthOfField, SameBitsForAnyThreadCountAndTileSize) {
    RenderSettings adaptive;
    adaptive.aa_samples = 4;
    for (const RenderSettings& settings : {adaptive, naive(4)}) {
        const Scene s = two_spheres(0.15f);
        const testing::Render one = testing::render(s, settings, 1, 24);
        const testing::Render two = testing::render(s, settings, 2, 3);
        EXPECT_TRUE(testing::bit_identical(one.image, two.image));
        EXPECT_EQ(one.refined, two.refined);
    }
}

// A corner on the blurred sphere's soft edge reports the lens's noise; one on the sharp
// sphere's flat inside reports none, and the lens costs corner_lens_samples rays per corner.
TEST(DepthOfField, CornersReportLensNoise) {
    const Scene s = two_spheres(0.15f);
    RenderSettings settings;
    const RenderContext context(s, settings);
    EXPECT_TRUE(context.plan().depth_of_field);
    EXPECT_EQ(context.plan().corner_lens_samples, AdaptiveSampler::corner_lens_samples(settings));
    const Image pin = testing::render(two_spheres(0.0f), naive(1), 1, 24).image;
    // Find the far sphere's left edge on the middle row of the pinhole image.
    int edge = 24;
    while (edge < 48 && pin.pixels[12 * 48 + edge].x < 0.5f) ++edge;
    ASSERT_LT(edge, 48);
    RayStats stats;
    const AdaptiveSampler::Corner soft = context.sampler().corner(edge, 12, stats);
    EXPECT_GT(max_component(soft.noise), 0.0f);
    EXPECT_EQ(stats.corner,
              static_cast<std::uint64_t>(AdaptiveSampler::corner_lens_samples(settings)));
    EXPECT_EQ(AdaptiveSampler::corner_lens_samples(settings),
              settings.corner_sample_factor * settings.aa_samples / 4);
    const AdaptiveSampler::Corner flat = context.sampler().corner(12, 12, stats);
    EXPECT_EQ(max_component(flat.noise), 0.0f);
}

// ---- readers ----

const std::string kCameraTail =
    " ZOOM 1 ASPECTRATIO 1 ANTIALIASING 0 RAYDEPTH 4 CENTER 0 0 0 VIEWDIR 0 0 1 UPDIR 0 1 0\n"
    "END_CAMERA\n";

Scene tachyon(const std::string& projection, std::vector<std::string>* warnings = nullptr) {
    SceneLoadOptions options;
    if (warnings) options.warn = [warnings](const std::string& w) { warnings->push_back(w); };
    return parse_scene_tachyon("BEGIN_SCENE\nRESOLUTION 200 100\nCAMERA PROJECTION " + projection +
                                   kCameraTail + "END_SCENE\n",
                               "t.dat", "", options);
}

std::string tachyon_error(const std::string& projection) {
    return testing::scene_error_of([&] { tachyon(projection); });
}

TEST(DepthOfField, VmdSpellingIsAnFNumberDiscFocusedAlongTheRay) {
    std::vector<std::string> warnings;
    const Scene s = tachyon("Perspective_DoF FocalDist 2.5 Aperture 8", &warnings);
    EXPECT_TRUE(warnings.empty());
    EXPECT_EQ(s.camera.projection, Projection::Perspective);
    EXPECT_FLOAT_EQ(s.camera.focal_distance, 2.5f);
    EXPECT_FLOAT_EQ(s.camera.lens_radius, 2.5f / (2.0f * 8.0f));
    EXPECT_EQ(s.camera.lens_shape, LensShape::Disc);
    EXPECT_EQ(s.camera.focus_surface, FocusSurface::Sphere);
    // Tachyon takes f-numbers below 0.01 as 0.01.
    const Scene wide = tachyon("PERSPECTIVE_DOF FOCALDIST 1 APERTURE 0", &warnings);
    EXPECT_FLOAT_EQ(wide.camera.lens_radius, 50.0f);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("below 0.01 is taken as 0.01"), std::string::npos);
}

TEST(DepthOfField, TachyonSpellingIsAWindowLensFocusedOnTheImagePlane) {
    std::vector<std::string> warnings;
    const Scene s = tachyon("PERSPECTIVE_DOF FOCALLENGTH 1 APERTURE 0.1", &warnings);
    EXPECT_TRUE(warnings.empty());
    EXPECT_FLOAT_EQ(s.camera.focal_distance, 1.0f);
    // Half of APERTURE times the window's height (ZOOM 1: 1).
    EXPECT_FLOAT_EQ(s.camera.lens_radius, 0.05f);
    EXPECT_EQ(s.camera.lens_shape, LensShape::Window);
    EXPECT_EQ(s.camera.focus_surface, FocusSurface::Plane);
    // Tachyon 0.99 resets the focal length to 1: read, said, and not honoured.
    const Scene f = tachyon("PERSPECTIVE_DOF FOCALLENGTH 3 APERTURE 0.1", &warnings);
    EXPECT_FLOAT_EQ(f.camera.focal_distance, 1.0f);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("t.dat:3:47: warning: FOCALLENGTH"), std::string::npos);
    // Aperture 0 is a pinhole, as in Tachyon 0.99.
    EXPECT_FALSE(tachyon("PERSPECTIVE_DOF FOCALLENGTH 1 APERTURE 0").camera.has_lens());
}

struct BadDof {
    const char* projection;
    const char* error;
};

// FOCALDIST and APERTURE outside their ranges are clamped with a warning
// (tests/tachyon_accepted/dof_*.dat); only a misspelt lens is an error.
TEST(DepthOfField, BadTachyonLensesGiveOneLine) {
    const BadDof cases[] = {
        {"PERSPECTIVE_DOF FOCUS 2 APERTURE 8",
         "t.dat:3:35: expected FOCALDIST or FOCALLENGTH after PERSPECTIVE_DOF, got 'FOCUS'"},
        {"PERSPECTIVE_DOF FOCALDIST 2 ZOOM 1",
         "t.dat:3:47: expected APERTURE in CAMERA, got 'ZOOM'"},
    };
    for (const BadDof& c : cases) EXPECT_EQ(tachyon_error(c.projection), c.error) << c.projection;
}

const std::string kJsonHead = R"({"image": {"width": 8, "height": 8}, "camera": {)";

TEST(DepthOfField, JsonCameraKeys) {
    const Scene none = testing::parse(kJsonHead + "}}");
    EXPECT_FALSE(none.camera.has_lens());
    EXPECT_EQ(none.camera.focal_distance, 1.0f);
    EXPECT_EQ(none.camera.lens_shape, LensShape::Disc);
    EXPECT_EQ(none.camera.focus_surface, FocusSurface::Sphere);
    const Scene s = testing::parse(kJsonHead + R"("lens_radius": 0.25, "focal_distance": 6,
        "lens_shape": "window", "focus_surface": "plane"}})");
    EXPECT_FLOAT_EQ(s.camera.lens_radius, 0.25f);
    EXPECT_FLOAT_EQ(s.camera.focal_distance, 6.0f);
    EXPECT_EQ(s.camera.lens_shape, LensShape::Window);
    EXPECT_EQ(s.camera.focus_surface, FocusSurface::Plane);
}

TEST(DepthOfField, BadJsonLensesGiveOneLine) {
    const BadDof cases[] = {
        {R"("lens_radius": -0.1)",
         "scene.json: camera.lens_radius: must be in [0, 1e+17], got -0.1"},
        {R"("focal_distance": 0)",
         "scene.json: camera.focal_distance: must be in (0, 1e+17], got 0"},
        {R"("lens_shape": "hexagon")",
         "scene.json: camera.lens_shape: unknown lens_shape \"hexagon\" (expected one of: disc, "
         "window)"},
        {R"("focus_surface": 1)",
         "scene.json: camera.focus_surface: expected a string, got number"},
    };
    for (const BadDof& c : cases) {
        EXPECT_EQ(parse_error(kJsonHead + c.projection + "}}"), c.error) << c.projection;
    }
}

}  // namespace
}  // namespace fastrt
