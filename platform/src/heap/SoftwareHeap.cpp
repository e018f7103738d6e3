// SPDX-License-Identifier: MIT
#include <loamap/platform/SoftwareHeap.h>

#include <cstdlib>
#include <cstring>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace loamap::platform {

bool isSoftwareRasterizer(std::string_view r) {
    for (std::string_view name : {"llvmpipe", "softpipe", "SwiftShader"})
        if (r.find(name) != std::string_view::npos) return true;
    return false;
}

bool keepHeapForSoftwareGl(std::string_view glRenderer) {
    if (!isSoftwareRasterizer(glRenderer)) return false;
    if (const char *e = std::getenv("LOAMAP_HEAP_TRIM"); e && std::strcmp(e, "default") == 0)
        return false;
#if defined(__GLIBC__)
    return mallopt(M_TRIM_THRESHOLD, int(kSoftwareHeapKeepBytes)) == 1;
#else
    return false;
#endif
}

} // namespace loamap::platform
