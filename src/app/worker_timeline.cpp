#include "app/worker_timeline.h"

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

}  // namespace fastrt
