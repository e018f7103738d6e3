// SPDX-License-Identifier: MIT
// The one place the tools print errors and set their exit code (STYLE.md section 4).
#pragma once

#include <loamap/Result.h>

#include <cstdio>

namespace loamap::tools {

/** Runs `run(argc, argv)`; prints "<name>: error: <file>: <message>" and returns 1 on error,
 *  else the exit code `run` returned. */
template <typename F> int runTool(const char *name, F &&run, int argc, char **argv) {
    Result<int> r = run(argc, argv);
    if (!r) {
        std::fprintf(stderr, "%s: error: %s\n", name, r.error().describe().c_str());
        return 1;
    }
    return *r;
}

} // namespace loamap::tools
