// The JSON scene format (docs/scene-format.md). Each block has one reader that checks its keys,
// reads its fields through JsonCursor (which supplies the path for errors) and fills the Scene;
// the objects' readers are in json_objects.cpp.
#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include "common/base/message_text.h"
#include "common/scene/coordinate_limits.h"
#include "common/scene/json_scene_parts.h"
#include "common/scene/quality_presets.h"
#include "common/scene/radiometric_limits.h"
#include "common/scene/scene_limits.h"
#include "common/scene/scene_loader.h"

namespace fastrt {
namespace json_scene {

std::string cannot_open_message(const std::string& file, const std::string& path,
                                const std::string& reason) {
    std::string text = "cannot open " + quote_text(file, kMaxQuotedPathChars);
    if (path != file) text += " at " + quote_text(path, kMaxQuotedPathChars);
    return text + " (" + reason + ")";
}

// ---- small value readers shared by the blocks ----

Vec3 read_color(const JsonCursor& c, double max) {
    return c.vec3(Bounds::closed(0, max));
}

Vec3 read_color_or_grey(const JsonCursor& c, double max) {
    if (c.is_number()) return Vec3(static_cast<float>(c.number(Bounds::closed(0, max))));
    return read_color(c, max);
}

DVec3 read_point(const JsonCursor& c) {
    return c.dvec3(coordinate_bounds());
}

float read_size(const JsonCursor& c) {
    return read_float(c, size_bounds());
}

float read_float(const JsonCursor& c, const Bounds& bounds) {
    return static_cast<float>(c.number(bounds));
}

int read_int(const JsonCursor& c, int lo, int hi) {
    return static_cast<int>(c.integer(Bounds::closed(lo, hi)));
}

Vec3 read_nonzero_vec3(const JsonCursor& c) {
    const Vec3 v = c.vec3(coordinate_bounds());
    if (v == Vec3(0.0f)) c.fail("must be non-zero, got " + format_vec3(v));
    return v;
}

Vec3 read_direction(const JsonCursor& c) {
    const glm::dvec3 v(read_nonzero_vec3(c));
    return Vec3(v / glm::length(v));
}

bool parallel(DVec3 a, DVec3 b) {
    const glm::dvec3 u = glm::normalize(a);
    const glm::dvec3 v = glm::normalize(b);
    return glm::length(glm::cross(u, v)) < 1e-6;
}

std::size_t read_enum(const JsonCursor& c, std::string_view what,
                      const std::vector<std::string>& names) {
    const std::string name = c.string();
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) c.fail(unknown_name_message(what, name, names));
    return static_cast<std::size_t>(it - names.begin());
}

// ---- image, camera, sampling ----

int read_image_side(const JsonCursor& c) {
    return static_cast<int>(c.integer(image_side_bounds()));
}

void read_image(const JsonCursor& c, Scene& scene) {
    c.check_keys({"width", "height"});
    if (auto w = c.find("width")) scene.width = read_image_side(*w);
    if (auto h = c.find("height")) scene.height = read_image_side(*h);
    const std::int64_t pixels = std::int64_t{scene.width} * scene.height;
    if (pixels > kMaxImagePixels) c.fail(image_area_violation(scene.width, scene.height));
}

// [left, right, bottom, top] with left < right and bottom < top.
void read_frustum(const JsonCursor& c, Camera& camera) {
    const std::vector<JsonCursor> e = c.elements();
    if (e.size() != 4) {
        c.fail("expected an array of 4 numbers [left, right, bottom, top], got " +
               std::to_string(e.size()) + " elements");
    }
    camera.use_frustum = true;
    // An image-plane window: at distance 1 (perspective) or in world units (orthographic).
    camera.frustum_left = read_float(e[0], coordinate_bounds());
    camera.frustum_right = read_float(e[1], coordinate_bounds());
    camera.frustum_bottom = read_float(e[2], coordinate_bounds());
    camera.frustum_top = read_float(e[3], coordinate_bounds());
    if (!(camera.frustum_left < camera.frustum_right)) {
        e[1].fail("right must be > left (" + format_number(camera.frustum_left) + "), got " +
                  format_number(camera.frustum_right));
    }
    if (!(camera.frustum_bottom < camera.frustum_top)) {
        e[3].fail("top must be > bottom (" + format_number(camera.frustum_bottom) + "), got " +
                  format_number(camera.frustum_top));
    }
}

Camera read_camera(const JsonCursor& c) {
    c.check_keys({"position", "look_at", "up", "fov_deg", "projection", "frustum", "lens_radius",
                  "focal_distance", "lens_shape", "focus_surface"});
    Camera camera;
    if (auto p = c.find("position")) camera.position = read_point(*p);
    if (auto l = c.find("look_at")) camera.look_at = read_point(*l);
    const std::optional<JsonCursor> up = c.find("up");
    if (up) camera.up = read_nonzero_vec3(*up);
    if (auto f = c.find("fov_deg")) camera.fov_deg = read_float(*f, Bounds::open(0, 180));
    if (auto p = c.find("projection")) {
        camera.projection = static_cast<Projection>(
            read_enum(*p, "projection", {"perspective", "orthographic", "fisheye"}));
    }
    if (auto f = c.find("frustum")) read_frustum(*f, camera);
    if (auto r = c.find("lens_radius")) {
        camera.lens_radius = read_float(*r, size_bounds());
        // Tachyon's fisheye has no depth of field, and a lens behind a wide angle has no focus.
        if (camera.lens_radius > 0.0f && camera.projection == Projection::Fisheye) {
            r->fail("a fisheye camera has no lens: lens_radius must be 0, got " +
                    format_float(camera.lens_radius));
        }
    }
    if (auto f = c.find("focal_distance")) {
        camera.focal_distance = read_float(*f, Bounds{0.0, kMaxCoordinate, true, false});
    }
    if (auto s = c.find("lens_shape")) {
        camera.lens_shape = static_cast<LensShape>(read_enum(*s, "lens_shape", {"disc", "window"}));
    }
    if (auto s = c.find("focus_surface")) {
        camera.focus_surface =
            static_cast<FocusSurface>(read_enum(*s, "focus_surface", {"sphere", "plane"}));
    }

    const DVec3 view = camera.look_at - camera.position;
    if (view == DVec3(0.0)) {
        c.fail("position and look_at must differ, both are " + format_vec3(camera.position));
    }
    if (parallel(DVec3(camera.up), view)) {
        if (up) up->fail("must not be parallel to the view direction");
        c.fail("the default up " + format_vec3(camera.up) +
               " is parallel to the view direction; set \"up\"");
    }
    return camera;
}

void read_setting(const JsonCursor& c, const SettingField<bool>& f, RenderSettings& s) {
    s.*f.member = c.boolean();
}
void read_setting(const JsonCursor& c, const SettingField<int>& f, RenderSettings& s) {
    s.*f.member = static_cast<int>(c.integer(f.bounds()));
    if (!f.accepts(s.*f.member)) {
        c.fail("must be " + f.range_text() + ", got " + std::to_string(s.*f.member));
    }
}
void read_setting(const JsonCursor& c, const SettingField<float>& f, RenderSettings& s) {
    s.*f.member = read_float(c, f.bounds());
}
void read_setting(const JsonCursor& c, const SettingField<std::uint64_t>& f, RenderSettings& s) {
    s.*f.member = c.unsigned_integer();
}

RenderSettings read_sampling(const JsonCursor& c) {
    std::vector<std::string> keys{"mode", "quality"};
    for_each_setting([&](const auto& f) { keys.push_back(f.key); });
    c.check_keys(keys);
    RenderSettings s;
    if (auto m = c.find("mode")) {
        s.adaptive_aa = s.adaptive_shadows =
            read_enum(*m, "sampling mode", {"adaptive", "naive"}) == 0;
    }
    // The preset first, wherever it stands in the block: the block's own keys override it.
    if (auto q = c.find("quality")) {
        std::vector<std::string> names;
        for (const QualityPreset& p : kQualityPresets) names.push_back(p.name);
        apply_quality_preset(s, read_enum(*q, "quality preset", names));
    }
    for_each_setting([&](const auto& f) {
        if (auto v = c.find(f.key)) read_setting(*v, f, s);
    });
    return s;
}

// ---- clip groups ----

// {"normal": [a, b, c], "distance": d}: removes the points with a x + b y + c z > d.
ClipPlane read_clip_plane(const JsonCursor& c) {
    c.check_keys({"normal", "distance"});
    ClipPlane plane;
    plane.normal = read_nonzero_vec3(c.require("normal"));
    plane.distance = c.require("distance").number(coordinate_bounds());
    return plane;
}

// "clip_groups": [{"planes": [plane, ...]}, ...]; materials name a group by its index.
std::vector<ClipGroup> read_clip_groups(const JsonCursor& c) {
    std::vector<ClipGroup> groups;
    for (const JsonCursor& g : c.elements()) {
        g.check_keys({"planes"});
        const JsonCursor planes = g.require("planes");
        const std::vector<JsonCursor> list = planes.elements();
        if (list.empty() || list.size() > static_cast<std::size_t>(kMaxClipPlanes)) {
            planes.fail("must hold 1 to " + std::to_string(kMaxClipPlanes) + " planes, got " +
                        std::to_string(list.size()));
        }
        ClipGroup group;
        for (const JsonCursor& p : list) group.planes.push_back(read_clip_plane(p));
        groups.push_back(std::move(group));
    }
    return groups;
}

// ---- materials ----

Material read_material(const JsonCursor& c, const std::string& name, const NameIndex& textures,
                       std::size_t clip_groups) {
    c.check_keys({"diffuse", "ambient", "specular", "light_tints_highlight", "shininess", "reflect",
                  "transmit", "ior", "flat_color", "outline", "outline_width", "raster3d",
                  "texture", "clip_group", "emission"});
    Material m;
    m.name = name;
    if (auto d = c.find("diffuse")) m.diffuse = read_color(*d, kMaxReflectance);
    m.ambient = m.diffuse;
    if (auto a = c.find("ambient")) m.ambient = read_color(*a, kMaxReflectance);
    if (auto s = c.find("specular")) m.specular = read_color_or_grey(*s, kMaxReflectance);
    if (auto t = c.find("light_tints_highlight")) m.light_tints_highlight = t->boolean();
    if (auto s = c.find("shininess")) m.shininess = read_float(*s, Bounds::greater_than(0));
    if (auto r = c.find("reflect")) m.reflect = read_float(*r, Bounds::closed(0, 1));
    if (auto t = c.find("transmit")) m.transmit = read_float(*t, Bounds::closed(0, 1));
    if (auto i = c.find("ior")) m.ior = read_float(*i, Bounds::greater_than(0));
    m.flat_color = m.diffuse;
    if (auto f = c.find("flat_color")) m.flat_color = read_color(*f, kMaxReflectance);
    if (auto o = c.find("outline")) m.outline = read_float(*o, Bounds::closed(0, kMaxOutline));
    if (auto w = c.find("outline_width")) m.outline_width = read_float(*w, Bounds::closed(0, 1));
    if (auto r = c.find("raster3d")) m.raster3d = r->boolean();
    if (auto e = c.find("emission")) m.emission = read_color_or_grey(*e, kMaxRadiance);
    if (auto t = c.find("texture")) m.texture = read_texture_ref(*t, textures);
    if (auto g = c.find("clip_group")) {
        if (clip_groups == 0) g->fail("names a clip group, but the scene has no \"clip_groups\"");
        m.clip_group = static_cast<std::uint32_t>(
            read_int(*g, 0, static_cast<int>(std::min<std::size_t>(clip_groups, 1u << 30)) - 1));
    }
    return m;
}

// Material 0 is the built-in "default"; a user material of that name replaces it, and the
// others follow in file order.
std::vector<Material> read_materials(const std::optional<JsonCursor>& c, const NameIndex& textures,
                                     std::size_t clip_groups) {
    std::vector<Material> materials(1);
    materials[0].name = "default";
    if (!c) return materials;
    for (const auto& [name, definition] : c->members()) {
        definition.expect_object();
        Material m = read_material(definition, name, textures, clip_groups);
        if (name == "default") {
            materials[0] = std::move(m);
        } else {
            materials.push_back(std::move(m));
        }
    }
    return materials;
}

MaterialNames::MaterialNames(const std::vector<Material>& list) : materials(list) {
    index.reserve(list.size());
    for (std::size_t i = 0; i < list.size(); ++i) {
        index.emplace(list[i].name, static_cast<std::uint32_t>(i));
    }
}

std::uint32_t read_material_ref(const JsonCursor& object, const MaterialNames& materials) {
    const std::optional<JsonCursor> c = object.find("material");
    if (!c) return 0;
    const std::string name = c->string();
    const auto it = materials.index.find(name);
    if (it != materials.index.end()) return it->second;
    std::vector<std::string> names;
    for (const Material& m : materials.materials) names.push_back(m.name);
    c->fail(unknown_name_message("material", name, names));
}

// ---- lights ----

// "attenuation": [constant, linear, quadratic], each >= 0 and not all 0.
Vec3 read_attenuation(const JsonCursor& c) {
    const Vec3 k = c.vec3(Bounds::at_least(0));
    if (k == Vec3(0.0f)) c.fail("must not be all zero (the light would be infinite)");
    return k;
}

// "spot": {"falloff_start": deg, "falloff_end": deg}, aimed along the light's "direction".
void read_spot(const JsonCursor& light_cursor, const JsonCursor& c, Light& light) {
    c.expect_object();
    c.check_keys({"falloff_start", "falloff_end"});
    const JsonCursor end = c.require("falloff_end");
    light.spot_falloff_end_deg = read_float(end, Bounds::closed(0, 180));
    light.spot_falloff_start_deg = light.spot_falloff_end_deg;
    if (auto start = c.find("falloff_start")) {
        light.spot_falloff_start_deg = read_float(*start, Bounds::closed(0, 180));
        if (light.spot_falloff_start_deg > light.spot_falloff_end_deg) {
            start->fail("must be <= falloff_end (" + format_number(light.spot_falloff_end_deg) +
                        "), got " + format_number(light.spot_falloff_start_deg));
        }
    }
    light.direction = read_direction(light_cursor.require("direction"));
}

Light read_light(const JsonCursor& c) {
    c.expect_object();
    static const std::vector<std::string> kTypes = {"point", "directional", "rect", "sphere"};
    const auto type = static_cast<LightType>(read_enum(c.require("type"), "light type", kTypes));
    Light light;
    light.type = type;
    switch (type) {
        case LightType::Point:
            c.check_keys(
                {"type", "position", "color", "intensity", "attenuation", "spot", "direction"});
            light.position = read_point(c.require("position"));
            break;
        case LightType::Directional:
            c.check_keys({"type", "direction", "color", "intensity"});
            light.direction = read_direction(c.require("direction"));
            break;
        case LightType::Rect: {
            c.check_keys({"type", "corner", "edge_u", "edge_v", "color", "intensity", "attenuation",
                          "visible", "two_sided"});
            light.corner = read_point(c.require("corner"));
            light.edge_u = read_nonzero_vec3(c.require("edge_u"));
            const JsonCursor edge_v = c.require("edge_v");
            light.edge_v = read_nonzero_vec3(edge_v);
            if (parallel(DVec3(light.edge_u), DVec3(light.edge_v)))
                edge_v.fail("must not be parallel to edge_u");
            if (auto v = c.find("visible")) light.visible = v->boolean();
            if (auto t = c.find("two_sided")) light.two_sided = t->boolean();
            break;
        }
        case LightType::Sphere:
            c.check_keys({"type", "center", "radius", "color", "intensity", "attenuation", "spot",
                          "direction", "visible", "two_sided"});
            light.position = read_point(c.require("center"));
            light.radius = read_size(c.require("radius"));
            if (auto v = c.find("visible")) light.visible = v->boolean();
            if (auto t = c.find("two_sided")) {
                t->fail("only rect lights have sides; a sphere light shines all round");
            }
            break;
    }
    if (auto col = c.find("color")) light.color = read_color_or_grey(*col, kMaxRadiance);
    if (auto i = c.find("intensity")) {
        light.color *= read_float(*i, Bounds::closed(0, kMaxRadiance));
        // Either may carry the light's strength; their product is what is bounded.
        const float radiance = max_component(light.color);
        if (!(radiance <= kMaxRadiance)) {
            i->fail("color times intensity must be <= " + format_number(kMaxRadiance) + ", got " +
                    format_float(radiance));
        }
    }
    if (auto a = c.find("attenuation")) light.attenuation = read_attenuation(*a);
    if (type == LightType::Point || type == LightType::Sphere) {
        if (auto spot = c.find("spot")) {
            read_spot(c, *spot, light);
        } else if (auto d = c.find("direction")) {
            d->fail("only a spotlight has a direction; add \"spot\"");
        }
    }
    return light;
}

// ---- fog, background gradient, ambient occlusion ----

Fog read_fog(const JsonCursor& c) {
    c.expect_object();
    c.check_keys({"mode", "planar", "start", "end", "density", "color"});
    Fog fog;
    fog.mode = static_cast<FogMode>(
        read_enum(c.require("mode"), "fog mode", {"none", "linear", "exp", "exp2"}));
    if (auto p = c.find("planar")) fog.planar = p->boolean();
    if (auto s = c.find("start")) fog.start = read_float(*s, Bounds::at_least(0));
    if (auto e = c.find("end")) fog.end = read_float(*e, Bounds::at_least(0));
    if (auto d = c.find("density")) fog.density = read_float(*d, Bounds::at_least(0));
    if (auto col = c.find("color")) fog.color = read_color(*col, kMaxRadiance);
    if (fog.mode == FogMode::Linear && !(fog.end > fog.start)) {
        const auto e = c.find("end");
        (e ? *e : c)
            .fail("linear fog needs end > start (" + format_number(fog.start) + "), got " +
                  format_number(fog.end));
    }
    return fog;
}

BackgroundGradient read_background_gradient(const JsonCursor& c) {
    c.expect_object();
    c.check_keys({"mode", "up", "top_value", "bottom_value", "top_color", "bottom_color"});
    BackgroundGradient g;
    g.mode = static_cast<BackgroundMode>(
        read_enum(c.require("mode"), "background mode", {"solid", "sky_sphere", "sky_plane"}));
    if (auto u = c.find("up")) g.up = read_direction(*u);
    if (auto t = c.find("top_value")) g.top_value = t->number(coordinate_bounds());
    if (auto b = c.find("bottom_value")) g.bottom_value = b->number(coordinate_bounds());
    if (auto t = c.find("top_color")) g.top_color = read_color(*t, kMaxRadiance);
    if (auto b = c.find("bottom_color")) g.bottom_color = read_color(*b, kMaxRadiance);
    if (g.top_value == g.bottom_value) {
        const auto t = c.find("top_value");
        (t ? *t : c).fail("must differ from bottom_value, both are " + format_number(g.top_value));
    }
    return g;
}

AmbientOcclusion read_ambient_occlusion(const JsonCursor& c) {
    c.expect_object();
    c.check_keys({"samples", "color", "rescale_direct", "max_distance"});
    AmbientOcclusion ao;
    ao.samples = read_int(c.require("samples"), 0, kSampleCountLimit);
    if (auto col = c.find("color")) ao.color = read_color_or_grey(*col, kMaxRadiance);
    if (auto r = c.find("rescale_direct")) {
        ao.rescale_direct = read_float(*r, Bounds::closed(0, kMaxRescaleDirect));
    }
    if (auto m = c.find("max_distance")) {
        ao.max_distance = read_float(*m, Bounds::greater_than(0));
    }
    return ao;
}

ShaderMode read_shader_mode(const JsonCursor& c) {
    c.expect_object();
    c.check_keys(
        {"shadow_filter", "quality", "transparency", "raster3d", "max_transparent_surfaces"});
    ShaderMode mode;
    if (auto f = c.find("shadow_filter")) mode.shadow_filter = f->boolean();
    if (auto q = c.find("quality")) {
        mode.quality = static_cast<ShadingQuality>(
            read_enum(*q, "shading quality", {"full", "medium", "low", "lowest"}));
    }
    if (auto t = c.find("transparency")) {
        mode.transparency =
            static_cast<TransparencyModel>(read_enum(*t, "transparency model", {"vmd", "orig"}));
    }
    if (auto r = c.find("raster3d")) mode.raster3d = r->boolean();
    if (auto m = c.find("max_transparent_surfaces")) {
        mode.max_transparent_surfaces = read_int(*m, 0, ShaderMode::kUnlimitedTransparentSurfaces);
    }
    return mode;
}

// ---- the whole scene ----

Scene read_scene(const JsonCursor& root, const std::string& base_dir,
                 std::vector<std::string>* files_read) {
    root.expect_object();
    root.check_keys({"image", "camera", "background", "background_gradient", "ambient", "fog",
                     "ambient_occlusion", "shader_mode", "sampling", "images", "textures",
                     "clip_groups", "materials", "lights", "objects", "scalar_volumes", "comment"});
    Scene scene;
    if (auto c = root.find("comment")) c->string();
    if (auto c = root.find("image")) read_image(*c, scene);
    if (auto c = root.find("camera")) scene.camera = read_camera(*c);
    if (auto c = root.find("background")) scene.background = read_color(*c, kMaxRadiance);
    if (auto c = root.find("ambient")) scene.ambient = read_color(*c, kMaxRadiance);
    if (auto c = root.find("background_gradient")) {
        scene.background_gradient = read_background_gradient(*c);
    }
    if (auto c = root.find("fog")) scene.fog = read_fog(*c);
    if (auto c = root.find("ambient_occlusion")) {
        scene.ambient_occlusion = read_ambient_occlusion(*c);
    }
    if (auto c = root.find("shader_mode")) scene.shader_mode = read_shader_mode(*c);
    if (auto c = root.find("sampling")) scene.settings = read_sampling(*c);
    NameIndex images;
    NameIndex textures;
    read_images(root.find("images"), base_dir, files_read, scene, images);
    read_textures(root.find("textures"), images, scene, textures);
    if (auto c = root.find("clip_groups")) scene.clip_groups = read_clip_groups(*c);
    scene.materials = read_materials(root.find("materials"), textures, scene.clip_groups.size());
    if (auto c = root.find("lights")) {
        const std::vector<JsonCursor> lights = c->elements();
        if (lights.size() > kMaxLights) {
            c->fail("too many lights, got " + std::to_string(lights.size()) + " (max " +
                    std::to_string(kMaxLights) + ")");
        }
        for (const JsonCursor& light : lights) scene.lights.push_back(read_light(light));
    }
    read_scalar_volumes(root.find("scalar_volumes"), base_dir, files_read, scene);
    if (auto c = root.find("objects")) {
        const MaterialNames materials(scene.materials);
        const LoadContext ctx{base_dir, &materials, files_read};
        for (const JsonCursor& object : c->elements()) read_object(object, ctx, scene);
    }
    return scene;
}

}  // namespace json_scene

Scene parse_scene_json(std::string_view text, const std::string& source_name,
                       const std::string& base_dir, std::vector<std::string>* files_read) {
    const Json document = parse_json_document(text, source_name);
    return json_scene::read_scene(JsonCursor(document, source_name), base_dir, files_read);
}

}  // namespace fastrt
