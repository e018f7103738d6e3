// SPDX-License-Identifier: MIT
#pragma once

#include <loamap/MapRenderer.h>
#include <loamap/Result.h>

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace loamap {

struct PackStoreOptions {
    /** The most bytes the folder's packs may take; installing beyond it removes the packs shown
     *  least recently (never one shown now). */
    std::uint64_t diskBudgetBytes = std::uint64_t(4) << 30;
    /** A pack is shown while its extent comes within this distance of the camera's look-at (m). */
    double reachM = 10000.0;
};

/**
 * A folder of packs, one per region (the file `REGION.loapack`), for an app that downloads
 * regions: within a disk budget, shown on a renderer as the camera needs them (sync), replaced
 * atomically (install writes a new file beside the old and renames it over; a renderer showing
 * the old one swaps to the new on its next sync, between two frames).
 *
 * The store's packs are read with pread (pack::fileSource), never memory-mapped: a file cut
 * short or rewritten under a running renderer gives read errors or failed checksums (reported
 * as bad tiles), never a crash; the next sync opens it again once it is whole.
 *
 * The renderer's first pack is the app's (its frame of reference); a store region of the same
 * file is not shown twice. Thread rules: sync on the render thread, between frames; install on
 * any thread, but not two at once.
 */
class PackStore {
  public:
    /** Opens (creates) the folder. Errors name it. */
    static Result<std::unique_ptr<PackStore>> open(const std::string &folder,
                                                   const PackStoreOptions &options = {});
    ~PackStore();

    /** The regions in the folder now, in name order. */
    std::vector<std::string> regions() const;
    /** The bytes the folder's packs take now. */
    std::uint64_t diskBytes() const;

    /**
     * Puts `bytes` in the folder as `region` (letters, digits, '-', '_', '.'; up to 128), through
     * a temporary file and a rename. The bytes must be a valid pack (else nothing is written).
     * Packs shown least recently are removed first to stay within the budget; a pack that does
     * not fit even then is refused. Errors name the region and the problem.
     */
    Result<void> install(const std::string &region, std::span<const std::uint8_t> bytes);

    /**
     * Shows on `map` the regions within reach of its camera's look-at, swaps in those replaced
     * on disk since the last sync, stops showing those out of reach or gone. A file that does not
     * open (half written, not a pack) is left as it was and listed in problems(). Returns whether
     * the packs shown changed. Render thread, between frames.
     */
    Result<bool> sync(MapRenderer &map);
    /** The regions shown by the last sync. */
    std::vector<std::string> shown() const;
    /** What the last sync could not open: "REGION: message". */
    const std::vector<std::string> &problems() const noexcept;

  private:
    struct Impl;
    explicit PackStore(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> mImpl;
};

} // namespace loamap
