// SPDX-License-Identifier: MIT
// The command line of loamap-pack and loamap-pack-mpi: one set of options, one summary.
#pragma once

#include "pipeline/pipeline.h"

#include <string>

namespace loamap::prep {

struct PackCommand {
    std::string input, output, reportPath;
    Settings settings;
    bool quiet = false;
    bool help = false;
    std::string usage; ///< set with help
};

/** Parses the options of `tool` (its name in the usage text). Bad options are an
 *  InvalidArgument error naming the option. */
Result<PackCommand> parsePackCommand(int argc, char **argv, const char *tool);

/** Builds the pack of `cmd` on the ranks of `split` (rank 0 writes it and prints progress and
 *  the summary as `tool`); returns the exit code. */
Result<int> runPack(const PackCommand &cmd, const Split &split, const char *tool);

} // namespace loamap::prep
