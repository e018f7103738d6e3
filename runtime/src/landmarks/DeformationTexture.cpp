// SPDX-License-Identifier: MIT
#include "DeformationTexture.h"

#include "gl/Interface.h"

#include <algorithm>
#include <unordered_map>

namespace loamap {

DeformationTexture::DeformationTexture(std::uint32_t idCount) {
    mRows = std::max(1, int(idCount + LOAMAP_FEATURE_TEX_WIDTH - 1) / LOAMAP_FEATURE_TEX_WIDTH);
    mTexels.assign(std::size_t(mRows) * LOAMAP_FEATURE_TEX_WIDTH * 4, 0.0f);
    for (std::size_t i = 0; i < mTexels.size(); i += 4)
        mTexels[i + 2] = 1.0f;
    mDirtyLo = 0, mDirtyHi = mRows - 1;
}

void DeformationTexture::mark(std::uint32_t id) {
    mDirtyLo = std::min(mDirtyLo, int(id) / LOAMAP_FEATURE_TEX_WIDTH);
    mDirtyHi = std::max(mDirtyHi, int(id) / LOAMAP_FEATURE_TEX_WIDTH);
}

void DeformationTexture::compute(const std::vector<LandmarkState> &active,
                                 const FeatureTable &features, const LandmarkOptions &o) {
    for (std::uint32_t id : mTouched) {
        float *t = &mTexels[std::size_t(id) * 4];
        t[0] = t[1] = t[3] = 0.0f, t[2] = 1.0f;
        mark(id);
    }
    mTouched.clear();
    struct Acc {
        glm::vec2 sum{0.0f};
        float scale = 1.0f;
        int hits = 0;
        int zone = -1; // the zone that may clip it; kSeveral: more than one
    };
    constexpr int kSeveral = LOAMAP_ANY_ZONE - 1;
    std::unordered_map<std::uint32_t, Acc> acc;
    for (int k = 0; k < int(active.size()); ++k) {
        const LandmarkState &l = active[std::size_t(k)];
        const glm::vec2 c = l.centreEnu + l.offsetM;
        const float zone = o.zeta * l.scale * l.radiusM;
        features.forEachNear(c, zone, [&](std::uint32_t id) {
            if (features.kind(id) == std::uint8_t(pack::FeatureKind::Block) && o.clipBlocks) {
                // A block whose bounds meet the zone may lose fragments to it.
                const auto &b = features.bounds(id);
                const glm::vec2 q(std::clamp(c.x, b[0], b[2]), std::clamp(c.y, b[1], b[3]));
                if (glm::distance(q, c) >= zone) return;
                int &z = acc[id].zone;
                z = z < 0 || z == k ? k : kSeveral;
                return;
            }
            const Squeeze sq = landmarkSqueeze(features.centre(id) - c, l.radiusM, l.scale, o.zeta);
            if (!sq.inside) return;
            Acc &a = acc[id];
            a.sum += sq.translationM;
            a.scale *= sq.scale;
            a.hits++;
        });
    }
    for (const auto &[id, a] : acc) {
        float *t = &mTexels[std::size_t(id) * 4];
        if (a.hits > 0) {
            const glm::vec2 tr = a.sum / float(a.hits);
            t[0] = tr.x, t[1] = tr.y, t[2] = a.scale;
        }
        t[3] = a.zone < 0 ? 0.0f : float(std::min(a.zone, kSeveral) + 1);
        mTouched.push_back(id);
        mark(id);
    }
    for (const LandmarkState &l : active) {
        // p' = C + T + s (p - C) with T = (c0 - C)(1 - s) + o: scaled about the centroid c0,
        // though the shader scales about the feature centre C (its bounds centre).
        const std::uint32_t id = l.featureId;
        if (id >= features.idCount()) continue;
        const glm::vec2 tr = (l.centreEnu - features.centre(id)) * (1.0f - l.scale) + l.offsetM;
        float *t = &mTexels[std::size_t(id) * 4];
        t[0] = tr.x, t[1] = tr.y, t[2] = l.scale, t[3] = 0.0f;
        mTouched.push_back(id);
        mark(id);
    }
}

void DeformationTexture::upload() {
    if (!mTexture) {
        mTexture = gl::Texture();
        mTexture.image2D(GL_RGBA32F, LOAMAP_FEATURE_TEX_WIDTH, mRows, GL_RGBA, GL_FLOAT,
                         mTexels.data());
        mTexture.setFilter(GL_NEAREST, GL_NEAREST);
        mTexture.setWrap(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
    } else if (mDirtyHi >= mDirtyLo) {
        mTexture.subImageRows(mDirtyLo, LOAMAP_FEATURE_TEX_WIDTH, mDirtyHi - mDirtyLo + 1, GL_RGBA,
                              GL_FLOAT,
                              &mTexels[std::size_t(mDirtyLo) * LOAMAP_FEATURE_TEX_WIDTH * 4]);
    }
    mDirtyLo = mRows, mDirtyHi = -1;
}

} // namespace loamap
