#include "app/run_report.h"

#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace fastrt {
namespace {

std::vector<std::string> keys(const nlohmann::ordered_json& j) {
    std::vector<std::string> out;
    for (const auto& item : j.items()) out.push_back(item.key());
    return out;
}

// The keys scripts and docs read (docs/cluster.md, scripts/bench): their order is the report's.
const std::vector<std::string> kRunKeys{
    "scene",     "width",          "height",         "threads",        "tile_rows",
    "tile_cols", "load_seconds",   "render_seconds", "wall_seconds",   "settings",
    "rays",      "shading_points", "refined_pixels", "rays_per_second"};

TEST(RunReport, StatsJsonHasTheRunKeysThenTheTileSeconds) {
    PreparedRender job;
    job.scene_name = "s.json";
    job.scene.width = 4;
    job.scene.height = 4;
    FrameJobOptions options;
    options.tile_rows = 2;
    options.progress = false;
    FrameJob frame(4, 4, 1, "id", options);
    TileResult tile;
    tile.tile = frame.todo().front();
    tile.pixels.assign(tile.tile.pixel_count(), Vec3(0.5f));
    tile.refined.assign(tile.tile.pixel_count(), 0);
    tile.stats.camera = 8;
    frame.accept(tile, 0.25);

    const nlohmann::ordered_json j =
        stats_json(CliOptions{}, job, frame, 3, 0.1, 2.0, 2.5, std::nullopt);
    std::vector<std::string> expected = kRunKeys;
    expected.push_back("tile_seconds");
    EXPECT_EQ(keys(j), expected);
    EXPECT_EQ(j["threads"], 3);
    EXPECT_EQ(j["rays"]["camera"], 8);
    EXPECT_EQ(j["rays"]["total"], 8);
    EXPECT_EQ(j["rays_per_second"], 4.0);
    EXPECT_EQ(j["tile_seconds"].dump(), "[[0,0,4,2,0.25]]");
    EXPECT_EQ(keys(j["settings"]).size(), j["settings"].size());
    EXPECT_FALSE(j["settings"].empty());
}

TEST(RunReport, ReferenceErrorIsNullPsnrForIdenticalImages) {
    PreparedRender job;
    job.reference_srgb8 = true;
    CliOptions options;
    options.reference_path = "ref.png";
    ImageError e;
    e.rmse = 0.0;
    e.relative_mse = 0.0;
    e.psnr_db = std::numeric_limits<double>::infinity();
    const nlohmann::ordered_json j = reference_error_json(options, job, e);
    EXPECT_EQ(keys(j), (std::vector<std::string>{"reference", "space", "rmse_units", "psnr_peak",
                                                 "rmse", "relative_mse", "psnr_db"}));
    EXPECT_EQ(j["space"], "srgb8");
    EXPECT_EQ(j["psnr_peak"], 255);
    EXPECT_EQ(j["rmse_units"], "8-bit sRGB codes (0 to 255)");
    EXPECT_TRUE(j["psnr_db"].is_null());
}

TEST(RunReport, ReferenceErrorNamesLinearUnitsForAnExr) {
    PreparedRender job;
    job.reference_srgb8 = false;
    CliOptions options;
    options.reference_path = "ref.exr";
    const nlohmann::ordered_json j = reference_error_json(options, job, ImageError{0.1, 0.2, 20});
    EXPECT_EQ(j["space"], "linear");
    EXPECT_EQ(j["rmse_units"], "linear radiance");
    EXPECT_EQ(j["psnr_peak"], 1);
}

// Float settings are written as the shortest decimal that reads back as the float, not as the
// float widened to double (0.009999999776482582).
TEST(RunReport, FloatSettingsPrintAsTheirShortestDecimal) {
    RunReport r;
    r.settings.aa_threshold = 0.01f;
    r.settings.aa_noise_sigmas = 2.5f;
    r.settings.aa_corner_weight = 0.1f;
    const std::string text = to_json(r)["settings"].dump();
    EXPECT_NE(text.find("\"aa_threshold\":0.01,"), std::string::npos) << text;
    EXPECT_NE(text.find("\"aa_noise_sigmas\":2.5,"), std::string::npos) << text;
    EXPECT_NE(text.find("\"aa_corner_weight\":0.1,"), std::string::npos) << text;
    EXPECT_EQ(text.find("0000000"), std::string::npos) << text;
    // Each reads back as the very float.
    for (const float f : {0.01f, 0.1f, 1e-7f, 3.4028235e38f, 0.3f, 16.0f}) {
        EXPECT_EQ(static_cast<float>(shortest_decimal(f)), f) << f;
    }
    EXPECT_EQ(shortest_decimal(0.01f), 0.01);
}

protocol::HelloMsg hello(const char* host, unsigned threads) {
    protocol::HelloMsg h;
    h.threads = threads;
    std::strcpy(h.host, host);
    return h;
}

TEST(RunReport, ClusterReportListsWorkersAndTheirBalance) {
    ClusterReport r;
    r.ranks = 3;
    r.tiles = 10;
    r.tiles_resumed = 2;
    r.hellos = {hello("a", 1), hello("b", 2), hello("c", 4)};
    r.workers.resize(2);
    r.workers[0].tiles = 3;
    r.workers[0].busy_seconds = 1.0;
    r.workers[1].tiles = 5;
    r.workers[1].busy_seconds = 3.0;
    r.workers[1].rays.shadow = 7;
    r.duplicates_issued = 1;
    r.scene_bytes = 1000;
    r.broadcast_chunks = 4;
    nlohmann::ordered_json j;
    add_cluster_report(j, r);
    EXPECT_EQ(keys(j), (std::vector<std::string>{
                           "ranks", "setup_seconds", "master_cpu_seconds",
                           "master_cpu_seconds_during_frame", "master_png_cpu_seconds", "tiles",
                           "tiles_resumed", "workers", "load_imbalance", "duplicates_issued",
                           "duplicates_wasted", "scene_bytes", "broadcast_chunks", "timeline"}));
    ASSERT_EQ(j["workers"].size(), 2u);
    EXPECT_EQ(keys(j["workers"][1]),
              (std::vector<std::string>{"rank", "host", "threads", "tiles", "busy_seconds",
                                        "idle_seconds", "bytes_sent", "rays",
                                        "start_after_master_seconds", "timeline"}));
    EXPECT_EQ(j["workers"][1]["rank"], 2);
    EXPECT_EQ(j["workers"][1]["host"], "c");
    EXPECT_EQ(j["workers"][1]["threads"], 4);
    EXPECT_EQ(j["workers"][1]["rays"], 7);
    EXPECT_EQ(j["load_imbalance"], 1.5);  // max 3 over mean 2
}

TEST(RunReport, WorkerTimelinesArePlacedBesideTheMastersOnItsHostOnly) {
    ClusterReport r;
    r.ranks = 3;
    r.hellos = {hello("a", 1), hello("a", 2), hello("b", 2)};
    r.workers.resize(2);
    r.master_start_clock_ns = 1'000'000'000;
    for (protocol::WorkerStatsMsg& w : r.workers) {
        w.start_clock_ns = 1'250'000'000;
        w.event_seconds[static_cast<int>(protocol::WorkerEvent::MpiInit)] = 0.5;
    }
    r.timeline = {{"mpi_init", 0.25}, {"hellos", 0.75}};
    nlohmann::ordered_json j;
    add_cluster_report(j, r);
    EXPECT_DOUBLE_EQ(j["workers"][0]["start_after_master_seconds"].get<double>(), 0.25);
    EXPECT_TRUE(j["workers"][1]["start_after_master_seconds"].is_null());  // another host
    EXPECT_EQ(j["workers"][1]["timeline"], (nlohmann::ordered_json{{"mpi_init", 0.5}}));
    EXPECT_EQ(keys(j["timeline"]), (std::vector<std::string>{"mpi_init", "hellos"}));
}

TEST(RunReport, OneRankHasNoWorkersAndPerfectBalance) {
    ClusterReport r;
    r.hellos = {hello("a", 8)};
    nlohmann::ordered_json j;
    add_cluster_report(j, r);
    EXPECT_TRUE(j["workers"].is_array());
    EXPECT_TRUE(j["workers"].empty());
    EXPECT_EQ(j["load_imbalance"], 1.0);
}

}  // namespace
}  // namespace fastrt
