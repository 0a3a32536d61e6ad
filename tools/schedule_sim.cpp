// fastrt_schedule_sim: a discrete-event simulation of one frame rendered across MPI ranks,
// driving the real TileScheduler, to choose tile sizes and predict parallel efficiency. It
// also simulates Tachyon's static scheme (rank r renders rows y % P == r) for comparison.
// With --movie-frames it simulates a movie of several frames instead (movie_schedule.h).
// The model and its assumptions are in docs/scheduling.md.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <functional>
#include <queue>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "master/tile_scheduler.h"
#include "movie_schedule.h"

namespace fastrt {
namespace {

struct SimOptions {
    int width = 3840;
    int height = 2160;
    int ranks = 256;  // rank 0 is the master and renders nothing
    std::string tile_rows = "default";
    int tile_cols = 0;         // 0: full-width bands; otherwise cut bands into this many columns
    double frame_seconds = 0;  // one worker's time for the whole frame; 0: 600 s x (WH / 4K UHD)
    std::string row_costs;     // CSV of per-row seconds; replaces the built-in profile
    double latency_us = 50;    // one way, per message
    double bandwidth_gbs = 1;  // into the master, shared by every result (GB/s, 1e9 bytes)
    double corner_fraction = 0.3;   // cost of a pixel's corner ray, as a fraction of the pixel
    double slow_worker_factor = 1;  // worker 0 takes this many times longer per tile
    int max_in_flight = 2;
    // A worker asks for its next tile when its current one is this fraction done (0: at once).
    double request_at = 0;
    bool no_duplicates = false;
    bool sweep = false;
    // Movie mode (0 frames: off): rank 0's load, the encoded scene's size, a worker's build.
    int movie_frames = 0;
    double load_seconds = 2;
    double scene_mb = 20;
    double build_seconds = 0.5;
};

// Result bytes per pixel: RGB float (12) + the refinement byte.
constexpr double kResultBytesPerPixel = 13;

// The seconds one worker spends per row, top to bottom, and prefix sums for band costs.
struct RowCosts {
    std::vector<double> prefix;  // prefix[y] = sum of rows [0, y)

    int height() const { return static_cast<int>(prefix.size()) - 1; }
    double total() const { return prefix.back(); }
    double sum(int y0, int rows) const { return prefix[y0 + rows] - prefix[y0]; }
};

RowCosts make_row_costs(std::vector<double> rows) {
    RowCosts c;
    c.prefix.assign(rows.size() + 1, 0.0);
    for (std::size_t y = 0; y < rows.size(); ++y) c.prefix[y + 1] = c.prefix[y] + rows[y];
    return c;
}

// Rows near the middle cost up to 10x the top rows (a heavy object in the centre of the frame).
std::vector<double> uneven_profile(int height, double frame_seconds) {
    std::vector<double> rows(height);
    const double sigma = 0.1 * height;
    double sum = 0;
    for (int y = 0; y < height; ++y) {
        const double d = (y + 0.5 - 0.5 * height) / sigma;
        rows[y] = 1 + 9 * std::exp(-d * d);
        sum += rows[y];
    }
    for (double& r : rows) r *= frame_seconds / sum;
    return rows;
}

// One value per line, or "row,seconds" (the last field is used); '#' comments, blank lines and
// one header line are skipped.
std::vector<double> read_row_costs(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": cannot open");
    std::vector<double> rows;
    std::string line;
    for (int lineno = 1; std::getline(in, line); ++lineno) {
        if (line.empty() || line[0] == '#') continue;
        const std::string field = line.substr(line.find_last_of(',') + 1);
        std::size_t used = 0;
        double v = 0;
        try {
            v = std::stod(field, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used == 0) {
            if (rows.empty() && lineno == 1) continue;  // header
            throw std::runtime_error(path + ":" + std::to_string(lineno) +
                                     ": not a number: " + field);
        }
        if (!(v >= 0) || !std::isfinite(v)) {
            throw std::runtime_error(path + ":" + std::to_string(lineno) +
                                     ": row cost must be a finite number >= 0");
        }
        rows.push_back(v);
    }
    if (rows.empty()) throw std::runtime_error(path + ": no rows");
    return rows;
}

// Seconds to render a tile on a speed-1 worker. A tile of w x h pixels traces (w+1)(h+1)
// corner rays, w + h + 1 more than its pixel count: that is the per-tile overhead, each extra
// corner costing corner_fraction of the tile's mean pixel. For a full-width band it is one
// extra row's worth of corners (plus h, negligible), i.e. 0.3 x one row at the default.
double tile_cost(const Tile& t, const RowCosts& rows, int width, double corner_fraction) {
    const double band = rows.sum(t.y0, t.height);
    const double pixel = band / (static_cast<double>(width) * t.height);
    return band * t.width / width + corner_fraction * pixel * (t.width + t.height + 1);
}

struct SimResult {
    int tile_rows = 0;
    std::size_t tiles = 0;
    double ideal = 0;
    double makespan = 0;
    double efficiency = 0;
    std::size_t duplicates_issued = 0;
    std::size_t duplicates_wasted = 0;
    std::size_t duplicates_won = 0;
};

// The master's inbound link: results cross it one at a time, in the order they are sent.
class MasterLink {
  public:
    MasterLink(double latency, double bytes_per_second)
        : latency_(latency), bytes_per_second_(bytes_per_second) {}
    double arrival(double sent, double bytes) {
        free_at_ = std::max(free_at_, sent + latency_) + bytes / bytes_per_second_;
        return free_at_;
    }

