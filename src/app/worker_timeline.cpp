#include "app/worker_timeline.h"

#include <algorithm>
#include <string>

namespace fastrt {

std::int64_t start_clock_ns(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(start.time_since_epoch()).count();
}

protocol::WorkerStatsMsg worker_stats_from(const JobTimeline& timeline) {
    protocol::WorkerStatsMsg stats;
    for (const TimelineEvent& e : timeline.events()) {
        for (int i = 0; i < protocol::kWorkerEventCount; ++i) {
            if (e.name == protocol::kWorkerEventNames[i]) stats.event_seconds[i] = e.seconds;
        }
    }
    stats.start_clock_ns = start_clock_ns(timeline.start());
    return stats;
}

std::vector<TimelineEvent> worker_timeline(const protocol::WorkerStatsMsg& stats) {
    std::vector<TimelineEvent> events;
    for (int i = 0; i < protocol::kWorkerEventCount; ++i) {
        if (stats.event_seconds[i] >= 0.0) {
            events.push_back(TimelineEvent{protocol::kWorkerEventNames[i], stats.event_seconds[i]});
        }
    }
    return events;
}

double movie_worker_idle_seconds(const std::vector<std::vector<protocol::WorkerStatsMsg>>& frames) {
    constexpr int kFirst = static_cast<int>(protocol::WorkerEvent::FirstTileStarted);
    constexpr int kLast = static_cast<int>(protocol::WorkerEvent::LastTileSent);
    std::size_t workers = 0;
    for (const auto& f : frames) workers = std::max(workers, f.size());
    double idle = 0.0;
    for (std::size_t w = 0; w < workers; ++w) {
        double first = -1.0;
        double last = -1.0;
        double busy = 0.0;
        for (const auto& f : frames) {
            if (w >= f.size() || f[w].tiles == 0) continue;
            const protocol::WorkerStatsMsg& s = f[w];
            if (first < 0.0) first = s.event_seconds[kFirst];
            last = s.event_seconds[kLast];
            busy += s.busy_seconds;
        }
        if (first >= 0.0 && last > first) idle += std::max(0.0, last - first - busy);
    }
    return idle;
}

}  // namespace fastrt
