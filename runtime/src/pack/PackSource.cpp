// SPDX-License-Identifier: MIT
// Streamed packs: the header and the manifest read through a ByteSource when the pack is
// opened, each tile when a frame needs it, every range checked before use.
#include "PackStorage.h"

#include <loamap/pack/Bytes.h>
#include <loamap/pack/Format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fcntl.h>
#include <future>
#include <unistd.h>

namespace loamap::pack {

namespace {

class FileSource final : public ByteSource {
  public:
    FileSource(int fd, std::string path) : mFd(fd), mPath(std::move(path)) {}
    ~FileSource() override { ::close(mFd); }
    std::string name() const override { return mPath; }
    void read(std::uint64_t offset, std::uint64_t length, Done done) override {
        if (length > (std::uint64_t(1) << 31))
            return done(fail(ErrorCode::InvalidArgument,
                             "read of " + std::to_string(length) + " bytes at once", mPath));
        std::vector<std::uint8_t> b(static_cast<std::size_t>(length));
        std::size_t got = 0;
        while (got < b.size()) {
            const ssize_t n = ::pread(mFd, b.data() + got, b.size() - got, off_t(offset + got));
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) break;
            got += std::size_t(n);
        }
        if (got != b.size())
            return done(fail(ErrorCode::Truncated,
                             "read " + std::to_string(got) + " of " + std::to_string(length) +
                                 " bytes at " + std::to_string(offset),
                             mPath));
        done(std::move(b));
    }

  private:
    int mFd;
    std::string mPath;
};

} // namespace

Result<std::shared_ptr<ByteSource>> fileSource(const std::string &path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        return fail(ErrorCode::Io, std::string("cannot open: ") + std::strerror(errno), path);
    return std::shared_ptr<ByteSource>(std::make_shared<FileSource>(fd, path));
}

bool PackReader::streamed() const noexcept { return mStorage->source != nullptr; }

void PackReader::fetchTile(std::size_t index, TileDone done) const {
    if (!mStorage->source || index >= mManifest.tiles.size()) {
        auto blob = tileBlob(index);
        if (!blob) return done(tl::unexpected(blob.error()));
        return done(std::vector<std::uint8_t>(blob->begin(), blob->end()));
    }
    const TileEntry &t = mManifest.tiles[index];
    std::uint64_t blobsOffset = 0;
    std::memcpy(&blobsOffset, mStorage->bytes().data() + kHeaderBlobOffset, sizeof blobsOffset);
    const std::uint64_t offset = blobsOffset + t.offset, size = t.size;
    const std::uint32_t crc = t.crc32;
    std::shared_ptr<ByteSource> source = mStorage->source;
    std::string what = "tile " + std::to_string(index) + " (LOA " + std::to_string(t.loa) + ")";
    source->read(offset, size,
                 [source, offset, size, crc, what = std::move(what), path = mPath,
                  done = std::move(done)](ByteSource::Bytes bytes) {
                     if (!bytes) {
                         Error e = bytes.error();
                         e.message = what + ": " + e.message;
                         if (e.path.empty()) e.path = path;
                         return done(tl::unexpected(std::move(e)));
                     }
                     if (bytes->size() != size || crc32(bytes->data(), bytes->size()) != crc) {
                         source->discard(offset, size);
                         return done(fail(
                             ErrorCode::Checksum,
                             what + (bytes->size() != size ? " came short" : " checksum mismatch"),
                             path));
                     }
                     done(std::move(bytes));
                 });
}

namespace {

// One read through `source`, waited for at most `timeoutS` (a late answer is dropped).
ByteSource::Bytes readNow(ByteSource &source, std::uint64_t offset, std::uint64_t length,
                          double timeoutS) {
    auto answer = std::make_shared<std::promise<ByteSource::Bytes>>();
    std::future<ByteSource::Bytes> got = answer->get_future();
    source.read(offset, length, [answer](ByteSource::Bytes b) { answer->set_value(std::move(b)); });
    if (got.wait_for(std::chrono::duration<double>(std::max(timeoutS, 0.0))) !=
        std::future_status::ready)
        return fail(ErrorCode::Io,
                    "no answer within " + std::to_string(int(std::ceil(timeoutS))) + " s",
                    source.name());
    ByteSource::Bytes b = got.get();
    if (b && b->size() != length)
        return fail(ErrorCode::Truncated,
                    "read " + std::to_string(b->size()) + " of " + std::to_string(length) +
                        " bytes at " + std::to_string(offset),
                    source.name());
    return b;
}

} // namespace

Result<PackReader> PackReader::openSource(std::shared_ptr<ByteSource> source, double timeoutS) {
    if (!source) return fail(ErrorCode::InvalidArgument, "no byte source");
    const std::string name = source->name();
    // Bytes that fail their checksum are dropped by the source and read again, twice at most.
    for (int attempt = 0;; ++attempt) {
        auto header = readNow(*source, 0, kHeaderSize, timeoutS);
        if (!header) return tl::unexpected(header.error());
        if (std::memcmp(header->data(), kMagic, sizeof kMagic) != 0)
            return fail(ErrorCode::BadFormat, "not a loamap pack (bad magic)", name);
        std::uint64_t fileSize = 0, manifestOffset = 0, manifestSize = 0;
        std::memcpy(&fileSize, header->data() + 16, 8);
        std::memcpy(&manifestOffset, header->data() + 24, 8);
        std::memcpy(&manifestSize, header->data() + 32, 8);
        const bool headerOk =
            crc32(header->data(), kHeaderCrcOffset) ==
            ByteCursor(std::span(*header).subspan(kHeaderCrcOffset, 4)).get<std::uint32_t>();
        // The header's other checks come in parse(); here only what bounds the next read.
        if (headerOk && (manifestOffset < kHeaderSize || manifestSize > kMaxManifestBytes ||
                         manifestOffset > kHeaderSize + kMaxManifestBytes ||
                         manifestOffset + manifestSize > fileSize))
            return fail(ErrorCode::BadFormat, "manifest range lies outside the file", name);
        Result<PackReader> parsed = fail(ErrorCode::Checksum, "header checksum mismatch", name);
        if (headerOk) {
            const std::uint64_t restSize = manifestOffset + manifestSize - kHeaderSize;
            auto rest = readNow(*source, kHeaderSize, restSize, timeoutS);
            if (!rest) return tl::unexpected(rest.error());
            auto storage = std::make_unique<Storage>();
            storage->owned = std::move(*header);
            storage->owned.insert(storage->owned.end(), rest->begin(), rest->end());
            storage->source = source;
            storage->declared = fileSize;
            parsed = parse(std::move(storage), name);
            if (!parsed && parsed.error().code == ErrorCode::Checksum)
                source->discard(kHeaderSize, restSize);
        }
        if (parsed || parsed.error().code != ErrorCode::Checksum || attempt == 2) return parsed;
        source->discard(0, kHeaderSize);
    }
}

} // namespace loamap::pack
