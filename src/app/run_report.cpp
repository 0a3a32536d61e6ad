#include "app/run_report.h"

namespace fastrt {

nlohmann::ordered_json to_json(const RunReport& r) {
    nlohmann::ordered_json j;
    j["scene"] = r.scene;
    j["width"] = r.width;
    j["height"] = r.height;
    j["threads"] = r.threads;
    j["tile_rows"] = r.tile_rows;
    j["tile_cols"] = r.tile_cols;
    j["load_seconds"] = r.load_seconds;
    j["render_seconds"] = r.render_seconds;
    j["wall_seconds"] = r.wall_seconds;
    nlohmann::ordered_json settings;
    for_each_setting([&](const auto& f) { settings[f.key] = r.settings.*f.member; });
    j["settings"] = settings;
    j["rays"] = {{"camera", r.rays.camera},         {"corner", r.rays.corner},
                 {"refinement", r.rays.refinement}, {"shadow", r.rays.shadow},
                 {"secondary", r.rays.secondary},   {"ambient_occlusion", r.rays.ambient_occlusion},
                 {"total", r.rays.total()}};
    j["shading_points"] = r.rays.shading_points;
    j["refined_pixels"] = r.rays.refined_pixels;
    j["rays_per_second"] = r.render_seconds > 0.0 ? double(r.rays.total()) / r.render_seconds : 0.0;
    return j;
}

}  // namespace fastrt
