// SPDX-License-Identifier: MIT
// The C API tests' renderer over the sample pack.
#pragma once

#include <loamap/loamap.h>

#include <gtest/gtest.h>

namespace loamap::test {

/** A renderer over the sample pack (the pack handle released: the renderer keeps it); null
 *  after a failure it reports. */
inline loamap_renderer *sampleRenderer() {
    loamap_pack *pack = nullptr;
    if (loamap_pack_open(LOAMAP_SAMPLE_PACK, &pack) != LOAMAP_OK) {
        ADD_FAILURE() << loamap_last_error();
        return nullptr;
    }
    loamap_renderer *r = nullptr;
    if (loamap_renderer_create(pack, &r) != LOAMAP_OK) ADD_FAILURE() << loamap_last_error();
    loamap_pack_destroy(pack);
    return r;
}

} // namespace loamap::test
