// SPDX-License-Identifier: MIT
// Terrain quadtree LOD: refine while a grid cell of a tile covers more than the pixel error,
// and only once every child is resident (else draw the parent and ask for the children).
// Residency is asked through a callback, so the selection is pure and testable without GL.
#pragma once

#include "view/Culling.h"

#include <loamap/pack/Manifest.h>

#include <cstdint>
#include <functional>
#include <map>
#include <tuple>
#include <vector>

namespace loamap {

class TerrainLod {
  public:
    explicit TerrainLod(const pack::Manifest &manifest);
    bool empty() const noexcept { return mRoots.empty(); }

    struct View {
        glm::dvec3 eyeEnu;
        double fovYDeg;
        int heightPx;
        double pixelError;
        const Frustum *frustum;
        const Bend *bend;
    };
    /** Asks for a tile; true when it is resident (drawable now). */
    using Request = std::function<bool(std::uint32_t tile)>;
    /** Skips tiles that failed to decode. */
    using Failed = std::function<bool(std::uint32_t tile)>;

    struct Selection {
        std::vector<std::uint32_t> tiles; ///< resident tiles to draw
        std::uint32_t needed = 0;         ///< tiles the view needs (drawn or not)
    };
    Selection select(const View &view, const Request &request, const Failed &failed) const;

  private:
    void visit(std::uint32_t tile, const View &v, const Request &request, const Failed &failed,
               Selection &out) const;

    const pack::Manifest &mManifest;
    std::map<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>, std::uint32_t>
        mTile; // (level, x, y)
    std::vector<std::uint32_t> mRoots;
    std::uint32_t mMaxLevel = 0;
};

} // namespace loamap
