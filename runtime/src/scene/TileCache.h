// SPDX-License-Identifier: MIT
// Tile residency: decode on worker threads, upload on the render thread, LRU eviction within a
// GPU budget, a CPU budget for decoded tiles waiting for upload. A streamed pack's tiles are
// fetched through its ByteSource first (a few at a time), their checksums checked.
#pragma once

#include "gl/Objects.h"
#include "scene/FeatureRanges.h"

#include <loamap/Result.h>
#include <loamap/pack/PackReader.h>

#include <glm/glm.hpp>

#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <unordered_map>
#include <vector>

namespace loamap {

/** GPU vertex layout of a tile: 20 bytes. */
struct TileVertex {
    float position[3];
    std::int8_t normal[4]; ///< xyz normalized, w = 0
    std::uint32_t featureId;
};
static_assert(sizeof(TileVertex) == 20);

/** One version of a city tile in its index buffer: the tile itself, or a coarser one that far
 *  views draw instead (TileMesh::versions). */
struct TileVersion {
    float toleranceM = 0.0f; ///< how far its outlines may stray from the tile's (0: the tile)
    IndexRange range;
    std::vector<FeatureRun> runs; ///< per-feature index ranges (empty: draw the range whole)
    /** A coarser version: for each run of the tile's own version, the run of the same feature
     *  here, or kNoRun where the feature is within the tolerance of nothing. */
    std::vector<std::uint32_t> fromOwn;
    static constexpr std::uint32_t kNoRun = ~0u;
    /** The tile's own version: for each run, the width on the ground of its feature's road
     *  surface or casing (m; 0: not a road line), the widest where it has several. */
    std::vector<float> lineWidthM;
};

/** A tile decoded on a worker, ready to upload. */
struct DecodedTile {
    std::vector<TileVertex> vertices;
    std::vector<std::uint32_t> indices;
    std::vector<TileVersion> versions; ///< [0] the tile, then coarser ones
    std::size_t bytes() const {
        std::size_t runs = 0;
        for (const TileVersion &v : versions)
            runs += v.runs.size();
        return vertices.size() * sizeof(TileVertex) + indices.size() * 4 +
               runs * sizeof(FeatureRun) +
               (versions.empty() ? 0 : versions[0].lineWidthM.size() * 4);
    }
};

struct GpuTile {
    gl::Mesh mesh;
    /** [0] the tile (all its indices without far versions), then ever coarser versions. */
    std::vector<TileVersion> versions;
    /** The coarsest version that strays at most `maxErrorM` from the tile (the tile at least). */
    const TileVersion &version(double maxErrorM) const {
        std::size_t k = 0;
        while (k + 1 < versions.size() && versions[k + 1].toleranceM <= maxErrorM)
            ++k;
        return versions[k];
    }
    std::size_t bytes = 0;
    // Terrain tiles keep their mesh on the CPU for the step tessellation.
    std::vector<glm::vec3> cpuPositions;
    std::vector<glm::vec3> cpuNormals;
    std::vector<std::uint32_t> cpuIndices;
    std::vector<std::uint32_t> cpuFeatureIds;
};

class TileCache {
  public:
    using ErrorCallback = std::function<void(std::uint32_t, const Error &)>;

    TileCache(std::shared_ptr<const pack::PackReader> pack, int threads);
    ~TileCache();

    void setBudgets(std::size_t gpuBytes, std::size_t cpuBytes);
    void setErrorCallback(ErrorCallback cb) { mOnError = std::move(cb); }
    const ErrorCallback &errorCallback() const { return mOnError; }

    /** Marks `tile` as needed this frame; queues its decode when not resident. Returns the
     *  GPU tile when resident. Render thread only. */
    const GpuTile *request(std::uint32_t tile, std::uint64_t frame);

    /** The GPU tile when resident, else null; changes nothing (no use mark, no decode). */
    const GpuTile *resident(std::uint32_t tile) const {
        return tile < mState.size() && mState[tile] == State::Resident ? mGpu[tile].get() : nullptr;
    }

    /** Uploads up to `maxUploads` decoded tiles (evicting LRU tiles not used in `frame`). */
    void uploadPending(std::uint64_t frame, int maxUploads);

    /** Forgets every GPU tile (inside a gl::ContextLostScope): resident tiles are absent again
     *  and decode once more when asked for; decodes on the way keep going. Render thread. */
    void forgetGpu();
    /** Keeps at most `gpuBytes` of GPU tiles (least recently used go first) and `cpuBytes` of
     *  decoded tiles waiting for upload (the rest decode again when asked for). Render thread. */
    void trim(std::size_t gpuBytes, std::size_t cpuBytes);

    std::size_t gpuBytes() const { return mGpuBytes; }
    std::size_t cpuBytes() const;
    std::uint32_t failedCount() const { return mFailed; }
    /** Tiles evicted from the GPU so far (render thread). */
    std::uint64_t evictedCount() const { return mEvicted; }
    /** Tile decodes finished so far (any thread). */
    std::uint64_t decodedCount() const;
    bool hasFailed(std::uint32_t tile) const { return mState[tile] == State::Failed; }
    /** True while decodes are queued or running. */
    bool busy() const;

  private:
    enum class State : std::uint8_t { Absent, Queued, Resident, Failed };
    void worker();
    /** A decode's result into the done list (within the CPU budget), under the lock. */
    void finish(std::uint32_t tile, Result<DecodedTile> result);
    /** Without workers: decodes up to `maxTiles` queued tiles on the calling thread. */
    void decodeHere(int maxTiles);
    void evictFor(std::size_t bytes, std::uint64_t frame);
    /** Streamed packs: starts fetches of wanted tiles (render thread). */
    void fetchMore();
    /** Evicts the least recently used resident tile last used before `frame`; false if none. */
    bool evictOldest(std::uint64_t frame);

    std::shared_ptr<const pack::PackReader> mPack;
    std::vector<State> mState;
    std::vector<std::uint64_t> mLastUsed;
    std::vector<std::unique_ptr<GpuTile>> mGpu;
    std::size_t mGpuBytes = 0;
    std::uint32_t mFailed = 0;
    std::uint64_t mEvicted = 0;
    std::uint64_t mDecoded = 0; // under mMutex
    ErrorCallback mOnError;

    // Shared with workers (under mMutex).
    std::size_t mGpuBudget = 256u << 20;
    std::size_t mCpuBudget = 128u << 20;
    mutable std::mutex mMutex;
    std::condition_variable mWake;
    struct Job {
        std::uint32_t tile;
        std::vector<std::uint8_t> bytes; ///< a streamed tile's, checked; else empty
    };
    std::deque<Job> mQueue;
    // Streamed packs: tiles to fetch, fetches out (at most kMaxFetches), checksum retries.
    static constexpr int kMaxFetches = 8, kMaxRefetches = 2;
    std::deque<std::uint32_t> mWanted;
    int mFetching = 0;
    std::unordered_map<std::uint32_t, int> mRefetches;
    std::vector<std::pair<std::uint32_t, Result<DecodedTile>>> mDone;
    std::vector<std::uint32_t> mDropped;
    std::size_t mDoneBytes = 0;
    int mRunning = 0;
    bool mStop = false;
    std::vector<std::thread> mThreads;
};

} // namespace loamap
