// SPDX-License-Identifier: MIT
#pragma once

#include <loamap/Result.h>
#include <loamap/pack/ByteSource.h>
#include <loamap/pack/Manifest.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace loamap::pack {

/**
 * A pack opened for reading: the validated manifest plus access to tile blobs.
 * Every offset, size and count is validated before use; nothing here reads out of bounds or
 * throws, whatever the bytes are (packs come from the network).
 * Thread rules: const methods may be called from any thread concurrently.
 */
class PackReader {
  public:
    /** Opens `path` (memory-mapped). Errors name the file and the problem. */
    static Result<PackReader> open(const std::string &path);
    /** Maps `length` bytes at `offset` of the open file `fd` (not closed, not needed after
     *  the call): a pack stored uncompressed inside another file, as in an Android APK
     *  (AAsset_openFileDescriptor64). `name` is used in messages. */
    static Result<PackReader> openFd(int fd, std::uint64_t offset, std::uint64_t length,
                                     std::string name);
    /** Opens a pack streamed through `source`: the header and the manifest are read now
     *  (waiting at most `timeoutS` for each), tiles later through fetchTile as frames need
     *  them. Errors name the source. */
    static Result<PackReader> openSource(std::shared_ptr<ByteSource> source,
                                         double timeoutS = 30.0);
    /** Parses a pack held in memory (copied). `name` is used in messages. */
    static Result<PackReader> fromBytes(std::vector<std::uint8_t> bytes,
                                        std::string name = "<memory>");

    PackReader(PackReader &&) noexcept;
    PackReader &operator=(PackReader &&) noexcept;
    ~PackReader();

    const Manifest &manifest() const noexcept { return mManifest; }
    const std::string &path() const noexcept { return mPath; }

    /**
     * The bytes of tile `index` after checking its CRC-32. The span lives as long as the
     * reader. Checksum errors name the tile.
     */
    Result<std::span<const std::uint8_t>> tileBlob(std::size_t index) const;

    /** Whether the tiles come through a ByteSource (openSource): only fetchTile reads them. */
    bool streamed() const noexcept;
    using TileDone = std::function<void(Result<std::vector<std::uint8_t>>)>;
    /** The bytes of tile `index` after checking their size and CRC-32, to `done` (called once,
     *  on any thread): from the source of a streamed pack (a checksum failure discards the
     *  source's copy), else at once from memory. */
    void fetchTile(std::size_t index, TileDone done) const;

  private:
    struct Storage;
    PackReader(std::unique_ptr<Storage> storage, Manifest manifest, std::string path);
    static Result<PackReader> parse(std::unique_ptr<Storage> storage, std::string path);
    std::unique_ptr<Storage> mStorage;
    Manifest mManifest;
    std::string mPath;
};

} // namespace loamap::pack
