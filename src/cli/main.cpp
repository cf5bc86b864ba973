// pbrview — real-time PBR material previewer with a reference path tracer.
#include <algorithm>
#include <cstdio>
#include <exception>

#include "cli/command.h"
#include "core/error.h"

namespace pbr::cli {

std::vector<CommandRegistration>& commandRegistry() {
    static std::vector<CommandRegistration> registry;
    return registry;
}

namespace {
int g_exitCode = 0;
}

void setExitCode(int code) {
    g_exitCode = code;
}
int exitCode() {
    return g_exitCode;
}

// The subcommand `pbrview` runs without arguments (cmd_default.cpp decides between the GUI and a
// headless render, or the BSDF report while those do not exist).
void runDefault(CLI::App& app);

}  // namespace pbr::cli

int main(int argc, char** argv) {
    using namespace pbr::cli;
    CLI::App app{
        "pbrview: real-time Disney/GGX material previewer (OpenGL, split-sum IBL) with a CPU\n"
        "reference path tracer sharing the same BSDF source.\n"
        "Run `pbrview SUBCOMMAND --help` for the options of each subcommand."};
    app.set_version_flag("--version", "pbrview 0.1.0");
    app.require_subcommand(0, 1);
    auto& registry = commandRegistry();
    std::sort(registry.begin(), registry.end(),
              [](const auto& a, const auto& b) { return a.order < b.order; });
    try {
        for (const CommandRegistration& command : registry) command.setup(app);
        app.parse(argc, argv);
        if (app.get_subcommands().empty()) runDefault(app);
    } catch (const CLI::ParseError& e) {
        int code = app.exit(e);
        // CLI11 reports usage errors as 105-ish codes; pbrview's contract is 2 for bad input.
        return code == 0 ? 0 : pbr::kExitBadInput;
    } catch (const pbr::Error& e) {
        std::fprintf(stderr, "pbrview: error: %s\n", e.what());
        return e.exitCode();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "pbrview: internal error: %s\n", e.what());
        return 1;
    }
    return exitCode();
}
