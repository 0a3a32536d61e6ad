// SIGTERM, SIGINT and SIGUSR1 (what SLURM sends before a time limit) ask for a clean stop:
// the handler only records the request (common/base/stop_request.h); loading, encoding and
// rendering poll it and throw StopRequested, which the programs turn into exit 3.
#pragma once

namespace fastrt {

void install_stop_signal_handlers();

// The signal that asked for a stop, or 0.
int stop_signal();

// "SIGTERM" etc.
const char* signal_name(int signal);

}  // namespace fastrt
