// SPDX-License-Identifier: MIT
// loamap-pack: OSM and/or a DEM -> .loapack, in one process. The single place that prints and
// sets the exit code (cli/PackCommand.cpp holds the options, shared with loamap-pack-mpi).
#include "cli/PackCommand.h"

#include <loamap/Args.h>

#include <cstdio>

using namespace loamap;

int main(int argc, char **argv) {
    return tools::runTool(
        "loamap-pack",
        [](int n, char **v) -> Result<int> {
            auto cmd = prep::parsePackCommand(n, v, "loamap-pack");
            if (!cmd) return tl::unexpected(cmd.error());
            if (cmd->help) {
                std::fputs(cmd->usage.c_str(), stdout);
                return 0;
            }
            return prep::runPack(*cmd, prep::Split::local(), "loamap-pack");
        },
        argc, argv);
}
