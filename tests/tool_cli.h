// tool_cli.h — the command line of the test tools (pbr_reference, pbr_regression), through CLI11
// as pbrview's own commands: --help prints the usage and exits 0, bad usage is a pbr::Error
// (exit 2) that names the modes.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

#include <CLI/CLI.hpp>

#include "core/error.h"

namespace pbr::test {

inline void parseToolArgs(CLI::App& app, int argc, char** argv, const std::string& modes) {
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        std::fputs(app.help().c_str(), stdout);
        std::exit(0);
    } catch (const CLI::ParseError& e) {
        throw Error(std::string(e.what()) + " (modes: " + modes + ")");
    }
}

}  // namespace pbr::test
