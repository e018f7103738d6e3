// SPDX-License-Identifier: MIT
// The C API's streamed packs: the app's read callback as a pack::ByteSource.
#include "capi/CApi.h"

#include <loamap/pack/ByteSource.h>

#include <cmath>
#include <cstring>

using namespace loamap_capi;

struct loamap_read {
    loamap::pack::ByteSource::Done done;
    std::uint64_t length = 0;
    std::string name;
};

namespace {

class CallbackSource final : public loamap::pack::ByteSource {
  public:
    CallbackSource(loamap_read_fn fn, void *user, std::string name)
        : mFn(fn), mUser(user), mName(std::move(name)) {}
    std::string name() const override { return mName; }
    void read(std::uint64_t offset, std::uint64_t length, Done done) override {
        auto *r = new loamap_read{std::move(done), length, mName}; // freed by loamap_read_done
        mFn(mUser, offset, length, r);
    }

  private:
    loamap_read_fn mFn;
    void *mUser;
    std::string mName;
};

} // namespace

extern "C" {

void loamap_read_done(loamap_read *read, loamap_status status, const uint8_t *bytes, size_t size,
                      const char *message) {
    if (!read) return;
    std::unique_ptr<loamap_read> r(read);
    if (status != LOAMAP_OK) {
        r->done(loamap::fail(loamap::ErrorCode::Io, message ? message : "the app's read failed",
                             r->name));
    } else if (size != r->length || (!bytes && size > 0)) {
        r->done(loamap::fail(loamap::ErrorCode::Truncated,
                             "the app's read gave " + std::to_string(size) + " of " +
                                 std::to_string(r->length) + " bytes",
                             r->name));
    } else {
        r->done(std::vector<std::uint8_t>(bytes, bytes + size));
    }
}

loamap_status loamap_pack_open_stream(loamap_read_fn read, void *user, const char *name,
                                      double timeout_s, loamap_pack **out) {
    if (!out) return invalid("out is NULL");
    *out = nullptr;
    if (!read) return invalid("read is NULL");
    if (!(timeout_s > 0.0) || !std::isfinite(timeout_s)) return invalid("timeout_s must be > 0");
    return guarded([&] {
        auto r = loamap::pack::PackReader::openSource(
            std::make_shared<CallbackSource>(read, user, name ? name : "pack (stream)"), timeout_s);
        if (!r) return failWith(r.error());
        *out = new loamap_pack{std::make_shared<const loamap::pack::PackReader>(std::move(*r))};
        return LOAMAP_OK;
    });
}

} // extern "C"
