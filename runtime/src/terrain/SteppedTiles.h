// SPDX-License-Identifier: MIT
// The stepped terrain meshes (thesis ch. 5): one CPU tessellation per resident terrain tile,
// rebuilt when its isovalues or its source tile change, kept on the GPU.
#pragma once

#include "gl/Objects.h"
#include "scene/TileCache.h"

#include <loamap/Isocontours.h>

#include <cstdint>
#include <memory>
#include <unordered_map>

namespace loamap {

class SteppedTiles {
  public:
    struct Mesh {
        gl::Mesh mesh;
        double baseM = 0.0, stepM = 0.0;
        int indexEvery = 0;
        const GpuTile *source = nullptr;
        std::vector<ContourAnchor> anchors; ///< where its index contours get altitude labels
    };
    /** The stepped mesh of terrain tile `tile` (resident as `gpu`) for `iso`; tessellates when
     *  needed and adds the CPU time to `tessellationMs`. */
    const Mesh &meshFor(std::uint32_t tile, const GpuTile &gpu, const Isovalues &iso,
                        int indexEvery, double &tessellationMs);
    /** Drops every mesh (the tiles they came from were released). */
    void clear() { mMeshes.clear(); }

  private:
    std::unordered_map<std::uint32_t, std::unique_ptr<Mesh>> mMeshes;
};

} // namespace loamap
