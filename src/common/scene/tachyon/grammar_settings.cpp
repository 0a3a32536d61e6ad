// The blocks that set up the scene rather than add geometry: RESOLUTION, CAMERA, the lights,
// BACKGROUND and BACKGROUND_GRADIENT, FOG, SHADER_MODE and SKY_LIGHT.
#include <algorithm>
#include <array>
#include <initializer_list>
#include <optional>
#include <string>

#include "common/scene/coordinate_limits.h"
#include "common/scene/radiometric_limits.h"
#include "common/scene/scene_limits.h"
#include "common/scene/tachyon/grammar.h"

namespace fastrt::tachyon {

namespace {

constexpr int kMaxSamples = 1024;
constexpr int kMaxTraceDepth = 64;

// PERSPECTIVE_DOF's lens, in either spelling (scene_builder.h, DofSpelling).
void read_dof(TokenCursor& in, CameraKeywords& camera) {
    const TachyonToken t = in.need("FOCALDIST or FOCALLENGTH after PERSPECTIVE_DOF");
    if (keyword_is(t.text, "FOCALDIST")) {
        camera.dof = DofSpelling::FocalDist;
        // Nearer than this the lens and focus points are one float apart.
        camera.focal = in.number("FOCALDIST", Bounds::closed(1e-6, kMaxCoordinate));
    } else if (keyword_is(t.text, "FOCALLENGTH")) {
        camera.dof = DofSpelling::FocalLength;
        camera.focal = in.number("FOCALLENGTH");
        if (camera.focal != 1.0f) {
            in.warn_once(in.last_offset(), "FOCALLENGTH",
                         "FOCALLENGTH is read as Tachyon 0.99 reads it: its camera setup resets it "
                         "to 1, so the focal plane is the image plane at distance 1 (FOCALDIST "
                         "sets a focal distance)");
        }
    } else {
        in.fail(t.offset, "expected FOCALDIST or FOCALLENGTH after PERSPECTIVE_DOF, got '" +
                              shown(t.text) + "'");
    }
    in.expect("APERTURE", "CAMERA");
    camera.aperture = in.number("APERTURE", Bounds::closed(0.0, kMaxCoordinate));
    if (camera.dof == DofSpelling::FocalDist && camera.aperture < 0.01f) {
        in.warn(in.last_offset(),
                "APERTURE (an f-number) below 0.01 is taken as 0.01, as "
                "Tachyon does");
    }
}

// PROJECTION's argument.
Projection read_projection(TokenCursor& in, CameraKeywords& camera) {
    const TachyonToken p = in.need("a projection after PROJECTION");
    camera.dof = DofSpelling::None;
    if (keyword_is(p.text, "PERSPECTIVE")) return Projection::Perspective;
    if (keyword_is(p.text, "ORTHOGRAPHIC")) return Projection::Orthographic;
    if (keyword_is(p.text, "PERSPECTIVE_DOF")) {
        read_dof(in, camera);
        return Projection::Perspective;
    }
    if (keyword_is(p.text, "FISHEYE")) return Projection::Fisheye;
    in.fail(p.offset, "unknown projection '" + shown(p.text) +
                          "' (PERSPECTIVE, ORTHOGRAPHIC, PERSPECTIVE_DOF, FISHEYE)");
}

// FRUSTUM left right bottom top.
std::array<float, 4> read_frustum(TokenCursor& in) {
    const float l = in.number("FRUSTUM", coordinate_bounds());
    const std::size_t at = in.last_offset();
    const float r = in.number("FRUSTUM", coordinate_bounds());
    const float b = in.number("FRUSTUM", coordinate_bounds());
    const float t = in.number("FRUSTUM", coordinate_bounds());
    if (!(l < r) || !(b < t)) {
        in.fail(at, "FRUSTUM needs left < right and bottom < top, got " + format_float(l) + " " +
                        format_float(r) + " " + format_float(b) + " " + format_float(t));
    }
    return {l, r, b, t};
}

// ATTENUATION CONSTANT c LINEAR l QUADRATIC q, already past ATTENUATION.
Vec3 read_attenuation(TokenCursor& in, const char* object) {
    in.expect("CONSTANT", object);
    const float c = in.number("CONSTANT", Bounds::at_least(0));
    const std::size_t at = in.last_offset();
    in.expect("LINEAR", object);
    const float l = in.number("LINEAR", Bounds::at_least(0));
    in.expect("QUADRATIC", object);
    const float q = in.number("QUADRATIC", Bounds::at_least(0));
    if (c == 0.0f && l == 0.0f && q == 0.0f) in.fail(at, "ATTENUATION must not be all zero");
    return Vec3(c, l, q);
}

// A non-zero DIRECTION (Tachyon's DIRECTION is the way the light travels).
Vec3 read_direction(TokenCursor& in, const char* object) {
    in.expect("DIRECTION", object);
    const Vec3 d = in.vec3("DIRECTION");
    if (is_zero(d)) in.fail(in.last_offset(), "DIRECTION must be non-zero");
    return d;
}

// FALLOFF_START s FALLOFF_END e, in degrees.
void read_falloff(TokenCursor& in, SpotKeywords& spot) {
    in.expect("FALLOFF_START", "SPOTLIGHT");
    spot.falloff_start_deg = in.number("FALLOFF_START", Bounds::closed(0, 180));
    in.expect("FALLOFF_END", "SPOTLIGHT");
    spot.falloff_end_deg = in.number("FALLOFF_END", Bounds::closed(0, 180));
    if (spot.falloff_start_deg > spot.falloff_end_deg) {
        in.fail(in.last_offset(), "FALLOFF_END must be >= FALLOFF_START, got " +
                                      format_float(spot.falloff_end_deg) + " < " +
                                      format_float(spot.falloff_start_deg));
    }
}

// Direct light sums over the lights at every shading point: their number is bounded
// (radiometric_limits.h). Reported at the light's COLOR.
void check_light_count(Reader& r, const char* object) {
    if (r.builder.scene().lights.size() >= kMaxLights) {
        r.in->fail(r.in->last_offset(), std::string(object) + ": too many lights (max " +
                                            std::to_string(kMaxLights) + ")");
    }
}

// CENTER c RAD r [spot's DIRECTION and FALLOFF] [ATTENUATION ...] COLOR r g b.
void read_light_block(Reader& r, bool spot) {
    TokenCursor& in = *r.in;
    const char* object = spot ? "SPOTLIGHT" : "LIGHT";
    LightKeywords light;
    light.center = in.keyword_point("CENTER", object);
    in.expect("RAD", object);
    // A negative RAD is accepted by Tachyon (it only sizes the light's sphere): its magnitude.
    light.radius = in.number("RAD", coordinate_bounds());
    if (light.radius < 0.0f) {
        in.warn_once(in.last_offset(), "negative light RAD",
                     std::string(object) + " RAD " + format_float(light.radius) +
                         " is negative: its magnitude is used");
        light.radius = -light.radius;
    }
    if (spot) {
        light.spot.emplace();
        light.spot->direction = read_direction(in, object);
        read_falloff(in, *light.spot);
    }
    TachyonToken t = in.need("COLOR or ATTENUATION", std::string(" in ") + object);
    if (keyword_is(t.text, "ATTENUATION")) {
        light.attenuation = read_attenuation(in, object);
        t = in.need("COLOR", std::string(" in ") + object);
    }
    if (!keyword_is(t.text, "COLOR")) {
        in.fail(t.offset, std::string("expected COLOR or ATTENUATION in ") + object + ", got '" +
                              shown(t.text) + "'");
    }
    light.colour = in.colour("COLOR", kMaxRadiance);
    check_light_count(r, object);
    r.builder.light(light);
}

// One of `names` (upper case), as its index. `expected` says what may come, for the error;
// `at_end` the same at the end of the input.
std::size_t read_choice(TokenCursor& in, std::initializer_list<const char*> names,
                        const std::string& expected, const std::string& at_end) {
    const TachyonToken t = in.need(at_end);
    std::size_t i = 0;
    for (const char* name : names) {
        if (keyword_is(t.text, name)) return i;
        ++i;
    }
    in.fail(t.offset, "expected " + expected + ", got '" + shown(t.text) + "'");
}

std::size_t read_choice(TokenCursor& in, std::initializer_list<const char*> names,
                        const std::string& expected) {
    return read_choice(in, names, expected, expected);
}

}  // namespace

void read_resolution(Reader& r) {
    TokenCursor& in = *r.in;
    const auto w = in.integer("RESOLUTION", 1, kMaxImageSide);
    const std::size_t at = in.last_offset();
    const auto h = in.integer("RESOLUTION", 1, kMaxImageSide);
    if (w * h > kMaxImagePixels) {
        in.fail(at, "RESOLUTION " + image_area_violation(w, h));
    }
    r.builder.scene().width = static_cast<int>(w);
    r.builder.scene().height = static_cast<int>(h);
}

// The image-plane window is 65536 / ASPECTRATIO / ZOOM wide at most: with both at least 1e-6
// it stays within the coordinate range (coordinate_limits.h), and its rays finite.
const Bounds kWindowFactor = Bounds::at_least(1e-6);

// Keywords in any order until END_CAMERA; the camera itself is built after END_SCENE.
void read_camera(Reader& r) {
    TokenCursor& in = *r.in;
    CameraKeywords& camera = r.camera;
    RenderSettings& settings = r.builder.scene().settings;
    while (true) {
        const TachyonToken t = in.need("END_CAMERA");
        if (keyword_is(t.text, "END_CAMERA")) return;
        if (keyword_is(t.text, "PROJECTION")) {
            camera.projection = read_projection(in, camera);
        } else if (keyword_is(t.text, "ZOOM")) {
            camera.zoom = in.number("ZOOM", kWindowFactor);
        } else if (keyword_is(t.text, "ASPECTRATIO")) {
            camera.aspect = in.number("ASPECTRATIO", kWindowFactor);
        } else if (keyword_is(t.text, "ANTIALIASING")) {
            // Tachyon takes any count; fastrt samples at most kMaxSamples per pixel.
            const long long n = in.integer("ANTIALIASING", -(1LL << 31), 1LL << 31);
            if (n > kMaxSamples - 1) {
                in.warn_once(in.last_offset(), "ANTIALIASING",
                             "ANTIALIASING " + std::to_string(n) + " is more than fastrt takes: " +
                                 std::to_string(kMaxSamples) + " samples per pixel are used");
            }
            settings.aa_samples =
                static_cast<int>(std::clamp<long long>(n, 0, kMaxSamples - 1)) + 1;
            // ANTIALIASING 0 asks for no antialiasing: one ray through each pixel's centre, as
            // Tachyon draws it. Where the file asks for samples, the adaptive sampler spends them.
            settings.adaptive_aa = n > 0;
        } else if (keyword_is(t.text, "RAYDEPTH")) {
            // Tachyon takes any depth (0 and 1 both mean no secondary ray); fastrt traces at
            // most kMaxTraceDepth bounces, and paths also stop once their weight is negligible.
            const long long d = in.integer("RAYDEPTH", -(1LL << 31), 1LL << 31);
            if (d > kMaxTraceDepth + 1) {
                in.warn_once(in.last_offset(), "RAYDEPTH",
                             "RAYDEPTH " + std::to_string(d) + " is deeper than fastrt traces: " +
                                 std::to_string(kMaxTraceDepth + 1) + " is used");
            }
            settings.max_depth =
                static_cast<int>(std::clamp<long long>(d, 1, kMaxTraceDepth + 1)) - 1;
        } else if (keyword_is(t.text, "CENTER")) {
            camera.center = in.point("CENTER");
        } else if (keyword_is(t.text, "VIEWDIR")) {
            camera.view = in.vec3("VIEWDIR");
            r.view_offset = in.last_offset();
        } else if (keyword_is(t.text, "UPDIR")) {
            camera.up = in.vec3("UPDIR");
            r.up_offset = in.last_offset();
        } else if (keyword_is(t.text, "FRUSTUM")) {
            camera.frustum = read_frustum(in);
        } else {
            in.fail(t.offset, "unknown keyword '" + shown(t.text) + "' in CAMERA");
        }
    }
}

// The coordinate axis most nearly perpendicular to `view` (non-zero), made perpendicular.
Vec3 perpendicular_up(Vec3 view) {
    const Vec3 v = glm::normalize(view);
    const Vec3 a = glm::abs(v);
    const Vec3 axis = a.y <= a.x && a.y <= a.z ? Vec3(0, 1, 0)
                      : a.z <= a.x             ? Vec3(0, 0, 1)
                                               : Vec3(1, 0, 0);
    return axis - glm::dot(axis, v) * v;
}

// Tachyon renders a camera without a direction or an up too (every ray then leaves alike); we
// substitute one, with a warning, rather than draw that. Only a CENTER too far out for single
// precision to step along VIEWDIR is an error.
void finish_camera(Reader& r) {
    for (;;) {
        const CameraFault fault = r.builder.camera(r.camera);
        if (fault == CameraFault::None) return;
        const bool about_up =
            fault == CameraFault::UpZero || fault == CameraFault::UpParallelToView;
        const std::size_t at = (about_up ? r.up_offset : r.view_offset).value_or(0);
        if (fault == CameraFault::CenterTooLarge) r.in->fail(at, camera_fault_message(fault));
        if (fault == CameraFault::ViewZero) {
            r.camera.view = Vec3(0.0f, 0.0f, 1.0f);
            r.in->warn(at, std::string(camera_fault_message(fault)) + ": 0 0 1 is used");
            continue;
        }
        r.camera.up = perpendicular_up(r.camera.view);
        r.in->warn(at, std::string(camera_fault_message(fault)) + ": " +
                           format_float(r.camera.up.x) + " " + format_float(r.camera.up.y) + " " +
                           format_float(r.camera.up.z) + " is used");
    }
}

void read_light(Reader& r) {
    read_light_block(r, false);
}

void read_spotlight(Reader& r) {
    read_light_block(r, true);
}

void read_directional_light(Reader& r) {
    TokenCursor& in = *r.in;
    const Vec3 direction = read_direction(in, "DIRECTIONAL_LIGHT");
    in.expect("COLOR", "DIRECTIONAL_LIGHT");
    const Vec3 colour = in.colour("COLOR", kMaxRadiance);
    check_light_count(r, "DIRECTIONAL_LIGHT");
    r.builder.directional_light(direction, colour);
}

void read_background(Reader& r) {
    r.builder.scene().background = r.in->colour("BACKGROUND", kMaxRadiance);
}

void read_background_gradient(Reader& r) {
    static constexpr const char* kIn = "BACKGROUND_GRADIENT";
    TokenCursor& in = *r.in;
    BackgroundGradient& g = r.builder.scene().background_gradient;
    const std::size_t mode = read_choice(in, {"SKY_SPHERE", "SKY_ORTHO_PLANE"},
                                         "SKY_SPHERE or SKY_ORTHO_PLANE after BACKGROUND_GRADIENT",
                                         "SKY_SPHERE or SKY_ORTHO_PLANE");
    g.mode = mode == 0 ? BackgroundMode::SkySphere : BackgroundMode::SkyOrthoPlane;
    g.up = in.keyword_vec3("UPDIR", kIn);
    if (is_zero(g.up)) in.fail(in.last_offset(), "BACKGROUND_GRADIENT UPDIR must be non-zero");
    in.expect("TOPVAL", kIn);
    // Values of dot(point, UPDIR) for SKY_ORTHO_PLANE: as precise as a position.
    g.top_value = in.coordinate("TOPVAL");
    in.expect("BOTTOMVAL", kIn);
    g.bottom_value = in.coordinate("BOTTOMVAL");
    if (g.top_value == g.bottom_value) {
        in.fail(in.last_offset(),
                "BOTTOMVAL must differ from TOPVAL, both are " + format_number(g.top_value));
    }
    in.expect("TOPCOLOR", kIn);
    g.top_color = in.colour("TOPCOLOR", kMaxRadiance);
    in.expect("BOTTOMCOLOR", kIn);
    g.bottom_color = in.colour("BOTTOMCOLOR", kMaxRadiance);
}

// FOG LINEAR|EXP|EXP2|OFF START s END e DENSITY d COLOR r g b; SHADER_MODE's FOG_VMD, which
// may come first, makes it planar.
void read_fog(Reader& r) {
    static constexpr const char* kIn = "FOG";
    static constexpr FogMode kModes[] = {FogMode::Linear, FogMode::Exp, FogMode::Exp2,
                                         FogMode::None};
    TokenCursor& in = *r.in;
    Fog& fog = r.builder.scene().fog;
    const bool planar = fog.planar;
    fog.mode = kModes[read_choice(in, {"LINEAR", "EXP", "EXP2", "OFF"},
                                  "LINEAR, EXP, EXP2 or OFF after FOG")];
    in.expect("START", kIn);
    fog.start = in.number("START");
    in.expect("END", kIn);
    fog.end = in.number("END");
    if (fog.mode == FogMode::Linear && !(fog.end != fog.start)) {
        in.fail(in.last_offset(),
                "FOG LINEAR needs END != START, both are " + format_float(fog.start));
    }
    in.expect("DENSITY", kIn);
    fog.density = in.number("DENSITY", Bounds::at_least(0));
    in.expect("COLOR", kIn);
    fog.color = in.colour("COLOR", kMaxRadiance);
    fog.planar = planar;
}

// SHADER_MODE FULL|MEDIUM|LOW|LOWEST, then keywords until END_SHADER_MODE.
void read_shader_mode(Reader& r) {
    static constexpr const char* kIn = "SHADER_MODE";
    TokenCursor& in = *r.in;
    Scene& scene = r.builder.scene();
    static constexpr ShadingQuality kQualities[] = {ShadingQuality::Full, ShadingQuality::Medium,
                                                    ShadingQuality::Low, ShadingQuality::Lowest};
    ShaderMode& mode = scene.shader_mode;
    mode.quality = kQualities[read_choice(in, {"FULL", "MEDIUM", "LOW", "LOWEST"},
                                          "FULL, MEDIUM, LOW or LOWEST after SHADER_MODE")];
    while (true) {
        const TachyonToken t = in.need("END_SHADER_MODE");
        if (keyword_is(t.text, "END_SHADER_MODE")) return;
        if (keyword_is(t.text, "SHADOW_FILTER_ON") || keyword_is(t.text, "SHADOW_FILTER_OFF")) {
            scene.shader_mode.shadow_filter = keyword_is(t.text, "SHADOW_FILTER_ON");
            continue;
        }
        // As Tachyon's parser: TRANS_ORIG resets the mode, the others add their flag to it.
        if (keyword_is(t.text, "TRANS_ORIG")) {
            mode.transparency = TransparencyModel::Orig;
            mode.raster3d = false;
        } else if (keyword_is(t.text, "TRANS_VMD")) {
            mode.transparency = TransparencyModel::Vmd;
        } else if (keyword_is(t.text, "TRANS_RASTER3D")) {
            mode.raster3d = true;
        } else if (keyword_is(t.text, "TRANS_MAX_SURFACES")) {
            mode.max_transparent_surfaces =
                static_cast<int>(in.clamped_integer("TRANS_MAX_SURFACES", 0, 1LL << 30));
        } else if (keyword_is(t.text, "FOG_VMD")) {
            scene.fog.planar = true;
        } else if (keyword_is(t.text, "AMBIENT_OCCLUSION")) {
            AmbientOcclusion& ao = scene.ambient_occlusion;
            in.expect("AMBIENT_COLOR", "AMBIENT_OCCLUSION");
            ao.color = in.colour("AMBIENT_COLOR", kMaxRadiance);
            in.expect("RESCALE_DIRECT", "AMBIENT_OCCLUSION");
            ao.rescale_direct = in.number("RESCALE_DIRECT", Bounds::closed(0, kMaxRescaleDirect));
            in.expect("SAMPLES", "AMBIENT_OCCLUSION");
            ao.samples = static_cast<int>(in.integer("SAMPLES", 0, kMaxSamples));
        } else {
            in.fail(t.offset, "unknown keyword '" + shown(t.text) + "' in " + kIn);
        }
    }
}

// SKY_LIGHT is Tachyon's other spelling of ambient occlusion.
void read_sky_light(Reader& r) {
    TokenCursor& in = *r.in;
    AmbientOcclusion& ao = r.builder.scene().ambient_occlusion;
    in.expect("NUMSAMPLES", "SKY_LIGHT");
    ao.samples = static_cast<int>(in.integer("NUMSAMPLES", 0, kMaxSamples));
    in.expect("COLOR", "SKY_LIGHT");
    ao.color = in.colour("COLOR", kMaxRadiance);
}

}  // namespace fastrt::tachyon
