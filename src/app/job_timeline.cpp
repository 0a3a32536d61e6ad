#include "app/job_timeline.h"

namespace fastrt {

void JobTimeline::mark_at(const std::string& event, Clock::time_point when) {
    mark_seconds(event, seconds_since_start(when));
}

void JobTimeline::mark_seconds(const std::string& event, double seconds_from_start) {
    events_.push_back(TimelineEvent{event, seconds_from_start});
}

double JobTimeline::seconds_since_start(Clock::time_point t) const {
    return std::chrono::duration<double>(t - start_).count();
}

nlohmann::ordered_json timeline_json(const std::vector<TimelineEvent>& events) {
    nlohmann::ordered_json j = nlohmann::ordered_json::object();
    for (const TimelineEvent& e : events) j[e.name] = e.seconds;
    return j;
}

void print_timeline(std::FILE* out, const char* program, const std::string& who,
                    const std::vector<TimelineEvent>& events) {
    std::string line = std::string(program) + ": " + who + " timeline (s):";
    double previous = 0.0;
    for (std::size_t i = 0; i < events.size(); ++i) {
        char text[160];
        std::snprintf(text, sizeof text, "%s %s %.3f (+%.3f)", i == 0 ? "" : ",",
                      events[i].name.c_str(), events[i].seconds, events[i].seconds - previous);
        line += text;
        previous = events[i].seconds;
    }
    std::fprintf(out, "%s\n", line.c_str());
}

}  // namespace fastrt
