// SPDX-License-Identifier: MIT
#include "FeatureTable.h"

#include "gl/Interface.h"

#include <algorithm>

namespace loamap {

FeatureTexels featureTexels(const pack::Manifest &m) {
    const auto &fs = m.features;
    const std::uint32_t maxId = fs.empty() ? 0 : fs.back().id;
    const int texels = int(maxId + 1) * 3;
    FeatureTexels out;
    out.rows = std::max(1, (texels + LOAMAP_FEATURE_TEX_WIDTH - 1) / LOAMAP_FEATURE_TEX_WIDTH);
    out.rgba.assign(std::size_t(out.rows) * LOAMAP_FEATURE_TEX_WIDTH * 4, 0.0f);
    auto find = [&](std::uint32_t id) { return pack::findFeature(m, id); };
    auto heightOf = [&](std::uint32_t id) { return find(id) ? find(id)->heightM : 0.0f; };
    auto loaOf = [&](std::uint32_t id) { return find(id) ? find(id)->loa : 0; };
    static_assert(pack::kFeatureFlagFinerVersion == LOAMAP_FEATURE_FLAG_FINER &&
                  pack::kFeatureFlagCoarserVersion == LOAMAP_FEATURE_FLAG_COARSER);
    static_assert(pack::kMaxLoas * LOAMAP_PACK_LOA <= LOAMAP_PACK_LAST_LOA,
                  "LOA packing overflows");
    for (const pack::Feature &f : fs) {
        float *a = &out.rgba[std::size_t(f.id) * 12];
        a[0] = 0.5f * (f.boundsM[0] + f.boundsM[2]);
        a[1] = 0.5f * (f.boundsM[1] + f.boundsM[3]);
        a[2] = f.heightM;
        a[3] = f.generalizesTo ? heightOf(f.generalizesTo) : 0.0f;
        a[4] = float(int(f.kind) + LOAMAP_PACK_LOA * f.loa + LOAMAP_PACK_LAST_LOA * f.lastLoa);
        a[5] = float(f.styleClass);
        a[6] = f.baseM; // ground height under the feature
        a[7] = float(f.flags);
        // Only to a feature that exists (a pack from the network may say anything).
        const bool parent = f.generalizesTo && find(f.generalizesTo);
        a[8] = parent ? float(f.generalizesTo + 1) : 0.0f; // ids < 2^24: exact
        a[9] = 0.5f * (f.boundsM[2] - f.boundsM[0]);
        a[10] = f.generalizesTo ? float(loaOf(f.generalizesTo)) : 0.0f;
        a[11] = 0.5f * (f.boundsM[3] - f.boundsM[1]);
    }
    return out;
}

FeatureTable::FeatureTable(const pack::Manifest &m) {
    const auto &fs = m.features;
    const std::uint32_t maxId = fs.empty() ? 0 : fs.back().id;
    mCentre.assign(maxId + 1, glm::vec2(0.0f));
    mKind.assign(maxId + 1, 0xFF);
    mBounds.assign(maxId + 1, {0, 0, 0, 0});
    mSpan.assign(maxId + 1, {});
    mGround.assign(maxId + 1, 0.0f);
    mTop.assign(maxId + 1, 0.0f);
    mParent.assign(maxId + 1, kNoParent);
    const auto &b = m.origin.boundsM;
    mGridX0 = float(b[0]), mGridY0 = float(b[1]);
    // About 256 cells along the longer side, never finer than 25 m.
    mGridCell = std::max(25.0f, float(std::max(b[2] - b[0], b[3] - b[1])) / 256.0f);
    mGridW = std::max(1, int(float(b[2] - b[0]) / mGridCell) + 1);
    mGridH = std::max(1, int(float(b[3] - b[1]) / mGridCell) + 1);
    mGrid.assign(std::size_t(mGridW) * std::size_t(mGridH), {});
    for (const pack::Feature &f : fs) {
        mCentre[f.id] =
            glm::vec2(0.5f * (f.boundsM[0] + f.boundsM[2]), 0.5f * (f.boundsM[1] + f.boundsM[3]));
        mKind[f.id] = std::uint8_t(f.kind);
        mBounds[f.id] = f.boundsM;
        mSpan[f.id] = {f.kind, f.loa, f.lastLoa, f.flags};
        mGround[f.id] = f.baseM;
        mTop[f.id] = f.baseM + f.heightM;
        if (f.generalizesTo && f.generalizesTo <= maxId && f.generalizesTo != f.id)
            mParent[f.id] = f.generalizesTo;
        // Only objects that the squeeze moves (buildings, woods, blocks) need the grid.
        if (f.kind != pack::FeatureKind::Building && f.kind != pack::FeatureKind::Wood &&
            f.kind != pack::FeatureKind::Block)
            continue;
        const int gx = std::clamp(cellX(mCentre[f.id].x), 0, mGridW - 1);
        const int gy = std::clamp(cellY(mCentre[f.id].y), 0, mGridH - 1);
        mGrid[std::size_t(gy) * std::size_t(mGridW) + std::size_t(gx)].push_back(f.id);
    }
}

int FeatureTable::cellX(float x) const {
    return std::clamp(int((x - mGridX0) / mGridCell), 0, mGridW - 1);
}
int FeatureTable::cellY(float y) const {
    return std::clamp(int((y - mGridY0) / mGridCell), 0, mGridH - 1);
}

void FeatureTable::upload(const pack::Manifest &m) {
    const FeatureTexels t = featureTexels(m);
    mTexture = gl::Texture();
    mTexture.image2D(GL_RGBA32F, LOAMAP_FEATURE_TEX_WIDTH, t.rows, GL_RGBA, GL_FLOAT,
                     t.rgba.data());
    mTexture.setFilter(GL_NEAREST, GL_NEAREST);
    mTexture.setWrap(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
}

} // namespace loamap
