// One rank's job as a list of moments (--stats "timeline", --verbose): each event is the time,
// in seconds from the rank's start, at which one phase of its work ended, in the order they
// happened, so that the difference of two neighbours is how long the phase between them took.
// fastrt and every rank of fastrt-mpi keep one; docs/cluster.md lists the events.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace fastrt {

struct TimelineEvent {
    std::string name;
    double seconds = 0.0;  // from the rank's start
};

class JobTimeline {
  public:
    using Clock = std::chrono::steady_clock;

    explicit JobTimeline(Clock::time_point start) : start_(start) {}

    // The phase called `event` ended now (or at `when`).
    void mark(const std::string& event) { mark_at(event, Clock::now()); }
    void mark_at(const std::string& event, Clock::time_point when);
    void mark_seconds(const std::string& event, double seconds_from_start);

    Clock::time_point start() const { return start_; }
    double seconds_since_start(Clock::time_point t) const;
    const std::vector<TimelineEvent>& events() const { return events_; }

  private:
    Clock::time_point start_;
    std::vector<TimelineEvent> events_;
};

// {"event": seconds, ...} in the timeline's order.
nlohmann::ordered_json timeline_json(const std::vector<TimelineEvent>& events);

// One --verbose line: "<program>: <who> timeline (s): mpi_init 0.312 (+0.312), ...", each
// event's time and, in brackets, the phase it ends.
void print_timeline(std::FILE* out, const char* program, const std::string& who,
                    const std::vector<TimelineEvent>& events);

}  // namespace fastrt
