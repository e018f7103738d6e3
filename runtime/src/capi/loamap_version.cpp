// SPDX-License-Identifier: MIT
// The library's version, from the CMake project (the shared library's soname follows it).
#include <loamap/loamap.h>

#ifndef LOAMAP_VERSION_STRING
#define LOAMAP_VERSION_STRING "unknown"
#endif

extern "C" const char *loamap_version(void) { return LOAMAP_VERSION_STRING; }