  private:
    double latency_;
    double bytes_per_second_;
    double free_at_ = 0;
};

double worker_speed_sum(int workers, double slow_factor) {
    return (workers - 1) + 1.0 / slow_factor;
}

// Dynamic scheduling through TileScheduler. A worker asks for a tile when idle, and for one
// more (up to max_in_flight held) once its current tile is request_at done, so the next is
// there before it finishes. The master answers instantly; requests and answers take one
// latency, results cross the master's shared link; one worker's messages stay in order.
SimResult simulate_dynamic(const SimOptions& o, const RowCosts& rows, int tile_rows) {
    const int workers = o.ranks - 1;
    const double latency = o.latency_us * 1e-6;
    std::vector<Tile> tiles = make_tiles(o.width, o.height, tile_rows, o.tile_cols);
    SchedulerOptions so;
    so.max_in_flight_per_worker = o.max_in_flight;
    so.duplicate_stragglers = !o.no_duplicates;
    TileScheduler sched(tiles, workers, so);

    enum class Kind { RequestAtMaster, ResultAtMaster, TileAtWorker, RenderDone, AskTimer };
    struct Event {
        double t;
        std::uint64_t seq;  // ties in time keep their order of creation: deterministic
        Kind kind;
        int worker;
        int tile;
        bool operator>(const Event& e) const { return t != e.t ? t > e.t : seq > e.seq; }
    };
    std::priority_queue<Event, std::vector<Event>, std::greater<Event>> events;
    std::uint64_t seq = 0;
    auto post = [&](double t, Kind k, int w, int tile) { events.push({t, seq++, k, w, tile}); };

    struct Worker {
        std::queue<int> queued;
        int current = -1;         // the tile being rendered, -1 when idle
        int outstanding = 0;      // requests not yet answered
        double speed = 1;         // seconds per speed-1 second
        double last_arrival = 0;  // MPI keeps one sender's messages in order
    };
    std::vector<Worker> ws(workers);
    ws[0].speed = o.slow_worker_factor;
    MasterLink link(latency, o.bandwidth_gbs * 1e9);

    auto holds = [&](const Worker& wk) {
        return static_cast<int>(wk.queued.size()) + wk.outstanding + (wk.current >= 0);
    };
    auto ask = [&](int w, double t) {
        Worker& wk = ws[w];
        if (holds(wk) >= o.max_in_flight) return;
        ++wk.outstanding;
        wk.last_arrival = std::max(t + latency, wk.last_arrival);
        post(wk.last_arrival, Kind::RequestAtMaster, w, -1);
    };
    auto start_next = [&](int w, double t) {
        Worker& wk = ws[w];
        if (wk.current >= 0 || wk.queued.empty()) return;
        wk.current = wk.queued.front();
        wk.queued.pop();
        const double seconds =
            wk.speed * tile_cost(tiles[wk.current], rows, o.width, o.corner_fraction);
        post(t + seconds, Kind::RenderDone, w, wk.current);
        post(t + o.request_at * seconds, Kind::AskTimer, w, wk.current);
    };
    auto serve = [&](int w, double t) {
        const std::optional<int> id = sched.next_tile(w, t);
        post(t + latency, Kind::TileAtWorker, w, id ? *id : -1);  // -1: "nothing now"
    };

    for (int w = 0; w < workers; ++w) ask(w, 0);
    SimResult r;
    r.tile_rows = tile_rows;
    r.tiles = tiles.size();
    r.makespan = sched.finished() ? 0 : -1;
    while (!events.empty()) {
        const Event e = events.top();
        events.pop();
        Worker& wk = ws[e.worker];
        switch (e.kind) {
            case Kind::RequestAtMaster:
                serve(e.worker, e.t);
                break;
            case Kind::ResultAtMaster:
                sched.complete(e.tile, e.worker, e.t);
                if (sched.finished() && r.makespan < 0) r.makespan = e.t;
                break;
            case Kind::TileAtWorker:
                --wk.outstanding;
                if (e.tile >= 0) wk.queued.push(e.tile);
                start_next(e.worker, e.t);
                break;
            case Kind::AskTimer:
                if (wk.current == e.tile) ask(e.worker, e.t);
                break;
            case Kind::RenderDone: {
                const double bytes = kResultBytesPerPixel * tiles[e.tile].pixel_count();
                wk.last_arrival = std::max(link.arrival(e.t, bytes), wk.last_arrival);
                post(wk.last_arrival, Kind::ResultAtMaster, e.worker, e.tile);
                wk.current = -1;
                start_next(e.worker, e.t);
                // Idle with nothing coming: ask now (the request follows the result). A worker
                // told "nothing now" while idle asks no more; without failures nothing changes.
                if (wk.current < 0 && wk.outstanding == 0) ask(e.worker, e.t);
                break;
            }
        }
    }
    if (r.makespan < 0) throw std::logic_error("simulation ended with tiles not done");
    r.ideal = rows.total() / worker_speed_sum(workers, o.slow_worker_factor);
    r.efficiency = r.makespan > 0 ? r.ideal / r.makespan : 1;
    r.duplicates_issued = sched.duplicates_issued();
    r.duplicates_wasted = sched.duplicates_wasted();
    r.duplicates_won = sched.duplicates_won();
    return r;
}

// Tachyon's static scheme: worker r renders rows y % P == r, then sends them in one message.
// Each row is its own band (its neighbours are elsewhere), so each pays the corner overhead.
SimResult simulate_static(const SimOptions& o, const RowCosts& rows) {
    const int workers = o.ranks - 1;
    const double latency = o.latency_us * 1e-6;
    std::vector<std::pair<double, double>> sends;  // (time sent, bytes)
    for (int w = 0; w < workers; ++w) {
        double work = 0;
        int count = 0;
        if (workers == 1) {
            work = tile_cost(Tile{0, 0, o.width, o.height}, rows, o.width, o.corner_fraction);
            count = o.height;
        } else {
            for (int y = w; y < o.height; y += workers, ++count) {
                work += tile_cost(Tile{0, y, o.width, 1}, rows, o.width, o.corner_fraction);
            }
        }
        if (count == 0) continue;
        const double speed = w == 0 ? o.slow_worker_factor : 1;
        sends.push_back({speed * work, kResultBytesPerPixel * o.width * count});
    }
    std::sort(sends.begin(), sends.end());
    MasterLink link(latency, o.bandwidth_gbs * 1e9);
    SimResult r;
    r.tile_rows = 1;
    r.tiles = static_cast<std::size_t>(o.height);
    for (const auto& [sent, bytes] : sends)
        r.makespan = std::max(r.makespan, link.arrival(sent, bytes));
    r.ideal = rows.total() / worker_speed_sum(workers, o.slow_worker_factor);
    r.efficiency = r.makespan > 0 ? r.ideal / r.makespan : 1;
    return r;
}

int resolve_tile_rows(const SimOptions& o) {
    if (o.tile_rows == "default") return default_tile_rows(o.width, o.height, o.ranks - 1);
    std::size_t used = 0;
    int rows = 0;
    try {
        rows = std::stoi(o.tile_rows, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != o.tile_rows.size() || rows < 1) {
        throw std::invalid_argument(
            "--tile-rows: expected a positive integer or \"default\", got \"" + o.tile_rows + "\"");
    }
    return std::min(rows, o.height);
}

void print_json(const SimOptions& o, const RowCosts& rows, const SimResult& d, const SimResult& s) {
    std::printf(
        "{\"width\": %d, \"height\": %d, \"ranks\": %d, \"workers\": %d, \"tile_rows\": %d, "
        "\"tile_cols\": %d, \"tiles\": %zu, \"frame_seconds\": %.6g, \"max_in_flight\": %d, "
        "\"request_at\": %g, \"duplicate_stragglers\": %s, \"slow_worker_factor\": %g,\n"
        " \"ideal_s\": %.6g, \"makespan_s\": %.6g, \"efficiency\": %.4f, "
        "\"duplicates_issued\": %zu, \"duplicates_wasted\": %zu, \"duplicates_won\": %zu,\n"
        " \"static_makespan_s\": %.6g, \"static_efficiency\": %.4f}\n",
        o.width, o.height, o.ranks, o.ranks - 1, d.tile_rows, o.tile_cols, d.tiles, rows.total(),
        o.max_in_flight, o.request_at, o.no_duplicates ? "false" : "true", o.slow_worker_factor,
        d.ideal, d.makespan, d.efficiency, d.duplicates_issued, d.duplicates_wasted,
        d.duplicates_won, s.makespan, s.efficiency);
}

void print_sweep(SimOptions o, const RowCosts& rows) {
    const int rank_counts[] = {2, 4, 8, 16, 32, 64, 128, 256, 512, 1024};
    const int row_counts[] = {1, 2, 4, 8, 16, 32};
    std::printf("| ranks |");
    for (int r : row_counts) std::printf(" %d row%s |", r, r == 1 ? "" : "s");
    std::printf(" default (rows) | static |\n|---:|");
    for (std::size_t i = 0; i < std::size(row_counts) + 2; ++i) std::printf("---:|");
    std::printf("\n");
    for (int ranks : rank_counts) {
        o.ranks = ranks;
        std::printf("| %d |", ranks);
        for (int r : row_counts) {
            std::printf(" %.3f |", simulate_dynamic(o, rows, std::min(r, o.height)).efficiency);
        }
        const TileShape shape = default_tile_shape(o.width, o.height, ranks - 1);
        SimOptions od = o;
        od.tile_cols = shape.cols;
        const SimResult d = simulate_dynamic(od, rows, shape.rows);
        char geometry[32];
        if (shape.cols > 0) {
            std::snprintf(geometry, sizeof geometry, "%dx%d", shape.cols, shape.rows);
        } else {
            std::snprintf(geometry, sizeof geometry, "%d", shape.rows);
        }
        std::printf(" %.3f (%s) | %.3f |\n", d.efficiency, geometry,
                    simulate_static(o, rows).efficiency);
    }
}

// The movie model at o.ranks: the frame's tiles in the default geometry (or --tile-rows and
// --tile-cols), costed as the single-frame simulation costs them.
MovieModel movie_model(const SimOptions& o, const RowCosts& rows) {
    MovieModel m;
    m.frames = o.movie_frames;
    m.workers = o.ranks - 1;
    m.load_seconds = o.load_seconds;
    m.scene_bytes = o.scene_mb * 1e6;
    m.latency_seconds = o.latency_us * 1e-6;
    m.bytes_per_second = o.bandwidth_gbs * 1e9;
    m.build_seconds = o.build_seconds;
    TileShape shape = default_tile_shape(o.width, o.height, m.workers);
    if (o.tile_rows != "default") shape = TileShape{resolve_tile_rows(o), o.tile_cols};
    for (const Tile& t : make_tiles(o.width, o.height, shape.rows, shape.cols)) {
        m.tile_seconds.push_back(tile_cost(t, rows, o.width, o.corner_fraction));
    }
    return m;
}

void print_movie_json(const SimOptions& o, const MovieModel& m) {
    const MovieResult s = simulate_movie(m, MoviePolicy::Sequential);
    const MovieResult p = simulate_movie(m, MoviePolicy::Pipelined);
    std::printf(
        "{\"ranks\": %d, \"workers\": %d, \"frames\": %d, \"tiles_per_frame\": %zu, "
        "\"load_seconds\": %g, \"scene_mb\": %g, \"build_seconds\": %g, "
        "\"broadcast_seconds\": %.6g,\n \"sequential_job_s\": %.6g, "
        "\"sequential_idle_fraction\": %.4f, \"pipelined_job_s\": %.6g, "
        "\"pipelined_idle_fraction\": %.4f, \"speedup\": %.4f}\n",
        o.ranks, m.workers, m.frames, m.tile_seconds.size(), m.load_seconds, o.scene_mb,
        m.build_seconds, broadcast_arrival(m, m.workers), s.job_seconds, s.worker_idle_fraction,
        p.job_seconds, p.worker_idle_fraction, s.job_seconds / p.job_seconds);
}

void print_movie_sweep(SimOptions o, const RowCosts& rows) {
    std::printf(
        "| ranks | render s/frame (ideal) | broadcast s | sequential job s | idle | "
        "pipelined job s | idle | speed-up |\n|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    for (int ranks : {16, 64, 256, 1024}) {
        o.ranks = ranks;
        const MovieModel m = movie_model(o, rows);
        const MovieResult s = simulate_movie(m, MoviePolicy::Sequential);
        const MovieResult p = simulate_movie(m, MoviePolicy::Pipelined);
        std::printf("| %d | %.3f | %.3f | %.1f | %.3f | %.1f | %.3f | %.2f |\n", ranks,
                    rows.total() / m.workers, broadcast_arrival(m, m.workers), s.job_seconds,
                    s.worker_idle_fraction, p.job_seconds, p.worker_idle_fraction,
                    s.job_seconds / p.job_seconds);
    }
}

int run(int argc, char** argv) {
    SimOptions o;
    CLI::App app{"Simulates one frame's tile scheduling across MPI ranks (docs/scheduling.md)"};
    app.add_option("--width", o.width, "Image width (pixels)")->check(CLI::Range(1, 65536));
    auto* height =
        app.add_option("--height", o.height, "Image height (rows)")->check(CLI::Range(1, 65536));
    app.add_option("--ranks", o.ranks, "MPI ranks; rank 0 is the master, the rest are workers")
        ->check(CLI::Range(2, 1 << 20));
    app.add_option("--tile-rows", o.tile_rows, "Rows per tile, or \"default\" (default_tile_rows)");
    app.add_option("--tile-cols", o.tile_cols, "Cut bands into tiles this wide (0: full width)")
        ->check(CLI::Range(0, 65536));
    app.add_option("--frame-seconds", o.frame_seconds,
                   "One worker's time for the whole frame (built-in profile); "
                   "default 600 s scaled by pixels/(3840x2160)")
        ->check(CLI::PositiveNumber);
    app.add_option("--row-costs", o.row_costs,
                   "CSV of per-row seconds (sets the height); replaces the built-in profile");
    app.add_option("--latency-us", o.latency_us, "One-way message latency (microseconds)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--bandwidth-gbs", o.bandwidth_gbs, "Master inbound bandwidth (GB/s)")
        ->check(CLI::PositiveNumber);
    app.add_option("--corner-fraction", o.corner_fraction,
                   "Cost of one corner ray as a fraction of a pixel's cost (tile overhead)")
        ->check(CLI::Range(0.0, 10.0));
    app.add_option("--slow-worker-factor", o.slow_worker_factor,
                   "Worker 0 takes this many times longer per tile")
        ->check(CLI::Range(1.0, 1e6));
    app.add_option("--max-in-flight", o.max_in_flight, "Tiles a worker holds at once")
        ->check(CLI::Range(1, 64));
    app.add_option("--request-at", o.request_at,
                   "Ask for the next tile when the current one is this fraction done")
        ->check(CLI::Range(0.0, 0.999));
    app.add_flag("--no-duplicates", o.no_duplicates, "Do not duplicate straggling tiles");
    app.add_flag("--sweep", o.sweep, "Print a Markdown table of efficiency: ranks x tile rows");
    app.add_option("--movie-frames", o.movie_frames,
                   "Simulate a movie of this many frames, sequential against pipelined (0: off)")
        ->check(CLI::Range(0, 1000000));
    app.add_option("--load-seconds", o.load_seconds, "Movie: rank 0's load and encoding per frame")
        ->check(CLI::Range(0.0, 1e6));
    app.add_option("--scene-mb", o.scene_mb, "Movie: the encoded scene broadcast per frame (MB)")
        ->check(CLI::Range(0.0, 1e6));
    app.add_option("--build-seconds", o.build_seconds,
                   "Movie: a worker's decoding and BVH build per frame")
        ->check(CLI::Range(0.0, 1e6));
    CLI11_PARSE(app, argc, argv);

    std::vector<double> row_seconds;
    if (!o.row_costs.empty()) {
        row_seconds = read_row_costs(o.row_costs);
        const int file_height = static_cast<int>(row_seconds.size());
        if (height->count() > 0 && o.height != file_height) {
            throw std::invalid_argument("--height " + std::to_string(o.height) + " but " +
                                        o.row_costs + " has " + std::to_string(file_height) +
                                        " rows");
        }
        o.height = file_height;
        // A measured profile keeps its shape; --frame-seconds rescales it to a heavier frame.
        if (o.frame_seconds > 0) {
            double sum = 0;
            for (double r : row_seconds) sum += r;
            if (sum > 0) {
                for (double& r : row_seconds) r *= o.frame_seconds / sum;
            }
        }
    } else {
        if (o.frame_seconds <= 0) o.frame_seconds = 600.0 * o.width * o.height / (3840.0 * 2160.0);
        row_seconds = uneven_profile(o.height, o.frame_seconds);
    }
    const RowCosts rows = make_row_costs(std::move(row_seconds));

    if (o.movie_frames > 0 && o.sweep) {
        print_movie_sweep(o, rows);
    } else if (o.movie_frames > 0) {
        print_movie_json(o, movie_model(o, rows));
    } else if (o.sweep) {
        print_sweep(o, rows);
    } else {
        const SimResult d = simulate_dynamic(o, rows, resolve_tile_rows(o));
        print_json(o, rows, d, simulate_static(o, rows));
    }
    return 0;
}

}  // namespace
}  // namespace fastrt

int main(int argc, char** argv) {
    try {
        return fastrt::run(argc, argv);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "fastrt_schedule_sim: %s\n", e.what());
        return 1;
    }
}
