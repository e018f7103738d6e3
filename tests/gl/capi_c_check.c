/* SPDX-License-Identifier: MIT */
/* Compiled as C: proves loamap.h is valid C for JNI/Swift hosts. */
#include <loamap/loamap.h>

int loamap_c_header_check(void) {
    loamap_pack *pack = 0;
    loamap_status s = loamap_pack_open(0, &pack); /* NULL path: a status, not a crash */
    return (s == LOAMAP_ERROR_INVALID_ARGUMENT && pack == 0) ? 0 : 1;
}
