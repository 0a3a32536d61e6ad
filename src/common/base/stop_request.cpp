#include "common/base/stop_request.h"

#include <atomic>

namespace fastrt {
namespace {

// Lock-free, so storing from a signal handler is defined behaviour.
std::atomic<int> g_stop_signal{0};
static_assert(std::atomic<int>::is_always_lock_free);

}  // namespace

void request_stop(int signal) noexcept {
    if (signal == 0) return;
    int expected = 0;
    g_stop_signal.compare_exchange_strong(expected, signal, std::memory_order_relaxed);
}

bool stop_requested() noexcept {
    return g_stop_signal.load(std::memory_order_relaxed) != 0;
}

int stop_request_signal() noexcept {
    return g_stop_signal.load(std::memory_order_relaxed);
}

void clear_stop_request() noexcept {
    g_stop_signal.store(0, std::memory_order_relaxed);
}

}  // namespace fastrt
