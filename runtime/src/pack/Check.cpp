// SPDX-License-Identifier: MIT
#include <loamap/Check.h>

#include <cstdio>
#include <cstdlib>

namespace loamap::detail {

void checkFailed(const char *condition, const char *message, const char *file, int line) noexcept {
    std::fprintf(stderr, "%s:%d: check failed: %s: %s\n", file, line, condition,
                 message ? message : "");
    std::fflush(stderr);
    std::abort();
}

} // namespace loamap::detail
