// SPDX-License-Identifier: MIT
#include "TileCache.h"

#include "codec/TileCodec.h"
#include "gl/GlCheck.h"
#include "gl/Interface.h"

#include <algorithm>
#include <cmath>

namespace loamap {

namespace {

std::int8_t packNormal(float v) {
    return static_cast<std::int8_t>(std::lround(std::clamp(v, -1.0f, 1.0f) * 127.0f));
}

// `bytes`: a streamed tile's, checked by fetchTile; empty: the pack's own, from memory.
Result<DecodedTile> decode(const pack::PackReader &pack, std::uint32_t index,
                           const std::vector<std::uint8_t> &bytes) {
    auto blob =
        pack.streamed() ? Result<std::span<const std::uint8_t>>(bytes) : pack.tileBlob(index);
    if (!blob) return tl::unexpected(blob.error());
    const pack::TileEntry &entry = pack.manifest().tiles[index];
    const bool city = entry.loa != pack::kTerrainLoa;
    // Tiles shown beyond LOA0's range get the coarser versions far views draw.
    auto mesh = decodeTile(*blob, {.farVersions = city && entry.lastLoa >= 1});
    if (!mesh) {
        Error e = mesh.error();
        e.message = "tile " + std::to_string(index) + ": " + e.message;
        e.path = pack.path();
        return tl::unexpected(e);
    }
    DecodedTile t;
    t.vertices.resize(mesh->positions.size());
    for (std::size_t i = 0; i < t.vertices.size(); ++i) {
        TileVertex &v = t.vertices[i];
        for (int c = 0; c < 3; ++c)
            v.position[c] = mesh->positions[i][c], v.normal[c] = packNormal(mesh->normals[i][c]);
        v.normal[3] = 0;
        v.featureId = mesh->featureIds[i];
    }
    t.versions.push_back({0.0f, {0, std::uint32_t(mesh->ownIndexCount())}, {}, {}, {}});
    t.indices = std::move(mesh->indices);
    for (const TileMesh::Version &v : mesh->versions)
        t.versions.push_back({v.toleranceM, {v.first, v.count}, {}, {}, {}});
    if (city)
        for (TileVersion &v : t.versions) {
            v.runs = featureRuns(
                std::span(t.indices).subspan(v.range.first, v.range.count), [&](std::uint32_t k) {
                    return k < t.vertices.size() ? t.vertices[k].featureId : 0xFFFFFFFFu;
                });
            for (FeatureRun &r : v.runs)
                r.range.first += v.range.first;
        }
    const std::vector<FeatureRun> &own = t.versions.front().runs;
    if (!mesh->lineWidthsM.empty() && !own.empty()) {
        std::unordered_map<std::uint32_t, float> widest;
        for (const auto &[id, w] : mesh->lineWidthsM)
            widest[id] = std::max(widest[id], w);
        std::vector<float> &widths = t.versions.front().lineWidthM;
        widths.reserve(own.size());
        for (const FeatureRun &r : own) {
            const auto it = widest.find(r.feature);
            widths.push_back(it == widest.end() ? 0.0f : it->second);
        }
    }
    for (std::size_t k = 1; k < t.versions.size() && !own.empty(); ++k) {
        TileVersion &v = t.versions[k];
        if (v.runs.empty()) continue; // drawn whole: no feature is chosen apart
        std::unordered_map<std::uint32_t, std::uint32_t> at;
        for (std::uint32_t i = 0; i < v.runs.size(); ++i)
            at.try_emplace(v.runs[i].feature, i);
        v.fromOwn.reserve(own.size());
        for (const FeatureRun &r : own) {
            const auto it = at.find(r.feature);
            v.fromOwn.push_back(it == at.end() ? TileVersion::kNoRun : it->second);
        }
    }
    return t;
}

} // namespace

TileCache::TileCache(std::shared_ptr<const pack::PackReader> pack, int threads)
    : mPack(std::move(pack)) {
    const std::size_t n = mPack->manifest().tiles.size();
    mState.assign(n, State::Absent);
    mLastUsed.assign(n, 0);
    mGpu.resize(n);
#if defined(__EMSCRIPTEN__) && !defined(__EMSCRIPTEN_PTHREADS__)
    threads = 0; // a browser page without cross-origin isolation has no threads
#endif
    for (int i = 0; i < threads; ++i)
        mThreads.emplace_back([this] { worker(); });
}

TileCache::~TileCache() {
    {
        std::unique_lock lock(mMutex);
        mStop = true;
        // A fetch's answer comes once, in bounded time (ByteSource): wait for those out.
        mWake.wait(lock, [this] { return mFetching == 0; });
    }
    mWake.notify_all();
    for (auto &t : mThreads)
        t.join();
}

void TileCache::setBudgets(std::size_t gpuBytes, std::size_t cpuBytes) {
    std::lock_guard lock(mMutex);
    mGpuBudget = gpuBytes;
    mCpuBudget = cpuBytes;
}

void TileCache::worker() {
    for (;;) {
        std::uint32_t tile = 0;
        std::vector<std::uint8_t> bytes;
        {
            std::unique_lock lock(mMutex);
            mWake.wait(lock, [this] { return mStop || !mQueue.empty(); });
            if (mStop) return;
            tile = mQueue.front().tile;
            bytes = std::move(mQueue.front().bytes);
            mQueue.pop_front();
            ++mRunning;
        }
        finish(tile, decode(*mPack, tile, bytes));
    }
}

void TileCache::finish(std::uint32_t tile, Result<DecodedTile> result) {
    std::lock_guard lock(mMutex);
    --mRunning;
    ++mDecoded;
    const std::size_t bytes = result ? result->bytes() : 0;
    if (bytes > mCpuBudget || bytes > mGpuBudget) {
        result = fail(ErrorCode::Unsupported,
                      "tile " + std::to_string(tile) + " (" + std::to_string(bytes) +
                          " bytes) exceeds the memory budget",
                      mPack->path());
    } else if (mDoneBytes + bytes > mCpuBudget) {
        mDropped.push_back(tile); // no room now: decoded again when asked for again
        return;
    } else {
        mDoneBytes += bytes;
    }
    mDone.emplace_back(tile, std::move(result));
}

void TileCache::decodeHere(int maxTiles) {
    for (int i = 0; i < maxTiles; ++i) {
        std::uint32_t tile = 0;
        std::vector<std::uint8_t> bytes;
        {
            std::lock_guard lock(mMutex);
            if (mQueue.empty()) return;
            tile = mQueue.front().tile;
            bytes = std::move(mQueue.front().bytes);
            mQueue.pop_front();
            ++mRunning;
        }
        finish(tile, decode(*mPack, tile, bytes));
    }
}

const GpuTile *TileCache::request(std::uint32_t tile, std::uint64_t frame) {
    mLastUsed[tile] = frame;
    switch (mState[tile]) {
    case State::Resident:
        return mGpu[tile].get();
    case State::Absent: {
        mState[tile] = State::Queued;
        {
            std::lock_guard lock(mMutex);
            if (mPack->streamed())
                mWanted.push_back(tile); // fetched first (fetchMore)
            else
                mQueue.push_back({tile, {}});
        }
        mWake.notify_one();
        return nullptr;
    }
    default:
        return nullptr;
    }
}

std::size_t TileCache::cpuBytes() const {
    std::lock_guard lock(mMutex);
    return mDoneBytes;
}

bool TileCache::busy() const {
    std::lock_guard lock(mMutex);
    return !mQueue.empty() || mRunning > 0 || !mDone.empty() || !mWanted.empty() || mFetching > 0;
}

void TileCache::fetchMore() {
    std::vector<std::uint32_t> start;
    {
        std::lock_guard lock(mMutex);
        while (!mWanted.empty() && mFetching < kMaxFetches) {
            start.push_back(mWanted.front());
            mWanted.pop_front();
            ++mFetching;
        }
    }
    for (const std::uint32_t tile : start)
        mPack->fetchTile(tile, [this, tile](Result<std::vector<std::uint8_t>> bytes) {
            {
                std::lock_guard lock(mMutex);
                --mFetching;
                if (!mStop) {
                    if (bytes) {
                        mQueue.push_back({tile, std::move(*bytes)});
                    } else if (bytes.error().code == ErrorCode::Checksum &&
                               mRefetches[tile] < kMaxRefetches) {
                        ++mRefetches[tile]; // the source dropped its copy: fetch anew
                        mWanted.push_back(tile);
                    } else {
                        mDone.emplace_back(tile, tl::unexpected(bytes.error()));
                    }
                }
            }
            mWake.notify_all();
        });
}

std::uint64_t TileCache::decodedCount() const {
    std::lock_guard lock(mMutex);
    return mDecoded;
}

bool TileCache::evictOldest(std::uint64_t frame) {
    std::uint32_t victim = 0;
    std::uint64_t oldest = frame;
    for (std::uint32_t i = 0; i < mState.size(); ++i)
        if (mState[i] == State::Resident && mLastUsed[i] < oldest)
            oldest = mLastUsed[i], victim = i + 1;
    if (victim == 0) return false;
    --victim;
    mGpuBytes -= mGpu[victim]->bytes;
    mGpu[victim].reset(); // GL names freed here, on the render thread
    mState[victim] = State::Absent;
    ++mEvicted;
    return true;
}

void TileCache::evictFor(std::size_t bytes, std::uint64_t frame) {
    // Least recently used resident tiles that this frame does not need.
    while (mGpuBytes + bytes > mGpuBudget && evictOldest(frame)) {
    }
}

void TileCache::trim(std::size_t gpuBytes, std::size_t cpuBytes) {
    while (mGpuBytes > gpuBytes && evictOldest(~0ull)) {
    }
    std::lock_guard lock(mMutex);
    while (mDoneBytes > cpuBytes && !mDone.empty()) {
        auto &[tile, result] = mDone.back();
        if (result) mDoneBytes -= result->bytes();
        mState[tile] = State::Absent; // asked for again, decoded again
        mDone.pop_back();
    }
}

void TileCache::forgetGpu() {
    for (std::uint32_t i = 0; i < mState.size(); ++i)
        if (mState[i] == State::Resident) mGpu[i].reset(), mState[i] = State::Absent;
    mGpuBytes = 0;
}

void TileCache::uploadPending(std::uint64_t frame, int maxUploads) {
    if (mPack->streamed()) fetchMore();
    if (mThreads.empty()) decodeHere(std::max(1, maxUploads)); // no workers: on this thread
    std::vector<std::pair<std::uint32_t, Result<DecodedTile>>> done;
    {
        std::lock_guard lock(mMutex);
        // Take at most maxUploads; the rest wait (their bytes count against the CPU budget).
        const std::size_t take =
            std::min<std::size_t>(mDone.size(), std::size_t(std::max(1, maxUploads)));
        done.assign(std::make_move_iterator(mDone.begin()),
                    std::make_move_iterator(mDone.begin() + long(take)));
        mDone.erase(mDone.begin(), mDone.begin() + long(take));
        for (auto &[t, r] : done)
            mDoneBytes -= r ? r->bytes() : 0;
        // Decodes the workers could not keep within the CPU budget: ask again later.
        for (std::uint32_t t : mDropped)
            mState[t] = State::Absent;
        mDropped.clear();
    }
    for (auto &[tile, result] : done) {
        if (!result) {
            mState[tile] = State::Failed;
            ++mFailed;
            if (mOnError) mOnError(tile, result.error());
            continue;
        }
        const std::size_t bytes = result->bytes();
        evictFor(bytes, frame);
        if (mGpuBytes + bytes > mGpuBudget) {
            mState[tile] = State::Absent; // everything resident is needed now; retry later
            continue;
        }
        auto gpu = std::make_unique<GpuTile>();
        constexpr gl::VertexAttribute layout[] = {
            {gl::kAttrPosition, 3, GL_FLOAT, offsetof(TileVertex, position)},
            {gl::kAttrNormal, 3, GL_BYTE, offsetof(TileVertex, normal), gl::VertexRead::Normalized},
            {gl::kAttrFeature, 1, GL_UNSIGNED_INT, offsetof(TileVertex, featureId),
             gl::VertexRead::Integer}};
        gpu->mesh.upload(result->vertices, layout, result->indices);
        gpu->versions = std::move(result->versions);
        if (mPack->manifest().tiles[tile].loa == pack::kTerrainLoa) {
            for (const TileVertex &v : result->vertices) {
                gpu->cpuPositions.emplace_back(v.position[0], v.position[1], v.position[2]);
                gpu->cpuNormals.push_back(
                    glm::normalize(glm::vec3(v.normal[0], v.normal[1], v.normal[2]) / 127.0f));
                gpu->cpuFeatureIds.push_back(v.featureId);
            }
            gpu->cpuIndices = result->indices;
        }
        gpu->bytes = bytes;
        mGpuBytes += bytes;
        mGpu[tile] = std::move(gpu);
        mState[tile] = State::Resident;
    }
}

} // namespace loamap
