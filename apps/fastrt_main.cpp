// fastrt: render a scene on this machine's cores (threads only, no MPI).
#include <cstdio>
#include <exception>

#include "app/cli_options.h"
#include "app/console_report.h"
#include "app/local_render.h"

int main(int argc, char** argv) {
    using namespace fastrt;
    CLI::App app("fastrt: a fast adaptive ray tracer (threads on one machine)", "fastrt");
    CliOptions options;
    add_cli_options(app, options);
    if (const std::optional<int> code = parse_command_line(app, argc, argv, "fastrt")) {
        return *code;
    }
    try {
        return run_local(options);
    } catch (const std::exception& e) {
        return report_error("fastrt", e);
    }
}
