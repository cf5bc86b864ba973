// command.h — how a subcommand plugs into `pbrview`: one file cmd_<name>.cpp per subcommand,
// registering itself with PBR_REGISTER_COMMAND. The files are compiled straight into the
// executable (not a static library), so the registrars always run.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace pbr::cli {

// Adds the subcommand (and its callback) to the application. The callback throws pbr::Error for
// bad input; main() turns that into a message and its exit code. A callback that wants another
// exit code than 0 sets it with setExitCode().
using CommandSetup = std::function<void(CLI::App& app)>;

struct CommandRegistration {
    std::string name;
    int order;  // position in --help
    CommandSetup setup;
};

std::vector<CommandRegistration>& commandRegistry();

struct CommandRegistrar {
    CommandRegistrar(std::string name, int order, CommandSetup setup) {
        commandRegistry().push_back({std::move(name), order, std::move(setup)});
    }
};

void setExitCode(int code);
int exitCode();

// --refine of render and compare (raster::RenderSettings::refinePasses).
inline const char* const kRefineHelp =
    "the refined frame, as the GUI shows once the view stands still: the exact GGX specular and "
    "clearcoat lobes, importance sampled (1024 samples in 64 passes), instead of their "
    "split-sum reads (default: the live split-sum frame)";

// The --no-cache flag's help, the same for every subcommand that bakes an environment.
inline const char* const kNoCacheHelp =
    "do not read or write the on-disk IBL cache ($XDG_CACHE_HOME/pbrview, else "
    "~/.cache/pbrview; PBRVIEW_NO_CACHE=1 does the same)";

}  // namespace pbr::cli

#define PBR_REGISTER_COMMAND(name, order, setup) \
    static ::pbr::cli::CommandRegistrar pbr_command_registrar_##name(#name, order, setup)
