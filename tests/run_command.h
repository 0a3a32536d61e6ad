// A shell command line run to its end, for the tests that drive the real programs.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace fastrt::testing {

struct CommandResult {
    int exit_code = -1;  // -1: could not start, or killed by a signal
    std::string output;  // what the command wrote to its stdout
};

inline CommandResult run_command(const std::string& cmd) {
    CommandResult r;
    FILE* pipe = popen(cmd.c_str(), "r");
    if (pipe == nullptr) return r;
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) r.output.append(buf, n);
    const int status = pclose(pipe);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

}  // namespace fastrt::testing
