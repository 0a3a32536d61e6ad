// The machine-readable report of one render (--stats): times, rays by kind, settings.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "common/render/scene_plan.h"
#include "common/scene/render_settings.h"
#include "common/tile/ray_stats.h"

namespace fastrt {

struct RunReport {
    std::string scene;
    int width = 0;
    int height = 0;
    int threads = 0;
    int tile_rows = 0;
    int tile_cols = 0;          // 0: full-width bands
    double load_seconds = 0.0;  // parse, validate and build the acceleration structure
    double render_seconds = 0.0;
    double wall_seconds = 0.0;  // whole program up to writing the outputs
    RenderSettings settings;
    RayStats rays;
};

nlohmann::ordered_json to_json(const RunReport& report);

}  // namespace fastrt
