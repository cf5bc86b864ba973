// What `pbrview` does with no subcommand. Until the rasterizer lands it prints the BSDF report
// for the default material (README says so).
#include <cstdio>

#include "cli/command.h"

namespace pbr::cli {

void runDefault(CLI::App& app) {
    std::printf("pbrview: no subcommand given; printing the BSDF report of the default material\n"
                "(run `pbrview --help` for all subcommands)\n\n");
    CLI::App* brdf = app.get_subcommand("brdf");
    brdf->parse(std::vector<std::string>{});
}

}  // namespace pbr::cli
