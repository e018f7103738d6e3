// SPDX-License-Identifier: MIT
// The C API's pack store (loamap::PackStore).
#include "capi/CApi.h"

#include <loamap/PackStore.h>

#include <cmath>

using namespace loamap_capi;

struct loamap_store {
    std::unique_ptr<loamap::PackStore> store;
};

extern "C" {

loamap_status loamap_store_open(const char *folder, uint64_t disk_budget_bytes, double reach_m,
                                loamap_store **out) {
    if (!out) return invalid("out is NULL");
    *out = nullptr;
    if (!folder || !*folder) return invalid("folder is NULL or empty");
    if (!(reach_m >= 0.0) || !std::isfinite(reach_m)) return invalid("reach_m must be >= 0");
    return guarded([&] {
        loamap::PackStoreOptions o;
        if (disk_budget_bytes > 0) o.diskBudgetBytes = disk_budget_bytes;
        if (reach_m > 0.0) o.reachM = reach_m;
        auto s = loamap::PackStore::open(folder, o);
        if (!s) return failWith(s.error());
        *out = new loamap_store{std::move(*s)};
        return LOAMAP_OK;
    });
}

void loamap_store_destroy(loamap_store *s) { delete s; }

loamap_status loamap_store_install(loamap_store *s, const char *region, const uint8_t *bytes,
                                   size_t size) {
    if (!s || !region || (!bytes && size > 0)) return invalid("NULL argument");
    return guarded([&] {
        auto ok = s->store->install(region, {bytes, size});
        return ok ? LOAMAP_OK : failWith(ok.error());
    });
}

loamap_status loamap_store_sync(loamap_store *s, loamap_renderer *r, int *changed) {
    if (!s || !r) return invalid("NULL argument");
    return guarded([&] {
        auto c = s->store->sync(*r->map);
        if (!c) return failWith(c.error());
        if (changed) *changed = *c ? 1 : 0;
        return LOAMAP_OK;
    });
}

} // extern "C"
