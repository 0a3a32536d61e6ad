// A process-wide request to stop, set from a signal handler and polled by long work.
//
// Loading, encoding and rendering code calls throw_if_stop_requested() at points that are
// reached often (every few thousand tokens, every pixel, every mesh row) and knows nothing of
// signals: the program's front end (app/stop_signals) decides which signals ask for a stop, and
// catches StopRequested where a stop has a defined outcome (exit 3, checkpoint flushed).
#pragma once

#include <exception>

namespace fastrt {

// Async-signal-safe: only stores `signal` (the first request wins; 0 is ignored).
void request_stop(int signal) noexcept;

// Whether a stop was requested: one relaxed atomic load, cheap enough for every pixel.
bool stop_requested() noexcept;

// The signal of the first request, or 0.
int stop_request_signal() noexcept;

// Forgets the request (tests only: a program never resumes after a stop).
void clear_stop_request() noexcept;

// Thrown by long work that sees a stop request; work abandoned this way leaves no partial
// result behind (a tile is not counted done, a load produces no scene).
class StopRequested : public std::exception {
  public:
    explicit StopRequested(int signal) : signal_(signal) {}
    int signal() const { return signal_; }
    const char* what() const noexcept override { return "stop requested"; }

  private:
    int signal_;
};

inline void throw_if_stop_requested() {
    if (stop_requested()) throw StopRequested(stop_request_signal());
}

}  // namespace fastrt
